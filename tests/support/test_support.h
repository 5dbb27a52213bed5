#pragma once
// Shared helpers for SemGrasp's test suites: model and data locations, temporary folders.
#include <memory>
#include <string>

#include "core/contact/auto_grasp.h"
#include "core/hand/hand_model.h"
#include "core/map/affordance_map.h"
#include "core/mesh/object_model.h"
#include "core/mesh/triangle_mesh.h"

namespace semgrasp::test {

std::string modelsDir();           // the bundled models (SEMGRASP_MODEL_DIR)
std::string dataDir();             // tests/data
std::string outputDir();           // build/test-output: images written by tests, kept by CI
std::string tempDir(const std::string& name);  // a fresh, empty folder for one test

// True when SEMGRASP_TEST_REDUCED is set (the sanitizer preset): the slow suites then run the
// same code on fewer trials, since ASan and UBSan make them several times slower.
bool reducedSizes();

// The bundled Barrett hand, loaded once per test program.
std::shared_ptr<const HandModel> barrett();

// A hand-made contact of the bundled Barrett hand's link `link` at `p` (object frame).
Contact contactOn(const char* link, const Eigen::Vector3d& p);

// An axis-aligned box mesh with outward-facing triangles.
TriangleMesh boxMesh(const Eigen::Vector3d& min, const Eigen::Vector3d& max);

// An object "box" of class "test": an 8 x 4 x 10 cm box standing on z = 0.
ObjectModel boxObject();

// A grasp record as a map's bag holds it, with nothing but `label` and its placement at `at`.
GraspRecord placedGrasp(const std::string& label, const ViewDirection& at);

// A map on a sphere of `stepDeg` rings up to `latMaxDeg`, whose features are one-hot at each
// entry's own index, so feature distances are known exactly.
AffordanceMap oneHotMap(double stepDeg, double latMaxDeg);

}  // namespace semgrasp::test

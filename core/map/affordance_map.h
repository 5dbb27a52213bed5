#pragma once
// The semantic affordance map M_C = { <P, F(D), B> } of SPEC step 3: one entry per sampled
// approach direction P of a source object, with the shape-context feature F(D) of its depth view
// and a bag B of semantic grasps authored along that direction.
#include <cstdint>
#include <string>
#include <vector>

#include "core/features/shape_context.h"
#include "core/geometry/view_sphere.h"
#include "core/grasp/grasp_record.h"

namespace semgrasp {

// Everything that shaped a map, printed in every output it produces.
struct MapMetadata {
  std::string objectName;
  std::string objectClass;
  std::string objectHash;  // TriangleMesh::contentHash of the canonical source mesh
  ViewSphereParams sphere;
  CameraParams camera;
  ShapeContextParams feature;
  std::string renderer;        // "embree" | "osmesa"
  std::string programVersion;  // SemGrasp version that built it
  std::string createdUtc;      // ISO 8601
  double buildSeconds = 0;
};

// A bag holds semantic grasps: grasp records (core/grasp/grasp_record.h) with their label and
// their placement at this entry's direction. Bags are empty until grasps are authored.
struct MapEntry {
  ViewDirection direction;
  std::vector<GraspRecord> grasps;
};

class AffordanceMap {
 public:
  MapMetadata meta;
  std::vector<MapEntry> entries;
  std::vector<float> features;  // entries.size() x featureSize(), row-major

  size_t size() const { return entries.size(); }
  std::vector<std::string> labels() const;  // of every grasp in the bags, sorted, each once
  int featureSize() const { return meta.feature.size(); }
  const float* feature(size_t i) const { return features.data() + i * static_cast<size_t>(featureSize()); }

  // Index of the entry at grid position (lat, lon) + (dLatSteps, dLonSteps) * step, or -1 when it
  // falls outside the sampled range. Longitude wraps when the sampling covers the full circle.
  long shiftedIndex(size_t from, int dLatSteps, int dLonSteps) const;

  // Builds the bin-major copy of the features that makes search fast (see map_query.cpp).
  // Called by buildMap and loadMap; call it again after changing `features` by hand.
  void prepareSearch();
  const std::vector<float>& binMajor() const { return binMajor_; }
  const std::vector<float>& featureSums() const { return sums_; }

  // Checks internal consistency (sizes, finite features, grid layout, and every grasp in a bag
  // labelled and placed at its entry's direction); throws Error naming `label`.
  void validate(const std::string& label) const;

 private:
  std::vector<float> binMajor_;  // featureSize() x entries
  std::vector<float> sums_;      // per entry, the sum of its feature (1, or 0 for an empty view)
};

// Takes grasp #index out of entry `entry`'s bag and returns it (the CLI's remove-grasp and the
// app's Delete). InvalidArgument naming the entries or the bag's size when either is out of range.
GraspRecord removeGrasp(AffordanceMap& map, long entry, long index);

}  // namespace semgrasp

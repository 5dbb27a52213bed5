#pragma once
// Reads any format assimp reads (OBJ, STL, PLY, DAE, glTF, ...) into one triangle mesh.
#include <string>

#include "core/mesh/triangle_mesh.h"

namespace semgrasp {

// All meshes and node transforms of the file merged into one mesh, multiplied by `scale`
// (file units -> metres), validated. Throws FileError naming the file on any problem.
TriangleMesh loadMesh(const std::string& path, double scale = 1.0);

// Writes a mesh as Wavefront OBJ (metres), atomically. For generated objects and debugging.
void saveObj(const TriangleMesh& mesh, const std::string& path, const std::string& header = "");

}  // namespace semgrasp

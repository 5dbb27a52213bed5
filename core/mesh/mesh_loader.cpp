#include "core/mesh/mesh_loader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace semgrasp {
namespace {

void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, TriangleMesh& out) {
  const aiMatrix4x4 m = parent * node->mTransformation;
  for (unsigned i = 0; i < node->mNumMeshes; ++i) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[i]];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = m * mesh->mVertices[v];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines carry no surface
      out.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                 base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], m, out);
}

}  // namespace

TriangleMesh loadMesh(const std::string& path, double scale) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw FileError(path, "no such file");
  if (std::filesystem::is_directory(path, ec)) throw FileError(path, "is a directory, not a mesh file");
  if (!(scale > 0) || !std::isfinite(scale)) throw FileError(path, "scale must be a positive number");
  Assimp::Importer importer;
  // Keep the file's own axes: the object's metadata states the rotation to its canonical frame.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // ValidateDataStructure runs before the other steps and refuses what an importer built wrong
  // (a face with no index, an index past the vertices): Triangulate would abort on it instead.
  const aiScene* scene = importer.ReadFile(path, aiProcess_ValidateDataStructure | aiProcess_Triangulate |
                                                     aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr) throw FileError(path, std::string("unreadable mesh: ") + importer.GetErrorString());
  if (scene->mRootNode == nullptr || scene->mNumMeshes == 0) throw FileError(path, "file holds no mesh");
  TriangleMesh mesh;
  collect(scene, scene->mRootNode, aiMatrix4x4(), mesh);
  if (scale != 1.0) mesh.scale(scale);
  validateMesh(mesh, path);
  return mesh;
}

void saveObj(const TriangleMesh& mesh, const std::string& path, const std::string& header) {
  std::ostringstream os;
  if (!header.empty()) {
    std::istringstream lines(header);
    for (std::string line; std::getline(lines, line);) os << "# " << line << '\n';
  }
  char buf[96];
  for (const auto& v : mesh.vertices) {
    std::snprintf(buf, sizeof buf, "v %.7f %.7f %.7f\n", v.x(), v.y(), v.z());
    os << buf;
  }
  for (const auto& t : mesh.triangles) os << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  writeFileAtomically(path, os.str());
}

}  // namespace semgrasp

#pragma once
// Internal to core/render (includes the GL headers through osmesa_loader.h; not a public header):
// a Scene tessellated for scene_renderer.cpp. Meshes get smooth normals except across creases
// sharper than 40 degrees; spheres and segments become triangles (a segment of radius 0 a line);
// the ground grid a plane and lines. Everything is moved into the camera frame on the CPU, in
// double, and stored as float vertex arrays grouped by how they are drawn.
#include <vector>

#include "core/render/osmesa_loader.h"
#include "core/render/scene_renderer.h"

namespace semgrasp::render {

struct Vertex {  // interleaved for the vertex arrays; camera frame
  GLfloat p[3];
  GLfloat n[3];
  GLfloat c[4];
};

struct Geometry {
  std::vector<Vertex> lit;          // opaque triangles, shaded
  std::vector<Vertex> translucent;  // blended triangles, shaded, sorted before drawing
  std::vector<Vertex> flat;         // unshaded triangles (the table plane)
  std::vector<Vertex> lines;        // unshaded hairlines (segments of radius 0)
  std::vector<Vertex> gridLines;
};

// `scene` in the camera frame, translucent triangles sorted back to front. Throws InvalidArgument
// on a null mesh, a size mismatch of triangleColours or a bad vertex index.
Geometry tessellateScene(const Scene& scene, const Eigen::Isometry3d& camFromWorld);

}  // namespace semgrasp::render

// The colour scene renderer of scene_renderer.h: the scene is tessellated and moved into the
// camera frame on the CPU (in double), then drawn with fixed-function GL as client vertex
// arrays into a float RGBA buffer, which is box-filtered and sRGB encoded.
#include "core/render/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <utility>

#include "core/common/error.h"
#include "core/render/osmesa_loader.h"

namespace semgrasp {
namespace {

constexpr double kCreaseCos = 0.766;  // cos 40 deg: sharper edges keep flat normals
constexpr GLfloat kAmbient = 0.25f, kDiffuse = 0.75f;
constexpr int kSphereSegments = 32, kSphereRings = 16, kCylinderSegments = 16;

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

Vertex vertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n, const Eigen::Vector3f& c,
              float alpha) {
  return {{static_cast<GLfloat>(p.x()), static_cast<GLfloat>(p.y()), static_cast<GLfloat>(p.z())},
          {static_cast<GLfloat>(n.x()), static_cast<GLfloat>(n.y()), static_cast<GLfloat>(n.z())},
          {c.x(), c.y(), c.z(), alpha}};
}

// A triangle with per-corner normals, wound counter-clockwise about them: two-sided lighting
// picks the normal's sign from the winding, so generated geometry must agree with its normals.
void triangle(std::vector<Vertex>& out, const Eigen::Vector3d* p, const Eigen::Vector3d* n,
              const Eigen::Vector3f& c, float alpha = 1.0f) {
  const bool flip = (p[1] - p[0]).cross(p[2] - p[0]).dot(n[0] + n[1] + n[2]) < 0;
  for (const int k : {0, flip ? 2 : 1, flip ? 1 : 2}) out.push_back(vertex(p[k], n[k], c, alpha));
}

void addMesh(Geometry& g, const SceneMesh& m, const Eigen::Isometry3d& camFromWorld) {
  if (m.mesh == nullptr) throw InvalidArgument("scene mesh is null");
  const TriangleMesh& mesh = *m.mesh;
  if (!m.triangleColours.empty() && m.triangleColours.size() != mesh.triangles.size()) {
    throw InvalidArgument("scene mesh has " + std::to_string(m.triangleColours.size()) +
                          " triangle colours for " + std::to_string(mesh.triangles.size()) +
                          " triangles");
  }
  const Eigen::Isometry3d camFromMesh = camFromWorld * m.pose;
  std::vector<Eigen::Vector3d> p(mesh.vertices.size());
  for (size_t i = 0; i < p.size(); ++i) p[i] = camFromMesh * mesh.vertices[i];
  const size_t nt = mesh.triangles.size();
  std::vector<Eigen::Vector3d> area(nt);  // face normal times twice the area
  std::vector<Eigen::Vector3d> unit(nt);
  // Faces around each vertex, as offsets into one array (compressed rows).
  std::vector<size_t> start(p.size() + 1, 0), faces(nt * 3);
  for (size_t f = 0; f < nt; ++f) {
    const Eigen::Vector3i& t = mesh.triangles[f];
    if (t.minCoeff() < 0 || static_cast<size_t>(t.maxCoeff()) >= p.size()) {
      throw InvalidArgument("scene mesh triangle " + std::to_string(f) + " has a bad vertex index");
    }
    area[f] = (p[t[1]] - p[t[0]]).cross(p[t[2]] - p[t[0]]);
    unit[f] = area[f].normalized();  // zero for a degenerate face
    for (int k = 0; k < 3; ++k) ++start[t[k] + 1];
  }
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<size_t> fill(start.begin(), start.end() - 1);
  for (size_t f = 0; f < nt; ++f) {
    for (int k = 0; k < 3; ++k) faces[fill[mesh.triangles[f][k]]++] = f;
  }
  const float alpha = std::clamp(m.opacity, 0.0f, 1.0f);
  std::vector<Vertex>& out = alpha < 1.0f ? g.translucent : g.lit;
  for (size_t f = 0; f < nt; ++f) {
    if (area[f].squaredNorm() == 0.0) continue;  // draws nothing, has no normal
    const Eigen::Vector3i& t = mesh.triangles[f];
    const Eigen::Vector3f& c = m.triangleColours.empty() ? m.colour : m.triangleColours[f];
    for (int k = 0; k < 3; ++k) {
      // Smooth over the faces around the corner that meet this one at a shallow angle.
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      for (size_t j = start[t[k]]; j < start[t[k] + 1]; ++j) {
        if (unit[faces[j]].dot(unit[f]) > kCreaseCos) n += area[faces[j]];
      }
      out.push_back(vertex(p[t[k]], n.normalized(), c, alpha));
    }
  }
}

// Two unit vectors completing `axis` (unit) to an orthonormal basis.
std::pair<Eigen::Vector3d, Eigen::Vector3d> perpendiculars(const Eigen::Vector3d& axis) {
  const Eigen::Vector3d e1 = axis.unitOrthogonal();
  return {e1, axis.cross(e1)};
}

void addSphere(Geometry& g, const SceneSphere& s, const Eigen::Isometry3d& camFromWorld) {
  const Eigen::Vector3d c = camFromWorld * s.centre;
  const auto dir = [](int i, int j) {  // i: ring from the south pole, j: segment
    const double th = M_PI * i / kSphereRings, ph = 2.0 * M_PI * j / kSphereSegments;
    return Eigen::Vector3d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), -std::cos(th));
  };
  for (int i = 0; i < kSphereRings; ++i) {
    for (int j = 0; j < kSphereSegments; ++j) {
      const Eigen::Vector3d n[4] = {dir(i, j), dir(i, j + 1), dir(i + 1, j + 1), dir(i + 1, j)};
      Eigen::Vector3d p[4];
      for (int k = 0; k < 4; ++k) p[k] = c + s.radius * n[k];
      // At the poles one triangle of the quad is degenerate; skip it.
      if (i > 0) triangle(g.lit, p, n, s.colour);
      if (i + 1 < kSphereRings) {
        const Eigen::Vector3d q[3] = {p[0], p[2], p[3]}, m[3] = {n[0], n[2], n[3]};
        triangle(g.lit, q, m, s.colour);
      }
    }
  }
}

void addSegment(Geometry& g, const SceneSegment& s, const Eigen::Isometry3d& camFromWorld) {
  const Eigen::Vector3d a = camFromWorld * s.a, b = camFromWorld * s.b;
  const double length = (b - a).norm();
  if (s.radius <= 0.0 || length == 0.0) {
    const Eigen::Vector3d none = Eigen::Vector3d::Zero();  // unlit
    g.lines.push_back(vertex(a, none, s.colour, 1.0f));
    g.lines.push_back(vertex(b, none, s.colour, 1.0f));
    return;
  }
  const Eigen::Vector3d axis = (b - a) / length;
  const auto [e1, e2] = perpendiculars(axis);
  for (int j = 0; j < kCylinderSegments; ++j) {
    const double t0 = 2.0 * M_PI * j / kCylinderSegments,
                 t1 = 2.0 * M_PI * (j + 1) / kCylinderSegments;
    const Eigen::Vector3d n0 = std::cos(t0) * e1 + std::sin(t0) * e2;
    const Eigen::Vector3d n1 = std::cos(t1) * e1 + std::sin(t1) * e2;
    const Eigen::Vector3d a0 = a + s.radius * n0, a1 = a + s.radius * n1;
    const Eigen::Vector3d b0 = b + s.radius * n0, b1 = b + s.radius * n1;
    const Eigen::Vector3d side1[3] = {a0, a1, b1}, side2[3] = {a0, b1, b0};
    const Eigen::Vector3d ns1[3] = {n0, n1, n1}, ns2[3] = {n0, n1, n0};
    triangle(g.lit, side1, ns1, s.colour);
    triangle(g.lit, side2, ns2, s.colour);
    const Eigen::Vector3d capA[3] = {a, a1, a0}, capB[3] = {b, b0, b1};
    const Eigen::Vector3d nA[3] = {-axis, -axis, -axis}, nB[3] = {axis, axis, axis};
    triangle(g.lit, capA, nA, s.colour);
    triangle(g.lit, capB, nB, s.colour);
  }
}

// The table plane z = 0 around the scene's footprint, with grid lines at a round spacing.
void addGround(Geometry& g, const Scene& scene, const Eigen::Isometry3d& camFromWorld) {
  const Eigen::AlignedBox3d box = sceneBounds(scene);
  if (box.isEmpty()) return;
  const double reach = 1.5 * std::max(0.5 * box.diagonal().norm(), 1e-4);
  // Largest 1, 2 or 5 x 10^k at most reach / 4: four to ten lines each side of the centre.
  const double decade = std::pow(10.0, std::floor(std::log10(reach / 4.0)));
  double step = decade;
  for (const double f : {2.0, 5.0}) {
    if (f * decade <= reach / 4.0) step = f * decade;
  }
  const int n = static_cast<int>(std::ceil(reach / step));
  const double cx = std::round(box.center().x() / step) * step;
  const double cy = std::round(box.center().y() / step) * step;
  const double lo = -n * step, hi = n * step;
  const auto at = [&](double x, double y) {
    return camFromWorld * Eigen::Vector3d(cx + x, cy + y, 0);
  };
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  const Eigen::Vector3f plane = 0.85f * scene.background, line = 0.55f * scene.background;
  for (const Eigen::Vector3d& q :
       {at(lo, lo), at(hi, lo), at(hi, hi), at(lo, lo), at(hi, hi), at(lo, hi)}) {
    g.flat.push_back(vertex(q, none, plane, 1.0f));
  }
  for (int i = -n; i <= n; ++i) {
    for (const Eigen::Vector3d& q :
         {at(i * step, lo), at(i * step, hi), at(lo, i * step), at(hi, i * step)}) {
      g.gridLines.push_back(vertex(q, none, line, 1.0f));
    }
  }
}

// Back to front by centroid depth, so overlapping translucent layers blend in a stable order.
void sortBackToFront(std::vector<Vertex>& tris) {
  const size_t count = tris.size() / 3;
  std::vector<size_t> order(count);
  std::iota(order.begin(), order.end(), size_t{0});
  std::vector<float> depth(count);
  for (size_t i = 0; i < count; ++i) {
    depth[i] = tris[3 * i].p[2] + tris[3 * i + 1].p[2] + tris[3 * i + 2].p[2];
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return depth[a] > depth[b]; });
  std::vector<Vertex> sorted;
  sorted.reserve(tris.size());
  for (const size_t i : order) {
    sorted.insert(sorted.end(), tris.begin() + 3 * i, tris.begin() + 3 * i + 3);
  }
  tris.swap(sorted);
}

void draw(const osmesa::Api& gl, const std::vector<Vertex>& v, GLenum mode, bool shaded) {
  if (v.empty()) return;
  if (shaded) {
    gl.glEnable(GL_LIGHTING);
    gl.glEnableClientState(GL_NORMAL_ARRAY);
  } else {
    gl.glDisable(GL_LIGHTING);
    gl.glDisableClientState(GL_NORMAL_ARRAY);
  }
  constexpr GLsizei stride = sizeof(Vertex);
  gl.glVertexPointer(3, GL_FLOAT, stride, v.front().p);
  gl.glNormalPointer(GL_FLOAT, stride, v.front().n);
  gl.glColorPointer(4, GL_FLOAT, stride, v.front().c);
  gl.glDrawArrays(mode, 0, static_cast<GLsizei>(v.size()));
}

// Fixed state for one frame: projection from the pinhole intrinsics, the light, the tests.
void setUp(const osmesa::Api& gl, const Camera& camera, int w, int h, const Eigen::Vector3f& bg) {
  // As in the depth renderer: camera frame (x right, y down, z forward) straight to clip space,
  // image row v at GL window row v, which is row v of the OSMesa buffer (bottom-up rows), so no
  // flip on read-back. The same matrix serves the supersampled viewport: fx, cx scale with w.
  const double n = camera.nearM, f = camera.farM;
  Eigen::Matrix4d proj = Eigen::Matrix4d::Zero();
  proj(0, 0) = 2.0 * camera.fx() / camera.width;
  proj(0, 2) = 2.0 * camera.cx() / camera.width - 1.0;
  proj(1, 1) = 2.0 * camera.fy() / camera.height;
  proj(1, 2) = 2.0 * camera.cy() / camera.height - 1.0;
  proj(2, 2) = (f + n) / (f - n);
  proj(2, 3) = -2.0 * f * n / (f - n);
  proj(3, 2) = 1.0;
  gl.glMatrixMode(GL_PROJECTION);
  gl.glLoadMatrixd(proj.data());
  gl.glMatrixMode(GL_MODELVIEW);
  gl.glLoadIdentity();  // vertices are already in the camera frame
  gl.glViewport(0, 0, w, h);

  // The y flip makes outward (counter-clockwise) faces clockwise in the window.
  gl.glFrontFace(GL_CW);
  gl.glDisable(GL_CULL_FACE);
  gl.glEnable(GL_DEPTH_TEST);
  gl.glDepthFunc(GL_LESS);
  gl.glShadeModel(GL_SMOOTH);
  gl.glEnable(GL_NORMALIZE);  // interpolation is after lighting; this only guards bad input

  // Directional light toward the upper left behind the eye (camera frame: -x left, -y up).
  const Eigen::Vector3f toLight = Eigen::Vector3f(-0.35f, -0.5f, -1.0f).normalized();
  const GLfloat position[4] = {toLight.x(), toLight.y(), toLight.z(), 0.0f};
  const GLfloat ambient[4] = {kAmbient, kAmbient, kAmbient, 1.0f};
  const GLfloat diffuse[4] = {kDiffuse, kDiffuse, kDiffuse, 1.0f};
  const GLfloat zero[4] = {0.0f, 0.0f, 0.0f, 1.0f};
  gl.glLightfv(GL_LIGHT0, GL_POSITION, position);  // in eye coordinates: modelview is identity
  gl.glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  gl.glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  gl.glLightfv(GL_LIGHT0, GL_SPECULAR, zero);
  gl.glEnable(GL_LIGHT0);
  gl.glLightModelfv(GL_LIGHT_MODEL_AMBIENT, zero);
  gl.glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);  // insides of cups, open meshes
  gl.glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  gl.glEnable(GL_COLOR_MATERIAL);
  gl.glEnableClientState(GL_VERTEX_ARRAY);
  gl.glEnableClientState(GL_COLOR_ARRAY);

  gl.glClearColor(bg.x(), bg.y(), bg.z(), 1.0f);
  gl.glClearDepth(1.0);
  gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

uint8_t toSrgb8(float linear) {
  const double c = std::clamp(static_cast<double>(linear), 0.0, 1.0);
  const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
  return static_cast<uint8_t>(std::lround(s * 255.0));
}

}  // namespace

RgbImage SceneImage::toRgbImage() const {
  RgbImage image(width, height);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) image.set(u, v, at(u, v)[0], at(u, v)[1], at(u, v)[2]);
  }
  return image;
}

SceneImage renderScenePixels(const Scene& scene, const Camera& camera) {
  if (camera.width < 1 || camera.height < 1 || camera.width > 8192 || camera.height > 8192) {
    throw InvalidArgument("scene image size must be between 1 and 8192 pixels per side");
  }
  if (!(camera.nearM > 0 && camera.farM > camera.nearM)) {
    throw InvalidArgument("camera needs 0 < nearM < farM");
  }
  const Eigen::Isometry3d camFromWorld = camera.pose.inverse();
  Geometry g;
  for (const SceneMesh& m : scene.meshes) addMesh(g, m, camFromWorld);
  for (const SceneSphere& s : scene.spheres) addSphere(g, s, camFromWorld);
  for (const SceneSegment& s : scene.segments) addSegment(g, s, camFromWorld);
  if (scene.drawGroundGrid) addGround(g, scene, camFromWorld);
  sortBackToFront(g.translucent);

  // 2x2 supersampling unless the buffer (16 bytes a sample) would pass 256 MB.
  const int ss = 4.0 * camera.width * camera.height <= 16.0 * 1024 * 1024 ? 2 : 1;
  const int w = ss * camera.width, h = ss * camera.height;
  std::vector<GLfloat> buffer(static_cast<size_t>(w) * h * 4);
  {
    const osmesa::Api& gl = osmesa::api();
    const osmesa::Context context(24);
    const osmesa::Binding bound(context, buffer.data(), GL_FLOAT, w, h);
    setUp(gl, camera, w, h, scene.background);
    draw(gl, g.lit, GL_TRIANGLES, true);
    gl.glEnable(GL_POLYGON_OFFSET_FILL);  // the plane behind its own grid lines
    gl.glPolygonOffset(1.0f, 1.0f);
    draw(gl, g.flat, GL_TRIANGLES, false);
    gl.glDisable(GL_POLYGON_OFFSET_FILL);
    gl.glLineWidth(static_cast<GLfloat>(ss));
    draw(gl, g.gridLines, GL_LINES, false);
    gl.glLineWidth(1.5f * static_cast<GLfloat>(ss));
    draw(gl, g.lines, GL_LINES, false);
    // Translucent last, over everything opaque, without hiding each other.
    gl.glEnable(GL_BLEND);
    gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    gl.glDepthMask(GL_FALSE);
    draw(gl, g.translucent, GL_TRIANGLES, true);
    gl.glFinish();
    if (const GLenum error = gl.glGetError(); error != GL_NO_ERROR) {
      throw Error("OSMesa scene rendering failed with GL error " + std::to_string(error));
    }
  }

  // Box filter in linear light, then sRGB encode.
  SceneImage image;
  image.width = camera.width;
  image.height = camera.height;
  image.rgb.resize(static_cast<size_t>(camera.width) * camera.height * 3);
  const float weight = 1.0f / static_cast<float>(ss * ss);
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      float sum[3] = {0.0f, 0.0f, 0.0f};
      for (int dy = 0; dy < ss; ++dy) {
        const size_t row = static_cast<size_t>(v) * ss + dy;
        const GLfloat* px = &buffer[(row * w + static_cast<size_t>(u) * ss) * 4];
        for (int k = 0; k < 4 * ss; ++k) {
          if (k % 4 < 3) sum[k % 4] += px[k];
        }
      }
      uint8_t* out = &image.rgb[(static_cast<size_t>(v) * camera.width + u) * 3];
      for (int ch = 0; ch < 3; ++ch) out[ch] = toSrgb8(sum[ch] * weight);
    }
  }
  return image;
}

RgbImage renderScene(const Scene& scene, const Camera& camera) {
  return renderScenePixels(scene, camera).toRgbImage();
}

}  // namespace semgrasp

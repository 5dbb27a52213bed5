// The colour scene renderer of scene_renderer.h: the scene is tessellated and moved into the
// camera frame on the CPU (scene_geometry.cpp), then drawn here with fixed-function GL as client
// vertex arrays into a float RGBA buffer, which is box-filtered and sRGB encoded.
#include "core/render/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/error.h"
#include "core/render/osmesa_loader.h"
#include "core/render/scene_geometry.h"

namespace semgrasp {
namespace {

using render::Geometry;
using render::Vertex;

constexpr GLfloat kAmbient = 0.25f, kDiffuse = 0.75f;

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
  const Geometry g = render::tessellateScene(scene, camFromWorld);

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

// The OSMesa backend of DepthRenderer: software OpenGL (llvmpipe) into client memory, no X server.
// libOSMesa is loaded at run time by osmesa_loader (see there for why, and for the caveat about
// the caller's current GL context). Fixed-function GL, with the mesh in two buffer objects.
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/render/depth_renderer.h"
#include "core/render/osmesa_loader.h"

namespace semgrasp {
namespace {

using osmesa::unavailable;

class OSMesaRenderer final : public DepthRenderer {
 public:
  // Asks for 32 depth bits; Mesa's llvmpipe gives 24 (Z24X8), checked in setUp.
  explicit OSMesaRenderer(const TriangleMesh& mesh) : api_(osmesa::api()), context_(32) {
    colour_.resize(4);
    const osmesa::Binding bound(context_, colour_.data(), GL_UNSIGNED_BYTE, 1, 1);
    setUp(mesh);
  }

  RendererKind kind() const override { return RendererKind::OSMesa; }

  DepthImage render(const Camera& camera) override {
    const int w = camera.width, h = camera.height;
    // OSMesa needs a colour buffer even though colour writes are masked off.
    colour_.resize(static_cast<size_t>(w) * h * 4);
    const osmesa::Binding bound(context_, colour_.data(), GL_UNSIGNED_BYTE, w, h);
    const osmesa::Api& gl = api_;
    // Projection straight from the camera frame (x right, y down, z forward) to clip space,
    // clip w = z. x_window = fx x/z + cx matches Camera::pixelRay since GL samples pixel u at
    // u + 0.5. y_window = fy y/z + cy puts image row v at GL window row v: GL counts window rows
    // upward, so this flips the image and glReadPixels (bottom row first) returns the top row
    // first, as DepthImage stores it. The flip reverses winding, harmless with culling off.
    const double n = camera.nearM, f = camera.farM;
    Eigen::Matrix4d proj = Eigen::Matrix4d::Zero();
    proj(0, 0) = 2.0 * camera.fx() / w;
    proj(0, 2) = 2.0 * camera.cx() / w - 1.0;
    proj(1, 1) = 2.0 * camera.fy() / h;
    proj(1, 2) = 2.0 * camera.cy() / h - 1.0;
    proj(2, 2) = (f + n) / (f - n);  // z = n -> ndc -1, z = f -> ndc +1
    proj(2, 3) = -2.0 * f * n / (f - n);
    proj(3, 2) = 1.0;
    const Eigen::Matrix4d view = camera.pose.inverse().matrix();  // camera-from-object
    // Eigen matrices are column-major, as glLoadMatrixd expects.
    gl.glMatrixMode(GL_PROJECTION);
    gl.glLoadMatrixd(proj.data());
    gl.glMatrixMode(GL_MODELVIEW);
    gl.glLoadMatrixd(view.data());

    gl.glViewport(0, 0, w, h);
    gl.glClear(GL_DEPTH_BUFFER_BIT);
    gl.glDrawElements(GL_TRIANGLES, indexCount_, GL_UNSIGNED_INT, nullptr);

    DepthImage image;
    image.camera = camera;
    image.depth.resize(static_cast<size_t>(w) * h);
    gl.glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, image.depth.data());
    if (const GLenum error = gl.glGetError(); error != GL_NO_ERROR) {
      throw Error("OSMesa rendering failed with GL error " + std::to_string(error));
    }
    // Window depth d = (ndc + 1) / 2 inverts to z = n f / (f - d (f - n)); d = 1 is the cleared
    // background (nothing inside near..far lies exactly on the far plane).
    for (float& d : image.depth) {
      d = d >= 1.0f ? 0.0f : static_cast<float>(n * f / (f - static_cast<double>(d) * (f - n)));
    }
    return image;
  }

 private:
  // State that never changes, set once while the context is current: the depth test, the mesh
  // uploaded to buffer objects (they live and die with the context; uploading once is ~20 %
  // faster than client arrays re-read at every draw).
  void setUp(const TriangleMesh& mesh) {
    const osmesa::Api& gl = api_;
    // Fail here, not in the middle of a batch, if the depth buffer is too coarse: 24 bits over
    // the tight near..far range of a view quantise depth far below 1 µm.
    GLint depthBits = 0;
    gl.glGetIntegerv(GL_DEPTH_BITS, &depthBits);
    if (depthBits < 24) unavailable("only a " + std::to_string(depthBits) + "-bit depth buffer");

    std::vector<GLfloat> vertices;  // x y z per vertex, object frame
    vertices.reserve(mesh.vertices.size() * 3);
    for (const auto& v : mesh.vertices) {
      for (int i = 0; i < 3; ++i) vertices.push_back(static_cast<GLfloat>(v[i]));
    }
    std::vector<GLuint> indices;
    indices.reserve(mesh.triangles.size() * 3);
    for (const auto& t : mesh.triangles) {
      for (int i = 0; i < 3; ++i) indices.push_back(static_cast<GLuint>(t[i]));
    }
    indexCount_ = static_cast<GLsizei>(indices.size());
    GLuint buffers[2] = {0, 0};
    gl.glGenBuffers(2, buffers);
    gl.glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    gl.glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(GLfloat)),
                    vertices.data(), GL_STATIC_DRAW);
    gl.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    gl.glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                    static_cast<GLsizeiptr>(indices.size() * sizeof(GLuint)), indices.data(),
                    GL_STATIC_DRAW);
    gl.glEnableClientState(GL_VERTEX_ARRAY);
    gl.glVertexPointer(3, GL_FLOAT, 0, nullptr);  // offset 0 into the bound vertex buffer

    gl.glDisable(GL_CULL_FACE);  // meshes may have inconsistent winding
    gl.glEnable(GL_DEPTH_TEST);
    gl.glDepthFunc(GL_LESS);
    gl.glClearDepth(1.0);
    gl.glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);  // only depth is wanted
    gl.glPixelStorei(GL_PACK_ALIGNMENT, 1);
    if (const GLenum error = gl.glGetError(); error != GL_NO_ERROR) {
      throw Error("OSMesa set-up failed with GL error " + std::to_string(error));
    }
  }

  const osmesa::Api& api_;
  osmesa::Context context_;
  GLsizei indexCount_ = 0;
  std::vector<GLubyte> colour_;  // RGBA, required by OSMesaMakeCurrent, never read
};

}  // namespace

std::unique_ptr<DepthRenderer> makeOSMesaRenderer(const TriangleMesh& mesh) {
  if (mesh.empty()) throw InvalidArgument("cannot render an empty mesh");  // as Embree does
  return std::make_unique<OSMesaRenderer>(mesh);
}

}  // namespace semgrasp

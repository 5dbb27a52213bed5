// The OSMesa backend of DepthRenderer: software OpenGL (llvmpipe) into client memory, no X server.
//
// libOSMesa is opened with dlopen at run time and never linked: its GL entry points must not
// interpose on the libGL of a process that also runs Qt/VTK, and a machine without it can still
// use the Embree backend. GL is used only through pointers from OSMesaGetProcAddress; the GL
// headers give types and constants. Fixed-function GL, with the mesh in two buffer objects.
#define GL_GLEXT_PROTOTYPES  // declares the GL 1.5 buffer functions for decltype; nothing links
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <mutex>
#include <string>
#include <type_traits>
#include <vector>

#include "core/common/error.h"
#include "core/render/depth_renderer.h"

namespace semgrasp {
namespace {

// Every GL function we call. decltype of the header's prototypes gives the pointer types; it is
// unevaluated, so nothing refers to a GL symbol.
// clang-format off
#define SEMGRASP_GL_FUNCTIONS(X)                                                                  \
  X(glViewport) X(glClearDepth) X(glClear) X(glEnable) X(glDisable) X(glDepthFunc) X(glColorMask) \
  X(glMatrixMode) X(glLoadMatrixd) X(glEnableClientState) X(glVertexPointer) X(glDrawElements)    \
  X(glGenBuffers) X(glBindBuffer) X(glBufferData) X(glPixelStorei) X(glReadPixels)                \
  X(glGetIntegerv) X(glGetError)
// clang-format on

struct OSMesaApi {
  decltype(&OSMesaCreateContextExt) createContextExt = nullptr;
  decltype(&OSMesaMakeCurrent) makeCurrent = nullptr;
  decltype(&OSMesaDestroyContext) destroyContext = nullptr;
  decltype(&OSMesaGetProcAddress) getProcAddress = nullptr;
#define SEMGRASP_DECLARE(name) decltype(&::name) name = nullptr;
  SEMGRASP_GL_FUNCTIONS(SEMGRASP_DECLARE)
#undef SEMGRASP_DECLARE
};

[[noreturn]] void unavailable(const std::string& what) {
  throw Error("OSMesa backend unavailable: " + what + " (install libosmesa6)");
}

OSMesaApi loadOSMesa() {
  // RTLD_LOCAL keeps OSMesa's GL symbols out of the global namespace (see the file comment).
  void* lib = nullptr;
  for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}) {
    if ((lib = dlopen(name, RTLD_NOW | RTLD_LOCAL)) != nullptr) break;
  }
  if (lib == nullptr) unavailable("libOSMesa.so.8 not found");
  // Never dlclosed: contexts may live until exit, and llvmpipe keeps threads inside the library.
  OSMesaApi api;
  const auto osmesa = [&](auto& fn, const char* name) {
    fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(dlsym(lib, name));
    if (fn == nullptr) unavailable(std::string("symbol ") + name + " missing from libOSMesa");
  };
  osmesa(api.createContextExt, "OSMesaCreateContextExt");
  osmesa(api.makeCurrent, "OSMesaMakeCurrent");
  osmesa(api.destroyContext, "OSMesaDestroyContext");
  osmesa(api.getProcAddress, "OSMesaGetProcAddress");
  // GL pointers from OSMesaGetProcAddress are dispatch stubs valid for any context and thread.
  const auto gl = [&](auto& fn, const char* name) {
    fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(api.getProcAddress(name));
    if (fn == nullptr) unavailable(std::string("GL function ") + name + " missing from libOSMesa");
  };
#define SEMGRASP_RESOLVE(name) gl(api.name, #name);
  SEMGRASP_GL_FUNCTIONS(SEMGRASP_RESOLVE)
#undef SEMGRASP_RESOLVE
  return api;
}

const OSMesaApi& osmesaApi() {
  // Thread-safe one-time load; if it throws, the next call tries again.
  static const OSMesaApi api = loadOSMesa();
  return api;
}

// OSMesa's context and buffer bookkeeping (lazy singletons, the state tracker's drawable table)
// is not documented as thread-safe, so creating, binding and destroying contexts is serialised.
// Drawing and reading back, the expensive part, run in parallel: each context has its own
// buffers (Mesa >= 20 no longer shares one buffer among contexts of the same size).
std::mutex& osmesaMutex() {
  static std::mutex m;
  return m;
}

class OSMesaRenderer final : public DepthRenderer {
 public:
  explicit OSMesaRenderer(const TriangleMesh& mesh) : api_(osmesaApi()) {
    if (mesh.empty()) throw InvalidArgument("cannot render an empty mesh");  // as Embree does
    {
      const std::lock_guard lock(osmesaMutex());
      // Ask for 32 depth bits; Mesa's llvmpipe gives 24 (Z24X8), checked below.
      context_ = api_.createContextExt(OSMESA_RGBA, 32, 0, 0, nullptr);
    }
    if (context_ == nullptr) unavailable("OSMesaCreateContextExt failed");
    try {
      const Current current(*this, 1, 1);
      setUp(mesh);
    } catch (...) {
      destroy();  // the destructor does not run when the constructor throws
      throw;
    }
  }
  ~OSMesaRenderer() override { destroy(); }
  OSMesaRenderer(const OSMesaRenderer&) = delete;
  OSMesaRenderer& operator=(const OSMesaRenderer&) = delete;

  RendererKind kind() const override { return RendererKind::OSMesa; }

  DepthImage render(const Camera& camera) override {
    const int w = camera.width, h = camera.height;
    const Current current(*this, w, h);
    const OSMesaApi& gl = api_;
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
  // Makes the context current on the calling thread with a w x h colour buffer (OSMesa needs
  // one even though colour writes are masked off; on a size change it recreates its colour and
  // depth buffers to match). Unbinds again at scope exit, so the renderer may be used or
  // destroyed on another thread next and never leaves a context current behind.
  class Current {
   public:
    Current(OSMesaRenderer& r, int w, int h) : api_(r.api_) {
      r.colour_.resize(static_cast<size_t>(w) * h * 4);
      const std::lock_guard lock(osmesaMutex());
      if (!api_.makeCurrent(r.context_, r.colour_.data(), GL_UNSIGNED_BYTE, w, h)) {
        throw Error("OSMesaMakeCurrent failed for a " + std::to_string(w) + "x" +
                    std::to_string(h) + " buffer");
      }
    }
    ~Current() {
      const std::lock_guard lock(osmesaMutex());
      api_.makeCurrent(nullptr, nullptr, 0, 0, 0);
    }
    Current(const Current&) = delete;
    Current& operator=(const Current&) = delete;

   private:
    const OSMesaApi& api_;
  };

  // State that never changes, set once while the context is current: the depth test, the mesh
  // uploaded to buffer objects (they live and die with the context; uploading once is ~20 %
  // faster than client arrays re-read at every draw).
  void setUp(const TriangleMesh& mesh) {
    const OSMesaApi& gl = api_;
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

  void destroy() {
    if (context_ == nullptr) return;
    const std::lock_guard lock(osmesaMutex());
    api_.destroyContext(context_);
    context_ = nullptr;
  }

  const OSMesaApi& api_;
  OSMesaContext context_ = nullptr;
  GLsizei indexCount_ = 0;
  std::vector<GLubyte> colour_;  // RGBA, required by OSMesaMakeCurrent, never read
};

}  // namespace

std::unique_ptr<DepthRenderer> makeOSMesaRenderer(const TriangleMesh& mesh) {
  return std::make_unique<OSMesaRenderer>(mesh);
}

}  // namespace semgrasp

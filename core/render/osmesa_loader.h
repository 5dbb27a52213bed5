#pragma once
// Internal to core/render (includes the GL headers; not a public header): libOSMesa opened with
// dlopen at run time, never linked, and every GL function the OSMesa renderers call.
//
// Why dlopen with RTLD_LOCAL: OSMesa's GL entry points must not interpose on the libGL of a
// process that also runs Qt/VTK, and a machine without libOSMesa still runs everything else.
// GL is used only through pointers from OSMesaGetProcAddress; the headers give types and
// constants.
//
// Caveat: OSMesa shares libglapi (the current-context dispatch) with Mesa's GLX, so making an
// OSMesa context current, and unbinding it again, leaves the calling thread with NO current GL
// context: a Qt/VTK context current on that thread is lost. Render from a worker thread, or
// make the window's context current again afterwards.
#define GL_GLEXT_PROTOTYPES  // declares the GL 1.5 buffer functions for decltype; nothing links
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <mutex>
#include <string>

namespace semgrasp::osmesa {

// Every GL function either renderer calls. decltype of the header's prototypes gives the
// pointer types; it is unevaluated, so nothing refers to a GL symbol.
// clang-format off
#define SEMGRASP_GL_FUNCTIONS(X)                                                                  \
  X(glViewport) X(glClearDepth) X(glClearColor) X(glClear) X(glEnable) X(glDisable)               \
  X(glDepthFunc) X(glDepthMask) X(glColorMask) X(glBlendFunc) X(glPolygonOffset) X(glLineWidth)   \
  X(glMatrixMode) X(glLoadMatrixd) X(glLoadIdentity) X(glFrontFace) X(glShadeModel)               \
  X(glLightfv) X(glLightModelfv) X(glLightModeli) X(glColorMaterial)                              \
  X(glEnableClientState) X(glDisableClientState) X(glVertexPointer) X(glNormalPointer)            \
  X(glColorPointer) X(glDrawArrays) X(glDrawElements)                                             \
  X(glGenBuffers) X(glBindBuffer) X(glBufferData) X(glPixelStorei) X(glReadPixels) X(glFinish)    \
  X(glGetIntegerv) X(glGetError)
// clang-format on

struct Api {
  decltype(&OSMesaCreateContextExt) createContextExt = nullptr;
  decltype(&OSMesaMakeCurrent) makeCurrent = nullptr;
  decltype(&OSMesaDestroyContext) destroyContext = nullptr;
  decltype(&OSMesaGetProcAddress) getProcAddress = nullptr;
// NOLINTNEXTLINE(bugprone-macro-parentheses): a declaration, not an expression
#define SEMGRASP_DECLARE(name) decltype(&::name) name = nullptr;
  SEMGRASP_GL_FUNCTIONS(SEMGRASP_DECLARE)
#undef SEMGRASP_DECLARE
};

// Loaded once per process (thread-safe; a failed load is retried on the next call). Throws
// semgrasp::Error naming what is missing and the package to install (libosmesa6).
const Api& api();

// Throws semgrasp::Error "OSMesa backend unavailable: <what> (install libosmesa6)".
[[noreturn]] void unavailable(const std::string& what);

// OSMesa's context and buffer bookkeeping (lazy singletons, the state tracker's drawable table)
// is not documented as thread-safe, so creating, binding and destroying contexts is serialised
// with this mutex. Drawing and reading back run in parallel: each context has its own buffers.
std::mutex& contextMutex();

// An OSMESA_RGBA context asking for `depthBits` of depth (llvmpipe gives at most 24; check
// GL_DEPTH_BITS once bound), destroyed with the object. Not bound to any thread; see Binding.
// How many Contexts exist now: every renderer must destroy its own (tests check it, since Mesa
// loses some bytes per context anyway and a leak report alone cannot tell the two apart).
int liveContexts();

class Context {
 public:
  explicit Context(int depthBits);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  OSMesaContext get() const { return context_; }

 private:
  OSMesaContext context_ = nullptr;
};

// Makes `context` current on the calling thread, drawing into the caller's w x h `buffer` of
// `type` (GL_UNSIGNED_BYTE or GL_FLOAT RGBA); on a size change OSMesa recreates its depth buffer
// to match. Unbinds at scope exit, so the context may be used or destroyed on another thread
// next and no context is left current behind (see the caveat above).
class Binding {
 public:
  Binding(const Context& context, void* buffer, GLenum type, int w, int h);
  ~Binding();
  Binding(const Binding&) = delete;
  Binding& operator=(const Binding&) = delete;
};

}  // namespace semgrasp::osmesa

#include "core/render/osmesa_loader.h"

#include <dlfcn.h>

#include <atomic>
#include <type_traits>

#include "core/common/error.h"

namespace semgrasp::osmesa {
namespace {

Api load() {
  // RTLD_LOCAL keeps OSMesa's GL symbols out of the global namespace (see the header).
  void* lib = nullptr;
  for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}) {
    if ((lib = dlopen(name, RTLD_NOW | RTLD_LOCAL)) != nullptr) break;
  }
  if (lib == nullptr) unavailable("libOSMesa.so.8 not found");
  // Never dlclosed: contexts may live until exit, and llvmpipe keeps threads inside the library.
  Api api;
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

}  // namespace

void unavailable(const std::string& what) {
  throw Error("OSMesa backend unavailable: " + what + " (install libosmesa6)");
}

const Api& api() {
  // Thread-safe one-time load; if it throws, the next call tries again.
  static const Api loaded = load();
  return loaded;
}

std::mutex& contextMutex() {
  static std::mutex m;
  return m;
}

namespace {
std::atomic<int> live{0};
}  // namespace

int liveContexts() { return live.load(); }

Context::Context(int depthBits) {
  const Api& gl = api();
  {
    const std::lock_guard lock(contextMutex());
    context_ = gl.createContextExt(OSMESA_RGBA, depthBits, 0, 0, nullptr);
  }
  if (context_ == nullptr) unavailable("OSMesaCreateContextExt failed");
  ++live;
}

Context::~Context() {
  const std::lock_guard lock(contextMutex());
  api().destroyContext(context_);
  --live;
}

Binding::Binding(const Context& context, void* buffer, GLenum type, int w, int h) {
  const std::lock_guard lock(contextMutex());
  if (!api().makeCurrent(context.get(), buffer, type, w, h)) {
    throw Error("OSMesaMakeCurrent failed for a " + std::to_string(w) + "x" + std::to_string(h) +
                " buffer");
  }
}

Binding::~Binding() {
  const std::lock_guard lock(contextMutex());
  api().makeCurrent(nullptr, nullptr, 0, 0, 0);
}

}  // namespace semgrasp::osmesa

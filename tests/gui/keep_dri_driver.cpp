// Sanitizer builds only. Mesa's GLX unloads its DRI driver (swrast_dri.so) when Qt closes the X
// display, before LeakSanitizer scans at exit. The blocks that the driver's globals still held
// then look leaked, at addresses in no module (two of 56 bytes in every GUI test). Holding the
// driver loaded keeps them reachable from its globals, as they are while it runs. The app started
// as a child process gets the same through sanitizedAppCommand().
#include "tests/gui/keep_dri_driver.h"

#if defined(SEMGRASP_DRI_DRIVER)
#include <dlfcn.h>

namespace {
const bool kDriverKept = dlopen(SEMGRASP_DRI_DRIVER, RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE) != nullptr;
}  // namespace
#endif

namespace semgrasp::test {

std::string sanitizedAppCommand(const std::string& app) {
#if defined(SEMGRASP_DRI_DRIVER) && defined(SEMGRASP_ASAN_RUNTIME)
  // The sanitizer's runtime must come first in LD_PRELOAD.
  return "env LD_PRELOAD='" SEMGRASP_ASAN_RUNTIME " " SEMGRASP_DRI_DRIVER "' " + app;
#else
  return app;
#endif
}

}  // namespace semgrasp::test

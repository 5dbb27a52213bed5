/* For scripts/lsan-tracer-repro.sh --steer: LD_PRELOAD'ed after the ASan runtime into a GUI test,
   it puts the main thread's libLLVM-15 TLS block at 16 mod 4096, the place GCC 12's runtime
   misreads, so the old tracer crash at exit happens in the real GUI process every time instead of
   about one run in 256.

   libLLVM-15 is loaded by dlopen (with Mesa's DRI driver), so its 24 bytes of thread_local are
   malloc'd by glibc in each thread on first use; under ASan that is a 48-byte chunk, and a thread's
   48-byte chunks come in ascending order. So this allocates 24-byte blocks until one ends at
   0xfe0 + 48 = 16 mod 4096, then makes LLVM touch its thread_local (SavePrettyStackState). The
   test then runs as usual, and reuses this LLVM and this block. */
#include <dlfcn.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

void *volatile steer_kept[512]; /* reachable, so LeakSanitizer reports none of them */

__attribute__((constructor)) static void steer(void) {
  void *llvm = dlopen("libLLVM-15.so.1", RTLD_NOW | RTLD_NODELETE);
  void *(*touch_tls)(void) =
      llvm ? (void *(*)(void))dlsym(llvm, "_ZN4llvm20SavePrettyStackStateEv") : NULL;
  if (touch_tls == NULL) {
    fprintf(stderr, "steer: no libLLVM-15.so.1 with SavePrettyStackState\n");
    return;
  }
  int n = 0;
  do steer_kept[n] = malloc(24);
  while ((uintptr_t)steer_kept[n++] % 4096 != 0xfe0 && n < 512);
  touch_tls(); /* the first use of LLVM's thread_local in this thread: glibc mallocs the block */
  fprintf(stderr, "steer: %d blocks placed before LLVM's TLS block\n", n);
}

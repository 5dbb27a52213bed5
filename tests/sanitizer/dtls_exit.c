/* The smallest program that shows LeakSanitizer's tracer crash at exit (issue 24, and
   docs/reliability.md): threads that touched a dlopen'd module's dynamic TLS are still alive when
   the process exits, as Mesa's llvmpipe and Qt's threads are at the end of a GUI test.
   Usage: dtls_exit THREADS MODULE. Built with -fsanitize=address by scripts/lsan-tracer-repro.sh.

   GCC 12's libsanitizer (and LLVM's before commit b1bd52cd, April 2023) guesses in its
   __tls_get_addr interceptor that a block starting at 16 mod 4096 comes from glibc 2.19-2.24's
   __signal_safe_memalign, and takes the 16 bytes before it as that allocator's {start, size}
   header. Since glibc 2.25 the block is a malloc'd chunk, and under ASan those 16 bytes are ASan's
   own chunk header. LeakSanitizer's tracer then scans the "range" it read, an unmapped address,
   and dies with SIGSEGV. A thread's first 48-byte allocation under ASan starts a fresh batch of
   chunks, page-aligned, so here every thread's block is at 16 mod 4096; in a real program only
   some are, which is why the crash looks random. */
#include <dlfcn.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

static void *(*block_address)(void);
static pthread_barrier_t ready;
static pthread_mutex_t mutex = PTHREAD_MUTEX_INITIALIZER;
static int suspected;

static void *worker(void *unused) {
  (void)unused;
  uintptr_t begin = (uintptr_t)block_address(); /* the module's only variable: its block's start */
  if (begin % 4096 == 16) {
    pthread_mutex_lock(&mutex);
    ++suspected;
    pthread_mutex_unlock(&mutex);
  }
  pthread_barrier_wait(&ready);
  for (;;) pause(); /* still running at exit */
  return NULL;
}

int main(int argc, char **argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: %s THREADS MODULE\n", argv[0]);
    return 2;
  }
  int threads = atoi(argv[1]);
  void *module = dlopen(argv[2], RTLD_NOW);
  if (module == NULL) {
    fprintf(stderr, "%s\n", dlerror());
    return 2;
  }
  block_address = (void *(*)(void))dlsym(module, "dtls_block_address");
  pthread_barrier_init(&ready, NULL, (unsigned)threads + 1);
  pthread_attr_t attributes;
  pthread_attr_init(&attributes);
  pthread_attr_setstacksize(&attributes, 1 << 16);
  for (int i = 0; i < threads; ++i) {
    pthread_t thread;
    if (pthread_create(&thread, &attributes, worker, NULL) != 0) return 2;
  }
  pthread_barrier_wait(&ready);
  printf("%d threads alive at exit, %d of their TLS blocks at 16 mod 4096\n", threads, suspected);
  fflush(stdout);
  return 0; /* LeakSanitizer stops the world and scans here */
}

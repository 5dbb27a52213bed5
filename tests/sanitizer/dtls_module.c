/* The module of scripts/lsan-tracer-repro.sh: 48 bytes of global-dynamic TLS. Loaded with
   dlopen, so glibc (2.25 and later) mallocs each thread's block on that thread's first
   __tls_get_addr for it, and ASan's __tls_get_addr interceptor records the block. */
__thread char dtls_block[48];

void *dtls_block_address(void) { return dtls_block; }

#pragma once
// Checksums for file integrity (CRC-32) and content identity (64-bit FNV-1a).
#include <cstdint>
#include <string>
#include <string_view>

namespace semgrasp {

uint32_t crc32(std::string_view bytes, uint32_t seed = 0);

class Fnv1a64 {
 public:
  void add(const void* data, size_t n);
  uint64_t value() const { return h_; }
  std::string hex() const;

 private:
  uint64_t h_ = 0xcbf29ce484222325ULL;
};

}  // namespace semgrasp

#include "tests/fuzz/fuzz_support.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <streambuf>

namespace semgrasp::fuzz {

const std::string& workDir() {
  static const std::string dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    const std::string d = std::string(tmp ? tmp : "/tmp") + "/semgrasp-fuzz-" + std::to_string(::getpid());
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

std::string writeInput(const uint8_t* data, size_t size, const std::string& name) {
  const std::string path = workDir() + "/" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

void silence() {
  struct Null : std::streambuf {
    int overflow(int c) override { return c; }
  };
  static Null null;
  std::cout.rdbuf(&null);
  std::cerr.rdbuf(&null);
}

}  // namespace semgrasp::fuzz

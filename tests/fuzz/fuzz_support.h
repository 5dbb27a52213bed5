#pragma once
// Shared by the fuzz targets (libFuzzer): each writes the fuzzer's bytes to a file, as outside
// data arrives, and calls one reader. A refusal (semgrasp::Error, which names the file) is the
// expected outcome of bad bytes; anything else that escapes (another exception, a crash, a
// sanitizer report, a leak) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

namespace semgrasp::fuzz {

// A folder of this process's own, made once (under $TMPDIR).
const std::string& workDir();

// Writes `size` bytes to workDir()/name and returns the path.
std::string writeInput(const uint8_t* data, size_t size, const std::string& name);

// std::cout and std::cerr go nowhere (a reader that prints must not slow the fuzzer down).
void silence();

}  // namespace semgrasp::fuzz

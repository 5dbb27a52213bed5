#pragma once
// Files are written atomically: into a temporary beside the target, flushed, then renamed, so a
// crash or a full disk never leaves a half-written file under the real name.
#include <string>
#include <string_view>

namespace semgrasp {

void writeFileAtomically(const std::string& path, std::string_view bytes);
std::string readFileBytes(const std::string& path);

}  // namespace semgrasp

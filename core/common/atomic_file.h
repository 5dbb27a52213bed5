#pragma once
// Files are written atomically: into a temporary beside the target, flushed, then renamed, so a
// crash or a full disk never leaves a half-written file under the real name. The temporary is
// an unnamed file (O_TMPFILE) that only gets a name ("<path>.tmp.<pid>") for the instant before
// the rename, so a writer killed while writing leaves nothing behind; one killed in that instant
// leaves a name that the next save of the same file removes (its pid is no longer running).
#include <string>
#include <string_view>

namespace semgrasp {

void writeFileAtomically(const std::string& path, std::string_view bytes);
std::string readFileBytes(const std::string& path);

// The temporaries of `path` that writers which are no longer running left behind.
void removeStaleTemporaries(const std::string& path);

}  // namespace semgrasp

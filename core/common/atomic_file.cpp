#include "core/common/atomic_file.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/common/error.h"

namespace semgrasp {

namespace {
namespace fs = std::filesystem;

std::string temporaryName(const std::string& path) { return path + ".tmp." + std::to_string(::getpid()); }

std::string directoryOf(const std::string& path) {
  const fs::path dir = fs::path(path).parent_path();
  return dir.empty() ? std::string(".") : dir.string();
}

void writeAll(int fd, std::string_view bytes, const std::string& path) {
  const char* p = bytes.data();
  size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw FileError(path, std::string("write failed: ") + std::strerror(errno));
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) throw FileError(path, std::string("flush failed: ") + std::strerror(errno));
}

// Writes `bytes` to an unnamed file in the target's directory and returns it open, or -1 where
// the file system has no O_TMPFILE (the caller then writes the named temporary).
int writeUnnamed(const std::string& path, std::string_view bytes) {
  const int fd = ::open(directoryOf(path).c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
  if (fd < 0) return -1;
  try {
    writeAll(fd, bytes, path);
  } catch (...) {
    ::close(fd);
    throw;
  }
  return fd;
}

// Renames the temporary over the target; on failure removes the temporary and throws.
void renameOver(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) == 0) return;
  const std::string why = std::strerror(errno);
  ::unlink(tmp.c_str());
  throw FileError(path, "rename failed: " + why);
}

// Names the unnamed file `tmp` and renames it over `path` at once: the name exists only between
// these two calls. False when it cannot be named (no /proc); `path` is then untouched.
bool nameAndRename(int fd, const std::string& tmp, const std::string& path) {
  const std::string self = "/proc/self/fd/" + std::to_string(fd);
  ::unlink(tmp.c_str());  // a leftover of this pid's own earlier, killed life
  if (::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, tmp.c_str(), AT_SYMLINK_FOLLOW) != 0) return false;
  renameOver(tmp, path);
  return true;
}

void writeNamed(const std::string& path, const std::string& tmp, std::string_view bytes) {
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw FileError(path, std::string("cannot create temporary file: ") + std::strerror(errno));
  try {
    writeAll(fd, bytes, path);
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  if (::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw FileError(path, "flush failed: " + why);
  }
}

}  // namespace

void removeStaleTemporaries(const std::string& path) {
  const std::string prefix = fs::path(path).filename().string() + ".tmp.";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(directoryOf(path), ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size()) continue;
    const std::string pid = name.substr(prefix.size());
    if (pid.find_first_not_of("0123456789") != std::string::npos || pid.size() > 9) continue;
    if (::kill(static_cast<pid_t>(std::stol(pid)), 0) != 0 && errno == ESRCH) fs::remove(e.path(), ec);
  }
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  removeStaleTemporaries(path);
  const std::string tmp = temporaryName(path);
  bool done = false;
  if (const int fd = writeUnnamed(path, bytes); fd >= 0) {
    try {
      done = nameAndRename(fd, tmp, path);
    } catch (...) {
      ::close(fd);
      throw;
    }
    ::close(fd);
  }
  if (!done) {
    writeNamed(path, tmp, bytes);
    renameOver(tmp, path);
  }
  // The rename itself is made durable too: a power cut must not bring the old file back.
  const int dir = ::open(directoryOf(path).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
}

std::string readFileBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "cannot open for reading (missing or no permission)");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw FileError(path, "read error");
  return ss.str();
}

}  // namespace semgrasp

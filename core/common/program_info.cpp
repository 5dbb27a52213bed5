#include "core/common/program_info.h"

#include <ctime>

namespace semgrasp {

std::string utcTimestamp() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string programVersion() { return SEMGRASP_VERSION; }

}  // namespace semgrasp

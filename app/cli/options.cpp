#include "app/cli/options.h"

#include <sstream>

namespace semgrasp::cli {

std::string numberText(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

std::string numberListText(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : ",") + numberText(x);
  return s;
}

}  // namespace semgrasp::cli

#include "app/cli/args.h"

#include <cmath>
#include <cstdlib>

#include "core/common/error.h"

namespace semgrasp::cli {

Args::Args(const std::vector<std::string>& argv, const std::set<std::string>& flags) {
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a.rfind("--", 0) == 0 && a.size() > 2) {
      std::string key = a.substr(2), value;
      const auto eq = key.find('=');
      if (eq != std::string::npos) {
        value = key.substr(eq + 1);
        key = key.substr(0, eq);
      } else if (flags.count(key) != 0) {
        flags_set_.insert(key);
        continue;
      } else {
        if (i + 1 >= argv.size()) throw UsageError("option --" + key + " needs a value");
        value = argv[++i];
      }
      values_[key] = value;
    } else if (a == "-o") {
      if (i + 1 >= argv.size()) throw UsageError("option -o needs a value");
      values_["output"] = argv[++i];
    } else {
      positionals_.push_back(a);
    }
  }
}

bool Args::has(const std::string& key) const { return values_.count(key) != 0; }

std::string Args::str(const std::string& key, const std::string& fallback) const {
  const auto it = values_.find(key);
  return it == values_.end() ? fallback : it->second;
}

std::string Args::required(const std::string& key) const {
  const auto it = values_.find(key);
  if (it == values_.end()) throw UsageError("missing required option --" + key);
  return it->second;
}

namespace {
double parseNumber(const std::string& key, const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end == nullptr || *end != '\0' || !std::isfinite(v)) {
    throw UsageError("option --" + key + " expects a number, got \"" + s + "\"");
  }
  return v;
}
}  // namespace

double Args::number(const std::string& key, double fallback) const {
  return has(key) ? parseNumber(key, str(key)) : fallback;
}

int Args::integer(const std::string& key, int fallback) const {
  if (!has(key)) return fallback;
  const double v = parseNumber(key, str(key));
  if (v != std::floor(v) || std::abs(v) > 1e9) throw UsageError("option --" + key + " expects a whole number");
  return static_cast<int>(v);
}

std::pair<double, double> Args::pair(const std::string& key) const {
  const std::string s = required(key);
  const auto comma = s.find(',');
  if (comma == std::string::npos) throw UsageError("option --" + key + " expects two numbers as A,B, got \"" + s + "\"");
  return {parseNumber(key, s.substr(0, comma)), parseNumber(key, s.substr(comma + 1))};
}

void Args::allowOnly(const std::set<std::string>& known) const {
  for (const auto& [k, v] : values_) {
    if (known.count(k) == 0) throw UsageError("unknown option --" + (k == "output" ? std::string("o / --output") : k));
  }
  for (const auto& k : flags_set_) {
    if (known.count(k) == 0) throw UsageError("unknown option --" + k);
  }
}

}  // namespace semgrasp::cli

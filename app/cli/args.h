#pragma once
// Command-line arguments of one `semgrasp` sub-command: positionals and --key value options.
// Every option a command reads is declared, so unknown or misspelt options are errors.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace semgrasp::cli {

class Args {
 public:
  // `flags` take no value (e.g. --quiet); every other --key takes one value.
  Args(const std::vector<std::string>& argv, const std::set<std::string>& flags = {});

  const std::vector<std::string>& positionals() const { return positionals_; }
  bool has(const std::string& key) const;
  std::string str(const std::string& key, const std::string& fallback = "") const;
  std::string required(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  int integer(const std::string& key, int fallback) const;
  // "A,B" -> two numbers (e.g. --view 30,90).
  std::pair<double, double> pair(const std::string& key) const;
  bool flag(const std::string& key) const { return flags_set_.count(key) > 0; }
  // Throws InvalidArgument naming any option not in `known` (flags included).
  void allowOnly(const std::set<std::string>& known) const;

 private:
  std::vector<std::string> positionals_;
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_set_;
};

}  // namespace semgrasp::cli

#pragma once
// Command-line arguments of one `semgrasp` sub-command: positionals and --key value options,
// read against the options the command declares (app/cli/options.h). An option that is not
// declared, two of a group that exclude each other, or a required one missing is a UsageError;
// code that reads an option it did not declare is a bug, reported as std::logic_error.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "app/cli/options.h"

namespace semgrasp::cli {

class Args {
 public:
  // Reads argv as written in one form with these options. `form` names it (UsageForm::select).
  Args(const std::vector<std::string>& argv, Options options, std::string form = "");

  // Reads argv in the form it is written in: the first whose selector matches (its subcommand is
  // the first positional, or its option is given), else the one without a selector. When none
  // applies (an unknown or missing subcommand) the options of every form are accepted and form()
  // is "", for the command to say what is wrong with its positionals.
  static Args inForms(const std::vector<std::string>& argv, const std::vector<UsageForm>& forms);

  const std::string& form() const { return form_; }
  const std::vector<std::string>& positionals() const { return positionals_; }
  bool has(const std::string& key) const;  // given (a flag: set)
  std::string str(const std::string& key, const std::string& fallback = "") const;
  std::string required(const std::string& key) const;
  double number(const std::string& key, double fallback) const;
  int integer(const std::string& key, int fallback) const;
  // "A,B" -> two numbers (e.g. --view 30,90).
  std::pair<double, double> pair(const std::string& key) const;
  bool flag(const std::string& key) const;

 private:
  Args(const std::vector<std::string>& argv, Options options, std::string form, bool strict);
  const Option& declared(const std::string& key) const;  // std::logic_error if not
  const Option& declared(const std::string& key, bool flag) const;  // ... or not of that kind

  Options options_;
  std::string form_;
  std::vector<std::string> positionals_;
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_set_;
};

// For a command whose forms are subcommands (db, map): the subcommand, after refusing none, an
// unknown one (naming `list`, e.g. "list, show, export") or other than one `file` after it.
const std::string& subcommandOf(const Args& args, const std::string& command, const std::string& list, const std::string& file);

}  // namespace semgrasp::cli

#include "app/cli/args.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "core/common/error.h"

namespace semgrasp::cli {
namespace {

// A declaration that cannot be read as intended is the command's bug, not the user's.
void checkDeclaration(const Options& options) {
  for (size_t i = 0; i < options.size(); ++i) {
    const Option& o = options[i];
    auto bad = [&](const std::string& why) { throw std::logic_error("option --" + o.name + " is declared " + why); };
    if (o.name.empty() || o.name[0] == '-') bad("without a name (or with its dashes)");
    for (size_t j = 0; j < i; ++j)
      if (options[j].name == o.name) bad("twice");
    if (o.isFlag() && o.required) bad("a required flag");
    if (!o.parent.empty() && findOption(options, o.parent) == nullptr) bad("under --" + o.parent + ", which is not declared");
    if (!o.group.empty() && !o.parent.empty()) bad("both in a group and under another option");
    for (const Option& p : options)
      if (p.group == o.group && !o.group.empty() && p.required != o.required) bad("in group " + o.group + " that is half required");
  }
}

// "--approach LAT,LON and --pose x,y,z,qw,qx,qy,qz"
std::string groupNames(const Options& options, const std::string& group) {
  std::vector<std::string> names;
  for (const Option& o : options)
    if (o.group == group) names.push_back(o.spelling() + (o.isFlag() ? "" : " " + o.value));
  std::string s;
  for (size_t i = 0; i < names.size(); ++i) s += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return s;
}

double parseNumber(const std::string& key, const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end == nullptr || *end != '\0' || !std::isfinite(v)) {
    throw UsageError("option --" + key + " expects a number, got \"" + s + "\"");
  }
  return v;
}

}  // namespace

Args::Args(const std::vector<std::string>& argv, Options options, std::string form)
    : Args(argv, std::move(options), std::move(form), true) {}

Args::Args(const std::vector<std::string>& argv, Options options, std::string form, bool strict)
    : options_(std::move(options)), form_(std::move(form)) {
  checkDeclaration(options_);
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    const bool longOption = a.rfind("--", 0) == 0 && a.size() > 2;
    if (!longOption && a != "-o") {
      positionals_.push_back(a);
      continue;
    }
    std::string key = longOption ? a.substr(2) : "output", value;
    const auto eq = longOption ? key.find('=') : std::string::npos;
    if (eq != std::string::npos) {
      value = key.substr(eq + 1);
      key = key.substr(0, eq);
    }
    const Option* o = findOption(options_, key);
    if (o == nullptr && strict) throw UsageError("unknown option " + (key == "output" ? std::string("-o / --output") : "--" + key));
    if (o != nullptr && o->isFlag()) {
      if (eq != std::string::npos) throw UsageError("option --" + key + " takes no value");
      flags_set_.insert(key);
      continue;
    }
    if (eq == std::string::npos) {
      if (i + 1 >= argv.size()) throw UsageError("option " + (longOption ? a : "-o") + " needs a value");
      value = argv[++i];
    }
    values_[key] = value;
  }
  if (!strict) return;
  // In declaration order, so the first problem a reader of the usage would see is the one named.
  std::set<std::string> groupsSeen;
  for (const Option& o : options_) {
    if (!o.group.empty()) {
      if (!groupsSeen.insert(o.group).second) continue;
      int given = 0;
      for (const Option& m : options_) given += m.group == o.group && has(m.name);
      if (given > 1 || (given == 0 && o.required))
        throw UsageError(std::string(o.required ? "give exactly one of " : "give at most one of ") + groupNames(options_, o.group));
    } else if (o.required && !has(o.name) && (o.parent.empty() || has(o.parent))) {
      throw UsageError("missing required option --" + o.name);
    }
  }
}

Args Args::inForms(const std::vector<std::string>& argv, const std::vector<UsageForm>& forms) {
  if (forms.size() == 1) return Args(argv, forms.front().options, forms.front().select);
  Options all;
  for (const UsageForm& f : forms)
    for (const Option& o : f.options)
      if (findOption(all, o.name) == nullptr) all.push_back(o);
  const Args loose(argv, all, "", false);
  for (const UsageForm& f : forms) {
    const bool byOption = f.select.rfind("--", 0) == 0;
    if (byOption ? loose.values_.count(f.select.substr(2)) + loose.flags_set_.count(f.select.substr(2)) > 0
                 : !f.select.empty() && !loose.positionals_.empty() && loose.positionals_.front() == f.select)
      return Args(argv, f.options, f.select);
  }
  for (const UsageForm& f : forms)
    if (f.select.empty()) return Args(argv, f.options, f.select);
  return loose;
}

const Option& Args::declared(const std::string& key) const {
  const Option* o = findOption(options_, key);
  if (o == nullptr) throw std::logic_error("option --" + key + " is read but not declared" + (form_.empty() ? "" : " in form " + form_));
  return *o;
}

const Option& Args::declared(const std::string& key, bool flag) const {
  const Option& o = declared(key);
  if (o.isFlag() != flag) throw std::logic_error("option --" + key + (flag ? " takes a value but is read as a flag" : " is a flag but is read as a value"));
  return o;
}

bool Args::has(const std::string& key) const {
  return declared(key).isFlag() ? flags_set_.count(key) != 0 : values_.count(key) != 0;
}

bool Args::flag(const std::string& key) const {
  declared(key, true);
  return flags_set_.count(key) != 0;
}

std::string Args::str(const std::string& key, const std::string& fallback) const {
  declared(key, false);
  const auto it = values_.find(key);
  return it == values_.end() ? fallback : it->second;
}

std::string Args::required(const std::string& key) const {
  declared(key, false);
  const auto it = values_.find(key);
  if (it == values_.end()) throw UsageError("missing required option --" + key);
  return it->second;
}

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

const std::string& subcommandOf(const Args& args, const std::string& command, const std::string& list, const std::string& file) {
  if (args.form().empty())  // no subcommand, or none of the forms'
    throw UsageError(args.positionals().empty() ? "name a " + command + " subcommand (" + list + ")"
                                                : "unknown " + command + " subcommand '" + args.positionals()[0] + "' (" + list + ")");
  if (args.positionals().size() != 2) throw UsageError(command + " " + args.form() + " takes one " + file);
  return args.positionals()[0];
}

}  // namespace semgrasp::cli

#pragma once
// The options of a `semgrasp` command, declared once: Args reads the command line against them
// and the usage shown by `semgrasp help NAME` is generated from them, so the two cannot drift.
#include <string>
#include <utility>
#include <vector>

namespace semgrasp::cli {

struct Option {
  std::string name;         // without the leading "--"; "output" is also written -o
  std::string value;        // its value as the usage shows it ("MAP", "DEG"); "" for a flag
  std::string defaultText;  // what applies when it is not given, for `help NAME` ("" if nothing)
  std::string help;         // one line for `help NAME`
  bool required = false;    // under a parent: required whenever the parent is given
  std::string group;        // options of one group exclude each other; required ones: give exactly one
  std::string parent;       // only meaningful with that option (shown inside its brackets)

  Option(std::string name_, std::string value_, std::string defaultText_, std::string help_, bool required_ = false)
      : name(std::move(name_)), value(std::move(value_)), defaultText(std::move(defaultText_)), help(std::move(help_)),
        required(required_) {}
  Option inGroup(std::string g) const {
    Option o = *this;
    o.group = std::move(g);
    return o;
  }
  Option under(std::string p) const {
    Option o = *this;
    o.parent = std::move(p);
    return o;
  }
  bool isFlag() const { return value.empty(); }
  std::string spelling() const { return name == "output" ? "-o" : "--" + name; }  // as the usage writes it
};

using Options = std::vector<Option>;

// A command's own options around the shared groups: `Options{...} + pregraspOptions() + Options{...}`.
inline Options operator+(Options a, const Options& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Defaults as the help shows them, taken from the parameter structs so they cannot drift:
// 0.5 -> "0.5", {0, 0.8} -> "0,0.8".
std::string numberText(double v);
std::string numberListText(const std::vector<double>& v);

// nullptr when `options` has no option of that name.
inline const Option* findOption(const Options& options, const std::string& name) {
  for (const Option& o : options)
    if (o.name == name) return &o;
  return nullptr;
}

// One way of writing a command. Most commands have one; `db list|show|export` has one per
// subcommand, and `render` one for a depth view and one for a grasp file.
struct UsageForm {
  Options options;
  std::string operands;  // the positional arguments after the command and subcommand ("DB", "[NAME...]")
  std::string select;    // "" for the only (or the fallback) form, a subcommand ("list"), or an option ("--grasp")
  std::string remark;    // printed after the form's last line ("(fields of moveit_msgs/Grasp)")

  UsageForm(Options options_, std::string operands_ = "", std::string select_ = "", std::string remark_ = "")
      : options(std::move(options_)), operands(std::move(operands_)), select(std::move(select_)), remark(std::move(remark_)) {}
};

}  // namespace semgrasp::cli

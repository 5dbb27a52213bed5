#include "app/cli/usage_text.h"

#include <sstream>

namespace semgrasp::cli {
namespace {

// Where a usage line may wrap: between options, never inside "--name VALUE".
constexpr char kBreak = '\x1f';

std::string word(const Option& o) { return o.spelling() + (o.isFlag() ? "" : " " + o.value); }

std::string bracketed(const Option& o, const Options& all);

// "--json FILE [--per-trial yes]": an option with the ones that only mean something with it.
std::string withChildren(const Option& o, const Options& all) {
  std::string s = word(o);
  for (const Option& c : all)
    if (c.parent == o.name) s += kBreak + bracketed(c, all);
  return s;
}

std::string bracketed(const Option& o, const Options& all) {
  const std::string s = withChildren(o, all);
  return o.required ? s : "[" + s + "]";
}

// "(--approach LAT,LON [--aim X,Y,Z] | --pose x,y,z,qw,qx,qy,qz)", or [...] when optional.
std::string group(const Option& first, const Options& all) {
  std::string s;
  for (const Option& m : all)
    if (m.group == first.group) s += (s.empty() ? "" : std::string(1, kBreak) + "| ") + withChildren(m, all);
  return first.required ? "(" + s + ")" : "[" + s + "]";
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream in(s);
  while (std::getline(in, item, sep)) out.push_back(item);
  return out;
}

// Appends `words` to `out` as lines of at most `width` columns (a longer word gets a line of its
// own); every line after the first starts with `indent`. `first` may end in its own padding.
void wrap(const std::string& first, const std::vector<std::string>& words, const std::string& indent, size_t width,
          std::string& out) {
  std::string line = first;
  bool fresh = true;  // nothing but the indent (or the first word) on the line yet
  for (const std::string& w : words) {
    if (!fresh && line.size() + 1 + w.size() > width) {
      out += line + '\n';
      line = indent + w;
    } else {
      line += (line.empty() || line.back() == ' ' ? "" : " ") + w;
    }
    fresh = false;
  }
  out += line + '\n';
}

}  // namespace

std::string usageLines(const std::string& command, const UsageForm& form, size_t width) {
  const std::string head = "semgrasp " + command;
  std::string first = head;
  if (!form.select.empty() && form.select.rfind("--", 0) != 0) first += " " + form.select;
  if (!form.operands.empty()) first += " " + form.operands;
  std::string items;
  std::vector<std::string> groupsShown;
  for (const Option& o : form.options) {
    if (!o.parent.empty()) continue;  // shown inside its parent's brackets
    std::string item;
    if (o.group.empty()) {
      item = bracketed(o, form.options);
    } else {
      bool shown = false;
      for (const auto& g : groupsShown) shown = shown || g == o.group;
      if (shown) continue;
      groupsShown.push_back(o.group);
      item = group(o, form.options);
    }
    items += (items.empty() ? "" : std::string(1, kBreak)) + item;
  }
  const std::string indent(head.size() + 1, ' ');
  std::string out;
  wrap(first, items.empty() ? std::vector<std::string>{} : split(items, kBreak), indent, width, out);
  out.pop_back();  // the caller ends the last line
  if (!form.remark.empty()) {
    const size_t lastLine = out.rfind('\n') == std::string::npos ? 0 : out.rfind('\n') + 1;
    out += out.size() - lastLine + 3 + form.remark.size() <= width ? "   " + form.remark : "\n" + indent + form.remark;
  }
  return out;
}

std::string usageText(const CommandInfo& info) {
  std::string out;
  for (const UsageForm& f : info.forms) out += (out.empty() ? "" : "\n") + usageLines(info.name, f);
  if (!info.notes.empty())
    for (const std::string& line : split(info.notes, '\n')) out += "\n  " + line;
  return out;
}

std::string helpText(const CommandInfo& info) {
  Options all;  // every form's, each once, children after their parent
  for (const UsageForm& f : info.forms)
    for (const Option& o : f.options)
      if (findOption(all, o.name) == nullptr) all.push_back(o);
  if (all.empty()) return usageText(info);
  std::string out = usageText(info) + "\n\noptions:\n";
  constexpr size_t kHelpColumn = 30;
  const auto add = [&](const Option& o, size_t depth, const auto& self) -> void {
    std::string left = std::string(2 + 2 * depth, ' ') + word(o);
    left += left.size() + 2 <= kHelpColumn ? std::string(kHelpColumn - left.size(), ' ') : "  ";
    std::string help = o.help;
    if (!o.defaultText.empty()) help += " (default: " + o.defaultText + ")";
    wrap(left, split(help, ' '), std::string(kHelpColumn, ' '), kUsageWidth, out);
    for (const Option& c : all)
      if (c.parent == o.name) self(c, depth + 1, self);
  };
  for (const Option& o : all)
    if (o.parent.empty()) add(o, 0, add);
  out.pop_back();
  return out;
}

}  // namespace semgrasp::cli

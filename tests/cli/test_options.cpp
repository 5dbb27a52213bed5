// The option tables: every command's usage is generated from the options it declares, names all
// of them, fits the width, and an option a command does not declare is refused by name. Args
// itself: required options, groups that exclude each other, and reading an undeclared option is
// a bug (std::logic_error), not a silent fallback.
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/usage_text.h"
#include "core/common/atomic_file.h"
#include "core/common/error.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_support.h"

namespace semgrasp {
namespace {
using cli::Args;
using test::lines;
using cli::Option;
using cli::Options;

// True when `text` names `spelling` as a whole word ("--seed" is not named by "--ceiling-seed").
bool names(const std::string& text, const std::string& spelling) {
  for (size_t at = text.find(spelling); at != std::string::npos; at = text.find(spelling, at + 1)) {
    const char before = at == 0 ? ' ' : text[at - 1];
    const size_t end = at + spelling.size();
    const char after = end == text.size() ? ' ' : text[end];
    if (std::string(" [(|\n").find(before) != std::string::npos && std::string(" ])\n").find(after) != std::string::npos)
      return true;
  }
  return false;
}

TEST(CommandOptions, EveryUsageNamesEveryDeclaredOption) {
  ASSERT_GE(cli::commands().size(), 16u);
  for (const auto& [name, info] : cli::commands()) {
    ASSERT_FALSE(info.forms.empty()) << name;
    const std::string help = cli::helpText(info);
    for (const auto& form : info.forms) {
      const std::string usage = cli::usageLines(name, form);
      EXPECT_EQ(usage.rfind("semgrasp " + name, 0), 0u) << usage;
      for (const Option& o : form.options) {
        EXPECT_TRUE(names(usage, o.spelling() + (o.isFlag() ? "" : " " + o.value))) << name << " usage lacks " << o.name << ":\n" << usage;
        EXPECT_FALSE(o.help.empty()) << name << " --" << o.name << " has no help";
      }
    }
    // `help NAME` and `NAME --help` print the same generated text.
    const test::CliRun viaHelp = test::runCli({"help", name}), viaFlag = test::runCli({name, "--help"});
    EXPECT_EQ(viaHelp.code, 0);
    EXPECT_EQ(viaHelp.out, help + "\n");
    EXPECT_EQ(viaFlag.out, viaHelp.out);
  }
}

TEST(CommandOptions, DeclarationsAreWellFormed) {
  for (const auto& [name, info] : cli::commands()) {
    Options all;
    for (const auto& form : info.forms) {
      // Args checks a declaration before reading: a duplicate, a parent not declared or a required
      // flag is a std::logic_error; with no arguments only a usage error may follow.
      try {
        const Args args({}, form.options, form.select);
      } catch (const UsageError&) {
      }
      for (const Option& o : form.options) {
        const Option* seen = cli::findOption(all, o.name);
        if (seen != nullptr) EXPECT_EQ(seen->isFlag(), o.isFlag()) << name << " --" << o.name << ": a flag in one form only";
        else all.push_back(o);
      }
    }
  }
}

TEST(CommandOptions, UsageLinesFitAndContinueUnderTheCommand) {
  for (const auto& [name, info] : cli::commands()) {
    const std::string indent(std::string("semgrasp " + name + " ").size(), ' ');
    for (const auto& form : info.forms) {
      const auto ls = lines(cli::usageLines(name, form));
      for (size_t i = 0; i < ls.size(); ++i) {
        EXPECT_LE(ls[i].size(), cli::kUsageWidth) << ls[i];
        if (i == 0) continue;
        EXPECT_EQ(ls[i].rfind(indent, 0), 0u) << ls[i];
        EXPECT_NE(ls[i][indent.size()], ' ') << ls[i];
      }
    }
    // The option list too (the notes are the commands' own text, kept as written).
    const std::string help = cli::helpText(info);
    const size_t list = help.find("\noptions:\n");
    if (list == std::string::npos) continue;
    for (const auto& l : lines(help.substr(list))) EXPECT_LE(l.size(), cli::kUsageWidth) << name << ": " << l;
  }
}

// What the old hand-written usage showed and the generated one must keep: alternatives,
// nesting and the forms of commands with modes.
TEST(CommandOptions, GeneratedUsageKeepsAlternativesAndForms) {
  const auto& table = cli::commands();
  const std::string grasp = cli::usageText(table.at("grasp"));
  EXPECT_NE(grasp.find("(--approach LAT,LON [--aim X,Y,Z] [--distance M] [--roll DEG]"), std::string::npos) << grasp;
  EXPECT_NE(grasp.find("| --pose x,y,z,qw,qx,qy,qz)"), std::string::npos) << grasp;
  EXPECT_NE(grasp.find("[--image PNG [--size WxH]]"), std::string::npos) << grasp;
  EXPECT_NE(cli::usageText(table.at("eval-plan")).find("[--registered-parts | --target-parts | --no-parts]"), std::string::npos);
  EXPECT_NE(cli::usageText(table.at("eval-approach")).find("[--json FILE [--per-trial yes]]"), std::string::npos);
  const std::string db = cli::usageText(table.at("db"));
  for (const char* form : {"semgrasp db list DB\n", "semgrasp db show DB (--object OBJECT --label TASK | --id N)\n",
                           "semgrasp db export DB --id N -o FILE.json   (fields of moveit_msgs/Grasp)"})
    EXPECT_NE(db.find(form), std::string::npos) << db;
  const std::string render = cli::usageText(table.at("render"));
  EXPECT_NE(render.find("semgrasp render --object OBJECT --view LAT,LON -o PNG"), std::string::npos) << render;
  EXPECT_NE(render.find("semgrasp render --grasp GRASP.json -o PNG"), std::string::npos) << render;
  EXPECT_NE(cli::usageText(table.at("map")).find("semgrasp map remove-grasp MAP --entry I [--index K]"), std::string::npos);
  // The notes follow the usage lines; `help` adds the options with their defaults.
  const std::string help = cli::helpText(table.at("plan"));
  EXPECT_NE(help.find("\n  --target: a bundled name"), std::string::npos) << help;
  EXPECT_NE(help.find("\noptions:\n  --map MAP "), std::string::npos) << help;
  EXPECT_NE(help.find("annealing iterations per chain, shared by the exemplars (default: 3000)"), std::string::npos) << help;
}

// The drift the tables fixed: options every command accepted but its usage did not list.
TEST(CommandOptions, OptionsOnceAcceptedSilentlyAreListed) {
  const auto& table = cli::commands();
  const std::string plan = cli::usageText(table.at("plan"));
  for (const char* o : {"--mu MU", "--hand SIDECAR.json", "--models DIR"}) EXPECT_TRUE(names(plan, o)) << o;
  const std::string evalPlan = cli::usageText(table.at("eval-plan"));
  for (const char* o : {"--ceiling-jitter FRACTION", "--ceiling-mu MU", "--no-table", "--no-part-aims", "--hand SIDECAR.json"})
    EXPECT_TRUE(names(evalPlan, o)) << o;
  EXPECT_TRUE(names(cli::usageText(table.at("render")), "--mu MU"));
}

// Every form of every command refuses an option it does not declare, naming it, before any work.
TEST(CommandOptions, AnUndeclaredOptionIsRefusedByName) {
  for (const auto& [name, info] : cli::commands()) {
    for (const auto& form : info.forms) {
      cli::Argv argv{name};
      if (!form.select.empty()) argv.insert(argv.end(), {form.select, "x"});  // a subcommand and its operand, or --grasp x
      argv.insert(argv.end(), {"--no-such-option", "1"});
      EXPECT_TRUE(test::refused(argv, cli::kExitUsage, "unknown option --no-such-option")) << name << " " << form.select;
    }
  }
  EXPECT_TRUE(test::refused({"objects", "-o", "x"}, cli::kExitUsage, "unknown option -o / --output"));
  EXPECT_TRUE(test::refused({"plan", "--mapp", "x"}, cli::kExitUsage, "unknown option --mapp"));
  // The usage follows the message.
  const test::CliRun r = test::runCli({"plan", "--mapp", "x"});
  EXPECT_NE(r.err.find("usage:\nsemgrasp plan --map MAP --target OBJECT --task LABEL [--yaw DEG]"), std::string::npos) << r.err;
}

TEST(CommandOptions, RequiredOptionsAndGroupsAreCheckedFromTheTable) {
  EXPECT_TRUE(test::refused({"render", "--view", "1,2", "-o", "x.png"}, cli::kExitUsage, "missing required option --object"));
  EXPECT_TRUE(test::refused({"render", "--grasp", "g.json"}, cli::kExitUsage, "missing required option --output"));
  EXPECT_TRUE(test::refused({"db", "export", "x.db", "-o", "f.json"}, cli::kExitUsage, "missing required option --id"));
  EXPECT_TRUE(test::refused({"db", "show", "x.db", "--object", "mug"}, cli::kExitUsage, "missing required option --label"));
  EXPECT_TRUE(test::refused({"db", "show", "x.db", "--object", "mug", "--label", "t", "--id", "3"}, cli::kExitUsage,
                            "give exactly one of --object OBJECT and --id N"));
  EXPECT_TRUE(test::refused({"map", "remove-grasp", "x.sgmap"}, cli::kExitUsage, "missing required option --entry"));
  EXPECT_TRUE(test::refused({"eval-plan", "--target-parts", "--no-parts"}, cli::kExitUsage,
                            "give at most one of --registered-parts, --target-parts and --no-parts"));
  for (const char* bad : {"-1", "2.5"})
    EXPECT_TRUE(test::refused({"eval-plan", "--no-ceiling", "--restart-work", bad}, cli::kExitUsage,
                              "and --restart-work must be whole numbers, not negative"))
        << bad;
  EXPECT_TRUE(test::refused({"db", "lst", "x.db"}, cli::kExitUsage, "unknown db subcommand 'lst' (list, show, export)"));
  EXPECT_TRUE(test::refused({"map", "shw", "x.sgmap"}, cli::kExitUsage, "unknown map subcommand 'shw' (show, remove-grasp)"));
  EXPECT_TRUE(test::refused({"grasp", "--object", "ycb_025_mug", "--no-table=yes", "--approach", "1,2"}, cli::kExitUsage,
                            "option --no-table takes no value"));
}

// docs/cli.md quotes every command's usage lines as the tool prints them.
TEST(CommandOptions, TheReferenceQuotesTheGeneratedUsage) {
  const std::string doc = readFileBytes(test::dataDir() + "/../../docs/cli.md");
  for (const auto& [name, info] : cli::commands())
    for (const auto& form : info.forms) {
      const std::string usage = cli::usageLines(name, form);
      EXPECT_NE(doc.find("\n" + usage + "\n"), std::string::npos)
          << "docs/cli.md lacks the usage of " << name << " (copy it from semgrasp help " << name << "):\n" << usage;
    }
}

const Options kDeclared = {{"map", "MAP", "", "a map", true},
                           {"yaw", "DEG", "0", "a turn"},
                           {"quiet", "", "", "a flag"},
                           Option("a", "A", "", "one way", true).inGroup("way"),
                           Option("b", "B", "", "the other", true).inGroup("way"),
                           Option("c", "C", "", "needed with a", true).under("a")};

TEST(Args, ReadsTheDeclaredOptions) {
  const Args a({"pos", "--map", "m", "--yaw=30", "--quiet", "--b", "1"}, kDeclared);
  EXPECT_EQ(a.positionals(), std::vector<std::string>{"pos"});
  EXPECT_EQ(a.str("map"), "m");
  EXPECT_DOUBLE_EQ(a.number("yaw", 0), 30.0);
  EXPECT_TRUE(a.flag("quiet"));
  EXPECT_TRUE(a.has("quiet"));
  EXPECT_FALSE(a.has("a"));
  EXPECT_EQ(a.str("c", "none"), "none");
}

TEST(Args, ReadingAnUndeclaredOptionIsABug) {
  const Args a({"--map", "m", "--a", "1", "--c", "2"}, kDeclared);
  EXPECT_THROW((void)a.has("mapp"), std::logic_error);
  EXPECT_THROW((void)a.str("threads"), std::logic_error);
  EXPECT_THROW((void)a.number("seed", 1), std::logic_error);
  EXPECT_THROW((void)a.integer("seed", 1), std::logic_error);
  EXPECT_THROW((void)a.flag("no-table"), std::logic_error);
  EXPECT_THROW((void)a.required("label"), std::logic_error);
  EXPECT_THROW((void)a.pair("view"), std::logic_error);
  EXPECT_THROW((void)a.flag("map"), std::logic_error) << "a value option read as a flag";
  EXPECT_THROW((void)a.str("quiet"), std::logic_error) << "a flag read as a value";
  EXPECT_THROW(Args({}, Options{{"x", "", "", "a"}, {"x", "N", "", "b"}}), std::logic_error) << "declared twice";
  EXPECT_THROW(Args({}, Options{Option("x", "N", "", "a").under("y")}), std::logic_error) << "parent not declared";
}

TEST(Args, RefusesWhatTheTableDoesNotAllow) {
  auto refusal = [](const std::vector<std::string>& argv) -> std::string {
    try {
      const Args a(argv, kDeclared);
    } catch (const UsageError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(refusal({"--map", "m", "--a", "1", "--c", "2"}), "");
  EXPECT_EQ(refusal({"--a", "1", "--c", "2"}), "missing required option --map");
  EXPECT_EQ(refusal({"--map", "m"}), "give exactly one of --a A and --b B");
  EXPECT_EQ(refusal({"--map", "m", "--a", "1", "--b", "2", "--c", "3"}), "give exactly one of --a A and --b B");
  EXPECT_EQ(refusal({"--map", "m", "--a", "1"}), "missing required option --c");
  EXPECT_EQ(refusal({"--map", "m", "--b", "1", "--bogus", "2"}), "unknown option --bogus");
  EXPECT_EQ(refusal({"--map", "m", "--b", "1", "--bogus"}), "unknown option --bogus");
  EXPECT_EQ(refusal({"--map", "m", "--b", "1", "-o", "x"}), "unknown option -o / --output");
  EXPECT_EQ(refusal({"--map", "m", "--b", "1", "--yaw"}), "option --yaw needs a value");
  EXPECT_EQ(refusal({"--map", "m", "--b", "1", "--quiet=1"}), "option --quiet takes no value");
}

TEST(Args, PicksTheFormBySubcommandOrOption) {
  const std::vector<cli::UsageForm> forms = {{Options{{"json", "FILE", "", "j"}}, "MAP", "show"},
                                             {Options{{"grasp", "G", "", "g", true}, {"size", "WxH", "", "s"}}, "", "--grasp"},
                                             {Options{{"view", "LAT,LON", "", "v"}}}};
  EXPECT_EQ(Args::inForms({"show", "m", "--json", "f"}, forms).form(), "show");
  EXPECT_EQ(Args::inForms({"--size", "9x9", "--grasp", "g"}, forms).form(), "--grasp");
  EXPECT_EQ(Args::inForms({"--view", "1,2"}, forms).form(), "");
  EXPECT_THROW(Args::inForms({"show", "m", "--view", "1,2"}, forms), UsageError) << "an option of another form";
  EXPECT_THROW(Args::inForms({"--view", "1,2", "--size", "9x9"}, forms), UsageError);
}

}  // namespace
}  // namespace semgrasp

// The synopsis of `seamline-cli --help` (its footer) and of docs/man/seamline-cli.1
// against the CLI11 parser itself, as each `COMMAND --help` lists it: every command
// and every option of every command appears in both, each with the parser's
// choices where a synopsis lists them (a|b|c), and neither names a command, an
// option or a choice the parser does not know.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "e2e/cli_run.h"

namespace {

using seamline::e2e::CliRun;
using seamline::e2e::slurp;

std::string dir() { return seamline::e2e::dir("seamline-synopsis-"); }
CliRun cli(const std::string& args) { return seamline::e2e::runCli(dir(), args); }

using Words = std::set<std::string>;

// What the parser of one command takes: options and their choices.
struct ParserView {
  Words options;
  std::map<std::string, Words> choices;
};

Words splitOn(const std::string& text, char sep) {
  Words out;
  std::stringstream s(text);
  for (std::string w; std::getline(s, w, sep);)
    if (!w.empty()) out.insert(w);
  return out;
}

// The part of a help text before the footer.
std::string ownHelp(const std::string& help) { return help.substr(0, help.find("\nCommands (")); }

ParserView parserOf(const std::string& help) {
  ParserView v;
  const std::string own = ownHelp(help);
  const std::size_t options = own.find("\nOptions:\n");
  EXPECT_NE(options, std::string::npos) << help;
  std::stringstream s(own.substr(options == std::string::npos ? 0 : options));
  static const std::regex line(R"(^  (-[A-Za-z0-9],)?(--?[a-z][a-z0-9-]*)( ([A-Za-z.|:_]+):\{([^}]*)\})?)");
  for (std::string l; std::getline(s, l);) {
    std::smatch m;
    if (!std::regex_search(l, m, line)) continue;
    if (m[1].matched) v.options.insert(m[1].str().substr(0, 2));
    v.options.insert(m[2].str());
    if (m[5].matched) v.choices[m[2].str()] = splitOn(m[5].str(), ',');
  }
  return v;
}

Words commandsOf(const std::string& topHelp) {
  Words out;
  const std::size_t at = topHelp.find("\nSubcommands:\n");
  EXPECT_NE(at, std::string::npos) << topHelp;
  std::stringstream s(ownHelp(topHelp).substr(at == std::string::npos ? 0 : at + 14));
  static const std::regex line(R"(^  ([a-z][a-z-]*) )");
  for (std::string l; std::getline(s, l);) {
    std::smatch m;
    if (std::regex_search(l, m, line)) out.insert(m[1].str());
  }
  return out;
}

// What a synopsis says of one command, over all its forms.
struct SynopsisView {
  Words options;
  std::vector<std::pair<std::string, Words>> choices;  // option, the a|b|c listed after it
};

// Forms "seamline-cli WORD ..." (continuation lines joined), by WORD; the top-level
// options (seamline-cli --version) under "".
std::map<std::string, SynopsisView> synopsisOf(const std::vector<std::string>& forms) {
  std::map<std::string, SynopsisView> out;
  static const std::regex option(R"((^|[\s\[])(--?[a-z][a-z0-9-]*))");
  static const std::regex choice(R"((--[a-z][a-z0-9-]*) ([a-z0-9_]+(\|[a-z0-9_]+)+))");
  for (const std::string& f : forms) {
    std::string rest = f.substr(std::string("seamline-cli ").size());
    const std::string first = rest.substr(0, rest.find(' '));
    const std::string command = first[0] == '-' ? "" : first;
    if (!command.empty()) rest = rest.substr(first.size());
    SynopsisView& v = out[command];
    for (std::sregex_iterator i(rest.begin(), rest.end(), option), e; i != e; ++i) v.options.insert((*i)[2].str());
    for (std::sregex_iterator i(rest.begin(), rest.end(), choice), e; i != e; ++i)
      v.choices.emplace_back((*i)[1].str(), splitOn((*i)[2].str(), '|'));
  }
  return out;
}

std::vector<std::string> footerForms(const std::string& topHelp) {
  const std::size_t from = topHelp.find("\nCommands ("), to = topHelp.find("\nExit codes:");
  EXPECT_TRUE(from != std::string::npos && to != std::string::npos) << topHelp;
  std::stringstream s(topHelp.substr(from + 1, to - from));
  std::vector<std::string> forms;
  for (std::string l; std::getline(s, l);) {
    if (l.rfind("  seamline-cli ", 0) == 0)
      forms.push_back(l.substr(2));
    else if (!forms.empty() && l.rfind("    ", 0) == 0)
      forms.back() += " " + l.substr(l.find_first_not_of(' '));
  }
  return forms;
}

// The man page's SYNOPSIS: one ".B seamline\-cli ..." line a form, roff removed.
std::vector<std::string> manForms(const std::string& man) {
  const std::size_t from = man.find(".SH SYNOPSIS"), to = man.find(".SH", from + 1);
  EXPECT_TRUE(from != std::string::npos && to != std::string::npos);
  std::stringstream s(man.substr(from, to - from));
  std::vector<std::string> forms;
  for (std::string l; std::getline(s, l);) {
    if (l.rfind(".B seamline\\-cli ", 0) != 0) continue;
    l = std::regex_replace(l.substr(3), std::regex(R"(\\f[IPBR])"), "");
    forms.push_back(std::regex_replace(l, std::regex(R"(\\-)"), "-"));
  }
  return forms;
}

// Every option of the parser in the synopsis, nothing else, choices equal.
void expectMatches(const std::string& where, const std::map<std::string, SynopsisView>& synopsis,
                   const std::map<std::string, ParserView>& parser) {
  for (const auto& [command, p] : parser) {
    const auto s = synopsis.find(command);
    if (s == synopsis.end()) {
      ADD_FAILURE() << where << " has no form of '" << command << "'";
      continue;
    }
    for (const auto& o : p.options) {
      if (o == "-h" || o == "--help") continue;
      EXPECT_TRUE(s->second.options.count(o)) << where << ": '" << command << "' lacks " << o;
    }
    for (const auto& o : s->second.options)
      EXPECT_TRUE(p.options.count(o)) << where << ": '" << command << "' names " << o << ", unknown to the parser";
    for (const auto& [o, listed] : s->second.choices) {
      const auto c = p.choices.find(o);
      if (c == p.choices.end()) {
        ADD_FAILURE() << where << ": '" << command << "' lists choices of " << o << ", the parser none";
      } else {
        EXPECT_EQ(listed, c->second) << where << ": '" << command << "' " << o;
      }
    }
  }
  for (const auto& [command, s] : synopsis)
    EXPECT_TRUE(parser.count(command)) << where << " has a form of '" << command << "', no command of the parser";
}

TEST(CliSynopsis, FooterAndManPageMatchTheParser) {
  const CliRun top = cli("--help");
  ASSERT_EQ(top.code, 0) << top.err;
  std::map<std::string, ParserView> parser;
  parser[""] = parserOf(top.out);
  const Words commands = commandsOf(top.out);
  ASSERT_GE(commands.size(), 8u) << top.out;
  for (const auto& c : commands) {
    const CliRun r = cli(c + " --help");
    ASSERT_EQ(r.code, 0) << c << ": " << r.err;
    parser[c] = parserOf(r.out);
    EXPECT_GE(parser[c].options.size(), 3u) << c << ": " << r.out;
  }
  // Not empty, so a parse that finds nothing cannot pass.
  EXPECT_TRUE(parser["generate"].choices.count("--sensor"));
  EXPECT_TRUE(parser["capture"].options.count("--backend"));

  const auto footer = synopsisOf(footerForms(top.out));
  const auto man = synopsisOf(manForms(slurp(std::string(SEAMLINE_SOURCE_DIR) + "/docs/man/seamline-cli.1")));
  // The footer lists the commands; --version and --help are the top's own options.
  std::map<std::string, ParserView> commandsOnly = parser;
  commandsOnly.erase("");
  expectMatches("the --help footer", footer, commandsOnly);
  expectMatches("seamline-cli.1's SYNOPSIS", man, parser);
}

// Every command the top-level help lists has its own help (none left out),
// with -o, the units and the defaults.
TEST(CliHelp, EveryCommandHasItsOwnHelpWithUnitsAndDefaults) {
  // Every command the top-level help lists, none left out.
  const CliRun top = cli("--help");
  ASSERT_EQ(top.code, 0) << top.err;
  std::vector<std::string> commands;
  const std::size_t from = top.out.find("\nSubcommands:\n"), to = top.out.find("\nCommands (");
  ASSERT_TRUE(from != std::string::npos && to != std::string::npos) << top.out;
  std::stringstream listing(top.out.substr(from + 14, to - from - 14));
  for (std::string line; std::getline(listing, line);)
    if (line.rfind("  ", 0) == 0 && line.size() > 2 && line[2] != ' ')
      commands.push_back(line.substr(2, line.find(' ', 2) - 2));
  EXPECT_EQ(commands, (std::vector<std::string>{"detect-edges", "extract-seam", "calibrate", "capture", "generate",
                                                "poses", "handeye", "merge"}));
  for (const std::string& command : commands) {
    const CliRun r = cli(command + " --help");
    EXPECT_EQ(r.code, 0) << command << r.err;
    EXPECT_NE(r.out.find("Usage: seamline-cli " + command + " "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("\n  -o "), std::string::npos) << command << " has -o: " << r.out;
  }
  const CliRun g = cli("generate --help");
  for (const char* scene : {"tjoint", "corner", "box", "vgroove", "butt", "usweep", "tube", "loop"})
    EXPECT_NE(g.out.find(scene), std::string::npos) << scene;
  EXPECT_NE(g.out.find("=0.75"), std::string::npos) << "the default distance: " << g.out;
  EXPECT_NE(g.out.find("[0.05, 20] m"), std::string::npos) << g.out;
  EXPECT_NE(cli("extract-seam --help").out.find("=160:180"), std::string::npos);
  EXPECT_NE(cli("capture --help").out.find("--frames N:1 to 10000=5"), std::string::npos) << cli("capture --help").out;
  EXPECT_NE(cli("poses --help").out.find("--step M:(0, 10] m=0.01"), std::string::npos) << cli("poses --help").out;
}

// The parsing of the synopses above finds what a synopsis misses or adds.
TEST(CliSynopsis, TheCheckSeesAMissingOptionAndAnUnknownOne) {
  std::map<std::string, ParserView> parser;
  parser["capture"].options = {"--backend", "-o", "--list"};
  parser["capture"].choices["--backend"] = {"sim", "playback"};
  const auto synopsis =
      synopsisOf({"seamline-cli capture --backend sim|playback|kinect9 [--bogus F] -o CLOUD.pcd", "seamline-cli frob"});
  EXPECT_EQ(synopsis.at("capture").options, (Words{"--backend", "--bogus", "-o"}));
  ::testing::TestPartResultArray failures;
  {
    ::testing::ScopedFakeTestPartResultReporter reporter(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &failures);
    expectMatches("test", synopsis, parser);
  }
  std::string all;
  for (int i = 0; i < failures.size(); ++i) all += failures.GetTestPartResult(i).message() + std::string("\n");
  EXPECT_EQ(failures.size(), 4) << all;  // lacks --list, names --bogus, kinect9, the form of frob
  for (const char* what : {"lacks --list", "--bogus, unknown", "--backend", "'frob'"})
    EXPECT_NE(all.find(what), std::string::npos) << what << "\n" << all;
}

}  // namespace

// The man page docs/man/poecal.1 against the executable's own --help: each
// option `poecal [COMMAND] --help` lists is an entry of that command's section
// of the page (with the default, "required" and the fixed values --help
// shows), each entry of a section is an option of --help, every command has a
// section, and groff formats the page without a warning.
#include "cli_support.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

namespace poecal::test {
namespace {

namespace fs = std::filesystem;

const std::string kManPage = POECAL_SOURCE_DIR "/docs/man/poecal.1";

// ---------------------------------------------------------------------------
// --help, as CLI11 prints it: "  NAMES[ TYPE][=DEFAULT][ REQUIRED]...  Description"

struct HelpOption {
  std::vector<std::string> names;   // "-h", "--help"
  bool required = false;            // "REQUIRED"
  std::string default_value;        // after "=", empty when none is shown
  std::vector<std::string> values;  // a fixed set, "{iso,front,...}"
};

struct Help {
  std::vector<HelpOption> options;
  std::vector<std::string> subcommands;
};

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator))
    if (!part.empty()) parts.push_back(part);
  return parts;
}

/// Every line, empty ones too (the man page's line numbers are for messages).
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

std::string trimmed(const std::string& s) {
  const std::size_t first = s.find_first_not_of(' ');
  return first == std::string::npos ? "" : s.substr(first, s.find_last_not_of(' ') - first + 1);
}

/// The option column of an option line: "--name TYPE=default REQUIRED ...".
HelpOption parse_option_column(const std::string& column) {
  HelpOption o;
  const std::size_t space = column.find(' ');
  o.names = split(column.substr(0, space), ',');
  std::string rest = space == std::string::npos ? "" : column.substr(space);
  for (const char* cut : {" Excludes:", " Needs:"})
    if (const std::size_t at = rest.find(cut); at != std::string::npos) rest.erase(at);
  for (const std::string& word : split(rest, ' ')) o.required = o.required || word == "REQUIRED";
  static const std::regex set(R"(\{([^}]*)\})"), default_value(R"(=([^ ]+)(?: |$))");
  std::smatch m;
  if (std::regex_search(rest, m, set)) o.values = split(m[1], ',');
  // The last "=X" is the default, unless X is a placeholder: --reference's
  // type name LABEL=RMS_MM has one.
  for (auto it = std::sregex_iterator(rest.begin(), rest.end(), default_value); it != std::sregex_iterator(); ++it)
    o.default_value = (*it)[1];
  if (std::regex_match(o.default_value, std::regex("[A-Z_]+"))) o.default_value.clear();
  return o;
}

/// Options and subcommands of a --help text. The description column is where
/// "-h,--help"'s description starts; an option column that reaches it has its
/// description on the next line.
Help parse_help(const std::string& text) {
  const std::vector<std::string> lines = lines_of(text);
  std::size_t column = 0;
  for (const std::string& line : lines)
    if (line.starts_with("  -h,--help ")) column = line.find_first_not_of(' ', line.find(' ', 2));
  Help help;
  std::string section;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (!line.starts_with(' ')) {
      section = line;
      continue;
    }
    if (section == "Subcommands:" && line.size() > 2 && line[2] != ' ') help.subcommands.push_back(split(line, ' ')[0]);
    if (section != "Options:" || !line.starts_with("  -")) continue;
    const bool own_line = i + 1 < lines.size() && lines[i + 1].starts_with(std::string(column, ' '));
    help.options.push_back(parse_option_column(trimmed(own_line ? line : line.substr(0, column))));
  }
  return help;
}

// ---------------------------------------------------------------------------
// The man page: the top level's entries are the .TP entries under .SH OPTIONS,
// a command's those under ".SS COMMAND" in .SH COMMANDS.

struct ManEntry {
  std::vector<std::string> names;  // the options the tag line names
  std::string text;                // tag and paragraph, as plain text
  int line = 0;                    // of the tag line, for messages
};

/// Section name ("" for the top level) -> its entries.
using ManSections = std::map<std::string, std::vector<ManEntry>>;

/// The words of a macro line's arguments, "quoted" ones as one.
std::vector<std::string> macro_arguments(const std::string& args) {
  std::vector<std::string> words;
  static const std::regex word(R"x("([^"]*)"|([^ ]+))x");
  for (auto it = std::sregex_iterator(args.begin(), args.end(), word); it != std::sregex_iterator(); ++it)
    words.push_back((*it)[1].matched ? (*it)[1].str() : (*it)[2].str());
  return words;
}

/// A line of troff as the reader sees its characters: font changes dropped,
/// \- as -, and a font macro's arguments joined as it joins them.
std::string plain(const std::string& line) {
  std::string text = line;
  if (line.starts_with('.')) {
    const std::size_t space = line.find(' ');
    const std::string macro = line.substr(1, space == std::string::npos ? std::string::npos : space - 1);
    const std::vector<std::string> words = macro_arguments(space == std::string::npos ? "" : line.substr(space + 1));
    const bool alternating = macro == "BR" || macro == "RB" || macro == "BI" || macro == "IB" || macro == "IR" ||
                             macro == "RI";
    text.clear();
    for (const std::string& w : words) text += (text.empty() || alternating ? "" : " ") + w;
  }
  static const std::regex font(R"(\\f(\[[^\]]*\]|\(..|.))"), space(R"(\\~)"), nothing(R"(\\&)"), minus(R"(\\-)");
  text = std::regex_replace(text, font, "");
  text = std::regex_replace(text, space, " ");
  text = std::regex_replace(text, nothing, "");
  return std::regex_replace(text, minus, "-");
}

std::vector<std::string> option_names(const std::string& tag) {
  std::vector<std::string> names;
  static const std::regex option(R"((?:^|[ ,\[|(])(--?[A-Za-z0-9][A-Za-z0-9-]*))");
  for (auto it = std::sregex_iterator(tag.begin(), tag.end(), option); it != std::sregex_iterator(); ++it)
    names.push_back((*it)[1]);
  return names;
}

ManSections parse_man_page(const std::string& troff) {
  ManSections sections;
  std::optional<std::string> section;  // the one being read: "" (OPTIONS) or a command; none elsewhere
  bool in_commands = false, tag_next = false;
  ManEntry* entry = nullptr;
  const std::vector<std::string> lines = lines_of(troff);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (line.starts_with(".\\\"")) continue;
    const std::string text = plain(line);
    if (line.starts_with(".SH") || line.starts_with(".SS") || line == ".PP" || line == ".P" || line == ".LP") {
      entry = nullptr;
      if (line.starts_with(".SH")) in_commands = text == "COMMANDS";
      if (line.starts_with(".SH")) section = text == "OPTIONS" ? std::optional<std::string>("") : std::nullopt;
      if (line.starts_with(".SS")) section = in_commands ? std::optional<std::string>(text) : std::nullopt;
      if (section) sections[*section];
    } else if (line == ".TP" && section) {
      entry = &sections[*section].emplace_back();
      tag_next = true;
    } else if (entry) {
      if (tag_next) entry->names = option_names(text);
      if (tag_next) entry->line = static_cast<int>(i) + 1;
      entry->text += (entry->text.empty() ? "" : " ") + text;
      tag_next = false;
    }
  }
  return sections;
}

// ---------------------------------------------------------------------------
// Running the executable

Help help_of(const std::string& command) {
  std::vector<std::string> args;
  if (!command.empty()) args.push_back(command);
  args.push_back("--help");
  const ProcessResult r = run_poecal(fs::temp_directory_path(), args);
  EXPECT_EQ(r.exit_code, 0) << describe(r);
  return parse_help(r.out);
}

/// The top level ("") and every subcommand `poecal --help` lists, with their --help.
const std::map<std::string, Help>& all_help() {
  static const std::map<std::string, Help> help = [] {
    std::map<std::string, Help> h{{"", help_of("")}};
    for (const std::string& c : h[""].subcommands) h[c] = help_of(c);
    return h;
  }();
  return help;
}

const ManSections& man_page() {
  static const ManSections sections = parse_man_page(read_text(kManPage));
  return sections;
}

std::string command_name(const std::string& command) { return command.empty() ? "poecal" : "poecal " + command; }

std::string section_name(const std::string& command) {
  return command.empty() ? "OPTIONS" : fmt::format("COMMANDS, .SS {}", command);
}

const ManEntry* find_entry(const std::vector<ManEntry>& entries, const std::string& name) {
  for (const ManEntry& e : entries)
    if (std::find(e.names.begin(), e.names.end(), name) != e.names.end()) return &e;
  return nullptr;
}

bool has_word(const std::string& text, const std::string& word) {
  const auto is_word_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-'; };
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    const std::size_t end = at + word.size();
    if ((at == 0 || !is_word_char(text[at - 1])) && (end == text.size() || !is_word_char(text[end]))) return true;
  }
  return false;
}

// ---------------------------------------------------------------------------
// The parsers on made-up text, so that a parser that finds nothing cannot
// pass the checks below.

TEST(ManPageParsers, ReadHelpAsCli11PrintsIt) {
  const Help help = parse_help("Usage: poecal x [OPTIONS]\n\nOptions:\n"
                               "  -h,--help                   Print this help message and exit\n"
                               "  --view TEXT:{iso,top}=iso   iso or top\n"
                               "  --calibration TEXT REQUIRED Measurement CSV\n"
                               "  --max-iterations INT:INT in [1 - 1000]=20\n"
                               "                              Most updates\n"
                               "  --reference LABEL=RMS_MM ...\n"
                               "                              LABEL=RMS_MM: a=b\n"
                               "  --no-register Excludes: --register\n"
                               "                              Never\n\n"
                               "Subcommands:\n  calibrate                   Identify\n");
  ASSERT_EQ(help.options.size(), 6u);
  EXPECT_EQ(help.options[0].names, (std::vector<std::string>{"-h", "--help"}));
  EXPECT_EQ(help.options[1].values, (std::vector<std::string>{"iso", "top"}));
  EXPECT_EQ(help.options[1].default_value, "iso");
  EXPECT_TRUE(help.options[2].required);
  EXPECT_EQ(help.options[2].default_value, "");
  EXPECT_EQ(help.options[3].default_value, "20");
  EXPECT_EQ(help.options[4].default_value, "");
  EXPECT_EQ(help.options[5].names, (std::vector<std::string>{"--no-register"}));
  EXPECT_EQ(help.subcommands, (std::vector<std::string>{"calibrate"}));
}

TEST(ManPageParsers, ReadTheEntriesOfEachSection) {
  const ManSections s = parse_man_page(
      ".SH OPTIONS\n.TP\n\\fB\\-h\\fR, \\fB\\-\\-help\\fR\nPrint.\n"
      ".SH COMMANDS\n.SS calibrate\nText naming \\-\\-not\\-an\\-entry.\n"
      ".TP\n\\fB\\-\\-package\\-path\\fR \\fIDIR\\fR[:\\fIDIR\\fR...]\nFolders for\n.B package://\nmeshes.\n"
      ".TP\n\\fB\\-\\-model\\fR \\fIM\\fR, \\fB\\-\\-robot\\fR \\fIM\\fR\nDefault: \\fBx\\-y\\fR.\n"
      ".SH EXIT STATUS\n.TP\n\\fB\\-\\-nowhere\\fR\n");
  ASSERT_EQ(s.size(), 2u);
  ASSERT_EQ(s.at("").size(), 1u);
  EXPECT_EQ(s.at("")[0].names, (std::vector<std::string>{"-h", "--help"}));
  ASSERT_EQ(s.at("calibrate").size(), 2u);
  EXPECT_EQ(s.at("calibrate")[0].names, (std::vector<std::string>{"--package-path"}));
  EXPECT_EQ(s.at("calibrate")[0].text, "--package-path DIR[:DIR...] Folders for package:// meshes.");
  EXPECT_EQ(s.at("calibrate")[1].names, (std::vector<std::string>{"--model", "--robot"}));
  EXPECT_TRUE(has_word(s.at("calibrate")[1].text, "Default: x-y"));
}

// ---------------------------------------------------------------------------
// The page against --help

TEST(ManPage, HasASectionForEveryCommandAndNoOther) {
  const std::vector<std::string>& commands = all_help().at("").subcommands;
  ASSERT_GE(commands.size(), 9u) << "poecal --help lists too few subcommands";
  for (const std::string& c : commands)
    EXPECT_TRUE(man_page().contains(c)) << kManPage << " has no section for `poecal " << c << "` (.SS " << c
                                        << " under .SH COMMANDS)";
  for (const auto& [name, entries] : man_page())
    EXPECT_TRUE(name.empty() || std::find(commands.begin(), commands.end(), name) != commands.end())
        << kManPage << " has a section .SS " << name << " under COMMANDS, but poecal --help lists no such command";
}

TEST(ManPage, DocumentsEveryOptionOfHelpInItsCommandsSection) {
  std::size_t options = 0;
  for (const auto& [command, help] : all_help()) {
    options += help.options.size();
    EXPECT_TRUE(std::any_of(help.options.begin(), help.options.end(),
                            [](const HelpOption& o) { return o.names.back() == "--help"; }))
        << command_name(command) << " --help: no -h,--help read";
    const auto section = man_page().find(command);
    if (section == man_page().end()) continue;  // HasASectionForEveryCommandAndNoOther says so
    for (const HelpOption& o : help.options)
      for (const std::string& name : o.names)
        EXPECT_TRUE(find_entry(section->second, name))
            << command_name(command) << ": option " << name << " is in --help but has no entry (.TP) in " << kManPage
            << " (" << section_name(command) << ")";
  }
  EXPECT_GE(options, 80u) << "too few options read from --help";  // 119 when the page was written
}

TEST(ManPage, ListsOnlyOptionsThatHelpHas) {
  for (const auto& [command, entries] : man_page()) {
    const auto help = all_help().find(command);
    if (help == all_help().end()) continue;  // HasASectionForEveryCommandAndNoOther says so
    for (const ManEntry& e : entries) {
      EXPECT_FALSE(e.names.empty()) << kManPage << ":" << e.line << ": an entry that names no option";
      for (const std::string& name : e.names) {
        const bool in_help =
            std::any_of(help->second.options.begin(), help->second.options.end(), [&](const HelpOption& o) {
              return std::find(o.names.begin(), o.names.end(), name) != o.names.end();
            });
        EXPECT_TRUE(in_help) << command_name(command) << ": option " << name << " has an entry in " << kManPage << ":"
                             << e.line << " but is not in " << command_name(command) << " --help";
      }
    }
  }
}

TEST(ManPage, StatesTheDefaultsRequiredOptionsAndValuesOfHelp) {
  for (const auto& [command, help] : all_help()) {
    const auto section = man_page().find(command);
    if (section == man_page().end()) continue;
    for (const HelpOption& o : help.options) {
      const ManEntry* e = find_entry(section->second, o.names.back());
      if (!e) continue;  // DocumentsEveryOptionOfHelpInItsCommandsSection says so
      const std::string where =
          fmt::format("{}: option {} ({}:{})", command_name(command), o.names.back(), kManPage, e->line);
      if (o.required) {
        EXPECT_TRUE(has_word(e->text, "Required.")) << where << ": --help says REQUIRED";
      }
      if (!o.default_value.empty()) {
        EXPECT_TRUE(has_word(e->text, "Default: " + o.default_value))
            << where << ": --help shows the default " << o.default_value << "; the entry says: " << e->text;
      }
      for (const std::string& v : o.values)
        EXPECT_TRUE(has_word(e->text, v)) << where << ": --help allows " << v << "; the entry says: " << e->text;
    }
  }
}

TEST(ManPage, FormatsWithoutGroffWarnings) {
  ASSERT_EQ(std::system("command -v groff > /dev/null 2>&1"), 0)
      << "groff is missing: install the Debian package groff-base";
  const std::string command = fmt::format("groff -man -Tutf8 -ww -z '{}' 2>&1", kManPage);
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr) << command;
  std::string output;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) output.append(buffer, n);
  const int status = ::pclose(pipe);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << command << ": status " << status << "\n" << output;
  EXPECT_EQ(output, "") << command << " warns";
}

}  // namespace
}  // namespace poecal::test

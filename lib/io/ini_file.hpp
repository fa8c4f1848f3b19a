#pragma once
/// \file ini_file.hpp
/// FLUSI's INI dialect (MODEL.md §8.1, ECOSYSTEM.md §1): `[Section]`, `key=value;` where the
/// first `;` ends the value and starts a comment, whole-line comments (`;`, `#`, `!`, `%`), values
/// kept as text (typing is the schema's job). Every entry remembers its line for messages.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace wingbeat::io {

/// Bad input: the message names file, line, section, key, value and what is allowed.
/// Programs exit with code 2 on it, before writing anything.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct IniEntry {
  std::string section;
  std::string key;
  std::string value;  ///< trimmed; empty means "use the default"
  int line = 0;
};

class IniFile {
 public:
  /// Reads and parses a file; throws InputError if it cannot be read or a line is malformed.
  static IniFile read(const std::string& path);
  /// Parses text; `name` is used in messages in place of a path.
  static IniFile parse(const std::string& text, const std::string& name);

  const std::string& name() const { return name_; }
  const std::vector<IniEntry>& entries() const { return entries_; }
  /// The last entry of section/key (a later duplicate overrides an earlier one), or null.
  const IniEntry* find(const std::string& section, const std::string& key) const;
  bool has_section(const std::string& section) const;
  /// Every section header, in the order of the file (repeats included).
  const std::vector<std::string>& sections() const { return sections_; }

 private:
  std::string name_;
  std::vector<IniEntry> entries_;
  std::vector<std::string> sections_;
};

/// `s` without its leading and trailing blanks (space, tab, CR, LF): the dialect's trimming.
std::string trim_blanks(const std::string& s);

/// "file:line: [Section] key = 'value': " — the prefix of every message about an entry.
std::string where(const std::string& file, const IniEntry& e);

}  // namespace wingbeat::io

#include "io/ini_file.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace wingbeat::io {

std::string trim_blanks(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

namespace {
const auto trim = trim_blanks;
}  // namespace

IniFile IniFile::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the parameter file");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

IniFile IniFile::parse(const std::string& text, const std::string& name) {
  IniFile f;
  f.name_ = name;
  std::istringstream in(text);
  std::string raw, section;
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    const std::string s = trim(raw);
    if (s.empty() || s[0] == ';' || s[0] == '#' || s[0] == '!' || s[0] == '%') continue;
    if (s[0] == '[') {
      const auto close = s.find(']');
      if (close == std::string::npos || close == 1)
        throw InputError(name + ":" + std::to_string(line) + ": malformed section header '" + s +
                         "' (expected [Name])");
      section = trim(s.substr(1, close - 1));
      f.sections_.push_back(section);
      continue;
    }
    const auto eq = s.find('=');
    const auto semi = s.find(';');
    if (eq == std::string::npos || (semi != std::string::npos && semi < eq))
      throw InputError(name + ":" + std::to_string(line) + ": line '" + s +
                       "' is neither [Section], key=value; nor a comment");
    IniEntry e;
    e.section = section;
    e.key = trim(s.substr(0, eq));
    e.value = trim(s.substr(eq + 1, semi == std::string::npos ? std::string::npos : semi - eq - 1));
    e.line = line;
    if (e.key.empty())
      throw InputError(name + ":" + std::to_string(line) + ": line '" + s + "' has no key before '='");
    if (section.empty())
      throw InputError(name + ":" + std::to_string(line) + ": key '" + e.key +
                       "' appears before any [Section]");
    f.entries_.push_back(std::move(e));
  }
  return f;
}

const IniEntry* IniFile::find(const std::string& section, const std::string& key) const {
  for (auto it = entries_.rbegin(); it != entries_.rend(); ++it)
    if (it->section == section && it->key == key) return &*it;
  return nullptr;
}

bool IniFile::has_section(const std::string& section) const {
  return std::find(sections_.begin(), sections_.end(), section) != sections_.end();
}

std::string where(const std::string& file, const IniEntry& e) {
  return file + ":" + std::to_string(e.line) + ": [" + e.section + "] " + e.key + " = '" + e.value + "': ";
}

}  // namespace wingbeat::io

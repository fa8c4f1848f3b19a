#include "io/ini_edit.hpp"

#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "io/ini_file.hpp"

namespace wingbeat::io {

namespace {

const auto trim = trim_blanks;

/// What one line of the dialect is (IniFile::parse has checked the text already).
struct Line {
  std::string text, section, key;  ///< key empty for headers, comments and blank lines
  bool header = false;
};

std::vector<Line> classify(const std::string& text) {
  std::vector<Line> lines;
  std::istringstream in(text);
  std::string raw, section;
  while (std::getline(in, raw)) {
    Line l;
    l.text = raw;
    const std::string s = trim(raw);
    if (!s.empty() && s[0] == '[') {
      section = trim(s.substr(1, s.find(']') - 1));
      l.header = true;
    } else if (!s.empty() && s[0] != ';' && s[0] != '#' && s[0] != '!' && s[0] != '%') {
      l.key = trim(s.substr(0, s.find('=')));
    }
    l.section = section;
    lines.push_back(l);
  }
  return lines;
}

std::string assignment(const IniOverride& o) { return o.key + "=" + o.value + ";"; }

}  // namespace

std::string ini_with_overrides(const std::string& text, const std::vector<IniOverride>& overrides,
                               const std::string& name) {
  (void)IniFile::parse(text, name);  // refuse text the runs could not read
  std::map<std::pair<std::string, std::string>, const IniOverride*> wanted;
  for (const auto& o : overrides) wanted[{o.section, o.key}] = &o;  // a later override wins

  const std::vector<Line> lines = classify(text);
  std::set<std::pair<std::string, std::string>> present;
  std::map<std::string, std::size_t> last_line_of;  // where keys missing from a section go
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (!lines[i].section.empty() && (lines[i].header || !lines[i].key.empty())) last_line_of[lines[i].section] = i;
    if (!lines[i].key.empty()) present.insert({lines[i].section, lines[i].key});
  }

  std::ostringstream out;
  std::set<std::pair<std::string, std::string>> written;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const Line& l = lines[i];
    const auto it = l.key.empty() ? wanted.end() : wanted.find({l.section, l.key});
    if (it == wanted.end()) {
      out << l.text << '\n';
    } else if (written.insert(it->first).second) {
      const auto semi = l.text.find(';');
      const std::string comment = semi == std::string::npos ? "" : l.text.substr(semi + 1);
      const auto indent = l.text.find_first_not_of(" \t");
      out << l.text.substr(0, indent) << assignment(*it->second) << comment << '\n';
    }  // a repeat of an overridden key is dropped: the key is given once
    const auto last = last_line_of.find(l.section);
    if (last != last_line_of.end() && last->second == i)
      for (const auto& [where, o] : wanted)
        if (where.first == l.section && !present.count(where)) out << assignment(*o) << '\n';
  }
  std::string appended_section;
  for (const auto& [where, o] : wanted) {
    if (last_line_of.count(where.first)) continue;
    if (where.first != appended_section) {
      out << "\n[" << where.first << "]\n";
      appended_section = where.first;
    }
    out << assignment(*o) << '\n';
  }
  return out.str();
}

std::string file_reference_beside(const std::string& value, const std::string& base_dir) {
  namespace fs = std::filesystem;
  const std::size_t colons = value.find("::");
  const std::string prefix = colons == std::string::npos ? "" : value.substr(0, colons + 2);
  const std::string name = value.substr(prefix.size());
  if (name.empty() || name.find_first_of(" \t") != std::string::npos || fs::path(name).is_absolute()) return "";
  std::error_code ec;
  const fs::path beside = fs::path(base_dir) / name;
  if (!fs::is_regular_file(beside, ec)) return "";
  return prefix + fs::absolute(beside).lexically_normal().string();
}

}  // namespace wingbeat::io

#pragma once
/// \file ini_edit.hpp
/// A parameter file with some values replaced: what a campaign writes for each of its runs from
/// one base file. Edits the text, so the base's comments and order survive and every key is
/// given once (a key appended as a duplicate would draw a "given again" warning from the run).

#include <string>
#include <vector>

namespace wingbeat::io {

struct IniOverride {
  std::string section, key, value;
};

/// `text` (FLUSI's INI dialect) with each override's key set to its value: a `key=...;` line of
/// its section is rewritten in place (its comment kept, later repeats of the key dropped); a key
/// the section lacks is added at the section's end; a missing section is appended. Throws
/// InputError (naming `name`) for text that does not parse.
std::string ini_with_overrides(const std::string& text, const std::vector<IniOverride>& overrides,
                               const std::string& name);

}  // namespace wingbeat::io

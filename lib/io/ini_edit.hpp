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

/// A value that names a file (FILE, or NAME::FILE as FlappingMotion's from_file::FILE) which a
/// run finds beside its parameter file in `base_dir`, not by its name alone: that value with the
/// file's absolute path, for a file read from another folder (a campaign's runs, the run's
/// params_used.ini). "" for any other value.
std::string file_reference_beside(const std::string& value, const std::string& base_dir);

}  // namespace wingbeat::io

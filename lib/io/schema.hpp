#pragma once
/// \file schema.hpp
/// The one table of parameter keys: section, key, type, default, unit, allowed range and a
/// one-line doc. It drives parsing, defaults, validation, `wingbeat check` and the parameter
/// table of docs/reference/parameters.md (generated from it, so the two cannot drift). FLUSI keys that
/// Wingbeat does not support yet are in the table too, so they are reported, never dropped.

#include <limits>
#include <string>
#include <vector>

namespace wingbeat::io {

enum class Kind { integer, real, boolean, choice, text, vector3, length };

struct KeySpec {
  std::string section;
  std::string key;  ///< (find_spec still reads "*" as every key of the section; the schema lists keys one by one)
  Kind kind = Kind::text;
  std::string default_value;  ///< text form; empty with required = true: must be given
  std::string unit;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  ///< min itself not allowed (x > min)
  std::vector<std::string> choices;
  std::string doc;
  bool required = false;
  bool supported = true;
  /// A FLUSI key that changes nothing Wingbeat does (read only by FLUSI's MHD solver, dead in
  /// FLUSI, or an output convention Wingbeat has its own way for): any value is accepted and
  /// listed at start-up; `doc` says why it is harmless. Such a spec has supported = false.
  bool ignored = false;
  /// For keys not supported yet: values that request nothing (a FLUSI file may carry them);
  /// "*" = any value (a parameter of an option that is off). Other values are refused.
  std::vector<std::string> inactive;
  /// For supported choices: FLUSI's other values, refused as "not supported yet" ("PREFIX::*":
  /// every value that starts with PREFIX::, as FLUSI's inicond=backup::FILE).
  std::vector<std::string> not_yet_values;
  /// "Section/key" of a boolean that switches this key's feature on (or several joined by '|':
  /// on when any is); while it is off, a value not supported yet is only listed (FLUSI files
  /// carry e.g. iSpongeType=top_cover with the sponge off, or a wing shape for a wingless coin).
  std::string active_when;
};

const std::vector<KeySpec>& schema();

/// The spec of section/key (a section wildcard matches any key), or null if unknown.
const KeySpec* find_spec(const std::string& section, const std::string& key);

/// "allowed: ..." text of a spec (range, choices or type), for messages and docs.
std::string allowed_text(const KeySpec& spec);
std::string kind_name(Kind k);

/// The docs/reference/parameters.md parameter table (Markdown), generated from the schema.
std::string schema_markdown();

}  // namespace wingbeat::io

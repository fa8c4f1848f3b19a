#pragma once
/// \file parameters.hpp
/// A parameter file checked against the schema: every supported key typed (its value or its
/// default), every problem collected with file, line, section, key, value and allowed range.
/// Unknown keys are warnings (errors with strict); FLUSI keys not supported yet are listed,
/// and refused where their value would switch the feature on; FLUSI keys that change nothing
/// in Wingbeat are listed as ignored.
///
/// Several insects (Wingbeat): `[Insects]` is the first (FLUSI's section, unchanged), and
/// `[Insects2]`, `[Insects3]`, … (numbered without gaps) add one each; a key such a section does
/// not give takes [Insects]' value, so identical insects differ only in what their sections say
/// (typically x0). They are read as their own sections: text("Insects2", "x0").

#include <array>
#include <map>
#include <string>
#include <variant>
#include <vector>

#include "io/ini_file.hpp"
#include "io/schema.hpp"

namespace wingbeat::io {

/// `message` followed by the warnings (a misspelt section or key), which are often why a key is
/// missing: what an InputError says when the file also drew warnings.
std::string with_warnings(std::string message, const std::vector<std::string>& warnings);

/// A length given as a number or as "N*dx" (resolved once the grid is known).
struct Length {
  double value = 0.0;
  bool in_dx = false;  ///< value is a multiple of the grid spacing
  double resolve(double dx) const { return in_dx ? value * dx : value; }
};

using Value = std::variant<long, double, bool, std::string, std::array<double, 3>, Length>;

class Parameters {
 public:
  /// Reads and checks a file. Throws InputError listing every error; warnings are kept.
  static Parameters load(const std::string& path, bool strict = false);
  static Parameters from_ini(const IniFile& ini, bool strict = false);

  long integer(const std::string& section, const std::string& key) const;
  double real(const std::string& section, const std::string& key) const;
  bool boolean(const std::string& section, const std::string& key) const;
  const std::string& text(const std::string& section, const std::string& key) const;
  std::array<double, 3> vector3(const std::string& section, const std::string& key) const;
  Length length(const std::string& section, const std::string& key) const;
  /// False for an optional key without default that the file does not give.
  bool given(const std::string& section, const std::string& key) const;
  /// True where the file itself gives the key (not a default).
  bool in_file(const std::string& section, const std::string& key) const;
  /// How many insect sections the file has: 1 + the number of [InsectsK] (K >= 2).
  int insect_sections() const { return 1 + extra_insects_; }
  /// The section of insect k (0-based): "Insects", "Insects2", …
  static std::string insect_section(int k) { return k == 0 ? "Insects" : "Insects" + std::to_string(k + 1); }
  /// At most this many insects (the colours of the mask, five per insect, fit in a byte).
  static constexpr int kMaxInsects = 25;
  /// The passive scalars' sections read: n_scalars with use_passive_scalar=1, else 0. [Scalar1]
  /// is in the schema; [Scalar2] .. take its keys, each with the schema's defaults (FLUSI).
  int scalar_sections() const { return scalars_; }
  /// The section of scalar j (0-based): "Scalar1", "Scalar2", …
  static std::string scalar_section(int j) { return "Scalar" + std::to_string(j + 1); }

  /// The line of an entry given in the file, for messages about cross-key checks ("" if the
  /// key took its default).
  std::string where(const std::string& section, const std::string& key) const;

  const std::string& file() const { return file_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// "[Section] key = value (line N)" of each FLUSI key present that is not supported yet.
  const std::vector<std::string>& not_supported_yet() const { return not_yet_; }

  /// "[Section] key = value (line N): why" of each FLUSI key present that changes nothing in
  /// Wingbeat (KeySpec::ignored: the MHD solver's keys, keys FLUSI reads and never uses, ...).
  const std::vector<std::string>& ignored() const { return ignored_; }

  /// Sections whose feature is off, which FLUSI does not use and Wingbeat neither checks nor
  /// uses: "[Insects]: 25 key(s) not used, as in FLUSI (iMask=sphere is not Insect)".
  const std::vector<std::string>& not_read() const { return not_read_; }

  /// The effective parameters in FLUSI's dialect (for params_used.ini and HDF5 attributes).
  std::string effective_ini() const;

 private:
  const Value& get(const std::string& section, const std::string& key) const;
  /// Where an insect's body fixes its hinges (FLUSI's jerry) and the file leaves x_pivot_l/r
  /// out, they take the body's values, so params_used.ini names the hinges drawn.
  void take_fixed_hinges();

  std::string file_;
  std::map<std::string, Value> values_;        // "Section/key"
  std::map<std::string, std::string> text_;    // "Section/key" -> the text given or the default
  std::map<std::string, int> lines_;           // "Section/key" -> line in the file
  std::vector<std::string> warnings_, not_yet_, not_read_, ignored_;
  int extra_insects_ = 0;  // [Insects2] .. [Insects(1 + extra)]
  int scalars_ = 0;        // [Scalar1] .. [Scalar(scalars_)]
};

/// Parses one value of a spec's kind; throws InputError(message without location) when bad.
Value parse_value(const KeySpec& spec, const std::string& text);

}  // namespace wingbeat::io

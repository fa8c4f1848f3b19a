#include "io/parameters.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "insect/registry.hpp"
#include "io/ini_edit.hpp"
#include "io/nearest_name.hpp"

namespace wingbeat::io {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string id(const std::string& section, const std::string& key) { return section + "/" + key; }

/// A Fortran-style real: 1.246d0, 1.0D-3, 2.5e-4, .5 — the whole text, finite.
double parse_real(const std::string& text) {
  std::string t = text;
  for (auto& c : t)
    if (c == 'd' || c == 'D') c = 'e';
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  if (t.empty() || end != t.c_str() + t.size())
    throw InputError("'" + text + "' is not a number");
  if (!std::isfinite(v)) throw InputError("'" + text + "' is not a finite number");
  return v;
}

void check_range(const KeySpec& s, double v, const std::string& text) {
  const bool low = s.min_open ? !(v > s.min) : !(v >= s.min);
  if (low || v > s.max) throw InputError("'" + text + "' is out of range (allowed: " + allowed_text(s) + ")");
}

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> w;
  for (std::string x; in >> x;) w.push_back(x);
  return w;
}

/// K for a section "InsectsK" with K a number (0 if the name is not of that form).
int extra_insect_number(const std::string& section) {
  if (section.size() <= 7 || section.compare(0, 7, "Insects") != 0) return 0;
  int k = 0;
  for (std::size_t i = 7; i < section.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(section[i])) || k > 1000) return 0;
    k = 10 * k + (section[i] - '0');
  }
  return k;
}

/// K for a section "ScalarK" with K in 1 .. 9 (0 otherwise): FLUSI's sections of its passive scalars.
int scalar_number(const std::string& section) {
  if (section.size() != 7 || section.compare(0, 6, "Scalar") != 0 || section[6] < '1' || section[6] > '9') return 0;
  return section[6] - '0';
}

bool is_inactive(const KeySpec& s, const std::string& value) {
  for (const auto& v : s.inactive)
    if (v == "*" || lower(v) == lower(value)) return true;
  return false;
}

/// The text of section/key as the file gives it, or `fallback` where it gives none.
std::string raw(const IniFile& ini, const std::string& section, const std::string& key, const std::string& fallback) {
  const IniEntry* e = ini.find(section, key);
  return e && !e->value.empty() ? e->value : fallback;
}

bool raw_true(const std::string& v) {
  const std::string t = lower(v);
  return t == "1" || t == "yes" || t == "true";
}

/// Why FLUSI does not use this entry, or "" where it does. FLUSI reads a section only while its
/// feature is on (or reads it and uses none of it): [Insects] for iPenalization=1 and iMask=Insect (init_fields.f90), the passive
/// scalar's keys for use_passive_scalar=1 (params.f90, get_params_scalars). With the feature off
/// none of its keys is read, checked or used: FLUSI's sphere files carry an [Insects] section of
/// another case. (Wingbeat's [Insects2] .. are not FLUSI's and stay checked.)
std::string not_read_because(const IniFile& ini, const IniEntry& e) {
  // FLUSI reads [Penalization] always but uses none of it without iPenalization=1: its vortex
  // ring files name iMask=sphere with the penalization off.
  if (e.section == "Penalization" && e.key != "iPenalization" && !raw_true(raw(ini, "Penalization", "iPenalization", "0")))
    return "iPenalization is off";
  if (e.section == "Insects") {
    const std::string mask = raw(ini, "Penalization", "iMask", "none");
    if (!raw_true(raw(ini, "Penalization", "iPenalization", "0"))) return "iPenalization is off";
    if (lower(mask) != "insect") return "iMask=" + mask + " is not Insect";
  }
  const int scalar = scalar_number(e.section);
  if ((e.section == "PassiveScalar" && e.key != "use_passive_scalar") || scalar > 0)
    if (!raw_true(raw(ini, "PassiveScalar", "use_passive_scalar", "0"))) return "use_passive_scalar is off";
  // FLUSI reads the sections of its n_scalars scalars only.
  if (scalar > 0) {
    const std::string n = raw(ini, "PassiveScalar", "n_scalars", "0");
    if (std::strtol(n.c_str(), nullptr, 10) < scalar) return "n_scalars=" + n;
  }
  return "";
}

bool known_section(const std::string& section) {
  if (extra_insect_number(section) >= 2 || scalar_number(section) > 0) return true;
  for (const auto& s : schema())
    if (s.section == section) return true;
  return false;
}

/// " (did you mean ...?)" for a key the schema does not have: the key of that section spelt
/// alike (or alike but for case), or for a section no key has, the section spelt alike.
std::string unknown_key_hint(const std::string& section, const std::string& key) {
  std::vector<std::string> names;
  if (!known_section(section)) {
    for (const auto& s : schema())
      if (std::find(names.begin(), names.end(), s.section) == names.end()) names.push_back(s.section);
    const std::string near = nearest_name(section, names);
    return near.empty() ? "" : " (did you mean [" + near + "]?)";
  }
  const std::string in = extra_insect_number(section) >= 2 ? "Insects" : scalar_number(section) > 0 ? "Scalar1" : section;
  for (const auto& s : schema()) {
    if (s.section != in) continue;
    if (lower(s.key) == lower(key)) return " (did you mean '" + s.key + "'?)";
    names.push_back(s.key);
  }
  const std::string near = nearest_name(key, names);
  return near.empty() ? "" : " (did you mean '" + near + "'?)";
}

}  // namespace

Value parse_value(const KeySpec& s, const std::string& text) {
  switch (s.kind) {
    case Kind::integer: {
      char* end = nullptr;
      const long v = std::strtol(text.c_str(), &end, 10);
      if (text.empty() || end != text.c_str() + text.size())
        throw InputError("'" + text + "' is not an integer (allowed: " + allowed_text(s) + ")");
      check_range(s, static_cast<double>(v), text);
      return v;
    }
    case Kind::real: {
      const double v = parse_real(text);
      check_range(s, v, text);
      return v;
    }
    case Kind::boolean: {
      const std::string t = lower(text);
      if (t == "yes" || t == "1" || t == "true") return true;
      if (t == "no" || t == "0" || t == "false") return false;
      throw InputError("'" + text + "' is not a boolean (allowed: yes/no/1/0)");
    }
    case Kind::choice: {
      // "PREFIX::*" stands for every value PREFIX::X (FLUSI's inicond=backup::FILE); X is kept.
      const auto matches = [&](const std::string& c) {
        return lower(c) == lower(text) ||
               (c.ends_with("::*") && text.size() > c.size() - 1 && lower(text).starts_with(lower(c.substr(0, c.size() - 1))));
      };
      for (const auto& c : s.choices)
        if (matches(c)) return c.ends_with("::*") ? c.substr(0, c.size() - 1) + text.substr(c.size() - 1) : c;
      for (const auto& c : s.not_yet_values)
        if (matches(c))
          throw InputError("'" + text + "' is not supported yet by Wingbeat (allowed: " + allowed_text(s) + ")");
      throw InputError("'" + text + "' is not one of the allowed values (allowed: " + allowed_text(s) + ")");
    }
    case Kind::text: return text;
    case Kind::vector3: {
      const auto w = words(text);
      if (w.size() != 3) throw InputError("'" + text + "' must be 3 numbers separated by spaces");
      std::array<double, 3> v{};
      for (int i = 0; i < 3; ++i) {
        v[i] = parse_real(w[i]);
        check_range(s, v[i], w[i]);
      }
      return v;
    }
    case Kind::length: {
      const auto star = lower(text).find("*dx");
      if (star != std::string::npos && star + 3 == text.size()) {
        const double f = parse_real(text.substr(0, star));
        check_range(s, f, text);
        return Length{f, true};
      }
      const double v = parse_real(text);
      check_range(s, v, text);
      return Length{v, false};
    }
  }
  throw InputError("unknown kind");
}

std::string with_warnings(std::string message, const std::vector<std::string>& warnings) {
  if (!warnings.empty()) message += "\nwarnings, which may explain it:";
  for (const auto& w : warnings) message += "\n  " + w;
  return message;
}

Parameters Parameters::load(const std::string& path, bool strict) {
  return from_ini(IniFile::read(path), strict);
}

Parameters Parameters::from_ini(const IniFile& ini, bool strict) {
  Parameters p;
  p.file_ = ini.name();
  std::vector<std::string> errors;
  std::map<std::string, const IniEntry*> given;
  // [Insects2], [Insects3], …: numbered without gaps from 2; their entries are checked against
  // [Insects]' keys and resolved after it.
  int last_insect = 1;
  for (const auto& section : ini.sections()) {
    const int k = extra_insect_number(section);
    if (k == 0) continue;
    if (k == 1 || k > Parameters::kMaxInsects)
      errors.push_back(p.file_ + ": section [" + section + "]: insect sections are [Insects] (the first), then [Insects2] .. [Insects" +
                       std::to_string(Parameters::kMaxInsects) + "]");
    else
      last_insect = std::max(last_insect, k);
  }
  for (int k = 2; k <= last_insect; ++k)
    if (!ini.has_section("Insects" + std::to_string(k)))
      errors.push_back(p.file_ + ": section [Insects" + std::to_string(last_insect) + "] without [Insects" +
                       std::to_string(k) + "]: number the insect sections without gaps");
  if (last_insect > 1 && !ini.has_section("Insects"))
    errors.push_back(p.file_ + ": [Insects2] .. need [Insects], the first insect (their missing keys are taken from it)");
  p.extra_insects_ = last_insect - 1;
  std::map<std::string, const IniEntry*> given_extra;  // "InsectsK/key"
  std::map<std::string, std::pair<int, std::string>> not_read;  // section -> (keys, why)
  for (const auto& e : ini.entries()) {
    if (const std::string why = not_read_because(ini, e); !why.empty()) {
      auto& n = not_read[e.section];
      n.first += 1, n.second = why;
      continue;
    }
    const int insect = extra_insect_number(e.section);
    const bool further_scalar = scalar_number(e.section) >= 2;
    const KeySpec* spec = find_spec(insect >= 2 ? "Insects" : further_scalar ? "Scalar1" : e.section, e.key);
    if ((insect >= 2 || further_scalar) && spec && spec->supported) {
      if (given_extra.count(id(e.section, e.key)))
        p.warnings_.push_back(io::where(p.file_, e) + "given again; this later value is used");
      given_extra[id(e.section, e.key)] = &e;
      continue;
    }
    if (spec == nullptr) {
      std::string hint = unknown_key_hint(e.section, e.key);
      // FLUSI's scalar files of before 2015 gave these here; FLUSI reads them from [Scalar1] .. now.
      if (e.section == "PassiveScalar" && (e.key == "kappa" || e.key == "eps_scalar" || e.key == "inicond_scalar"))
        hint = " (FLUSI does not read it either: a scalar's kappa, eps and inicond are keys of its [Scalar1] .. [Scalar9])";
      const std::string msg = io::where(p.file_, e) + (known_section(e.section) ? "unknown key" : "unknown section") + hint;
      (strict ? errors : p.warnings_).push_back(msg);
      continue;
    }
    if (spec->ignored) {
      p.ignored_.push_back("[" + e.section + "] " + e.key + " = " + e.value + " (line " + std::to_string(e.line) +
                           "): " + spec->doc);
      continue;
    }
    if (!spec->supported) {
      if (!e.value.empty() && !is_inactive(*spec, e.value))
        errors.push_back(io::where(p.file_, e) + "not supported yet by Wingbeat (" + spec->doc +
                         "); accepted here: " + (spec->inactive.empty() ? "nothing" : spec->inactive[0]));
      else
        p.not_yet_.push_back("[" + e.section + "] " + e.key + " = " + e.value + " (line " +
                             std::to_string(e.line) + ")");
      continue;
    }
    if (given.count(id(e.section, e.key)))
      p.warnings_.push_back(io::where(p.file_, e) + "given again; this later value is used");
    given[id(e.section, e.key)] = &e;
  }
  for (const auto& [section, n] : not_read)
    p.not_read_.push_back("[" + section + "]: " + std::to_string(n.first) + " key(s) not used, as in FLUSI (" + n.second + ")");
  struct Inactive {
    const KeySpec* spec;
    std::string message, text;
    int line;
  };
  std::vector<Inactive> inactive_candidates;
  for (const auto& s : schema()) {
    if (!s.supported) continue;
    const auto it = given.find(id(s.section, s.key));
    const IniEntry* e = it == given.end() ? nullptr : it->second;
    const std::string text = (e && !e->value.empty()) ? e->value : s.default_value;
    if (text.empty() && !s.required && s.kind != Kind::text) continue;  // optional, no default: absent
    if (text.empty() && s.required) {
      errors.push_back(p.file_ + ": [" + s.section + "] " + s.key + " is required (" + s.doc +
                       "; allowed: " + allowed_text(s) + ")" +
                       (ini.has_section(s.section) ? "" : "; the section [" + s.section + "] is missing"));
      continue;
    }
    try {
      p.values_[id(s.section, s.key)] = parse_value(s, text);
      p.text_[id(s.section, s.key)] = text;
      if (e) p.lines_[id(s.section, s.key)] = e->line;
    } catch (const InputError& err) {
      const std::string msg = (e ? io::where(p.file_, *e) : p.file_ + ": default of [" + s.section + "] " + s.key + ": ") + err.what();
      if (!s.active_when.empty() && std::string(err.what()).find("not supported yet") != std::string::npos) {
        inactive_candidates.push_back({&s, msg, text, e ? e->line : 0});
        continue;
      }
      errors.push_back(msg);
    }
  }
  // A value not supported yet of a feature that is switched off requests nothing: list it and
  // use the default; with the feature on it is an error.
  for (const auto& c : inactive_candidates) {
    // active_when: "Section/key", or several joined by '|' (active when any of them is on).
    bool active = false;
    std::istringstream alternatives(c.spec->active_when);
    for (std::string switch_key; std::getline(alternatives, switch_key, '|');) {
      const auto slash = switch_key.find('/');
      const auto on = p.values_.find(id(switch_key.substr(0, slash), switch_key.substr(slash + 1)));
      active = active || on == p.values_.end() || std::get<bool>(on->second);
    }
    if (!active) {
      p.not_yet_.push_back("[" + c.spec->section + "] " + c.spec->key + " = " + c.text + " (line " +
                           std::to_string(c.line) + ", inactive: " + c.spec->active_when + " is off)");
      if (!c.spec->default_value.empty()) {  // else absent, as an optional key not given
        p.values_[id(c.spec->section, c.spec->key)] = parse_value(*c.spec, c.spec->default_value);
        p.text_[id(c.spec->section, c.spec->key)] = c.spec->default_value;
      }
    } else {
      errors.push_back(c.message);
    }
  }
  // Each further insect: its own value where its section gives one, [Insects]' otherwise.
  for (int k = 2; k <= last_insect; ++k) {
    const std::string section = "Insects" + std::to_string(k);
    for (const auto& s : schema()) {
      if (!s.supported || s.section != "Insects") continue;
      const auto it = given_extra.find(id(section, s.key));
      if (it == given_extra.end()) {
        const auto v = p.values_.find(id("Insects", s.key));
        if (v == p.values_.end()) continue;  // optional and absent in [Insects] too
        p.values_[id(section, s.key)] = v->second;
        p.text_[id(section, s.key)] = p.text_[id("Insects", s.key)];
        continue;
      }
      const IniEntry& e = *it->second;
      if (e.value.empty()) {  // "use the default": the first insect's value
        if (p.values_.count(id("Insects", s.key))) {
          p.values_[id(section, s.key)] = p.values_[id("Insects", s.key)];
          p.text_[id(section, s.key)] = p.text_[id("Insects", s.key)];
        }
        p.lines_[id(section, s.key)] = e.line;
        continue;
      }
      try {
        p.values_[id(section, s.key)] = parse_value(s, e.value);
        p.text_[id(section, s.key)] = e.value;
        p.lines_[id(section, s.key)] = e.line;
      } catch (const InputError& err) {
        errors.push_back(io::where(p.file_, e) + err.what());
      }
    }
  }
  // Each further scalar [ScalarK]: its own value, or the schema's default (FLUSI reads every
  // scalar's keys with the same defaults, not the first scalar's values).
  const auto n_scalars = p.values_.find(id("PassiveScalar", "n_scalars"));
  const auto scalars_on = p.values_.find(id("PassiveScalar", "use_passive_scalar"));
  if (scalars_on != p.values_.end() && std::get<bool>(scalars_on->second) && n_scalars != p.values_.end())
    p.scalars_ = static_cast<int>(std::get<long>(n_scalars->second));
  for (int k = 2; k <= p.scalars_; ++k) {
    const std::string section = scalar_section(k - 1);
    for (const auto& s : schema()) {
      if (!s.supported || s.section != "Scalar1") continue;
      const auto it = given_extra.find(id(section, s.key));
      const IniEntry* e = it == given_extra.end() ? nullptr : it->second;
      const std::string text = e && !e->value.empty() ? e->value : s.default_value;
      if (e) p.lines_[id(section, s.key)] = e->line;
      if (text.empty()) continue;  // optional, no default: absent
      try {
        p.values_[id(section, s.key)] = parse_value(s, text);
        p.text_[id(section, s.key)] = text;
      } catch (const InputError& err) {
        errors.push_back((e ? io::where(p.file_, *e) : p.file_ + ": default of [" + section + "] " + s.key + ": ") + err.what());
      }
    }
  }
  if (!errors.empty()) {
    std::string all;
    for (const auto& m : errors) all += (all.empty() ? "" : "\n") + m;
    throw InputError(with_warnings(all, p.warnings_));
  }
  p.take_fixed_hinges();
  return p;
}

void Parameters::take_fixed_hinges() {
  for (int k = 0; k < insect_sections(); ++k) {
    const std::string sec = insect_section(k);
    if (!given(sec, "BodyType")) continue;
    const insect::BodyShapeEntry* entry = insect::find_body_shape(text(sec, "BodyType"));
    const auto hinges = entry ? entry->make({})->fixed_hinges() : std::nullopt;
    if (!hinges) continue;
    for (const auto& [key, h] : {std::pair{"x_pivot_l", hinges->left}, std::pair{"x_pivot_r", hinges->right}}) {
      if (in_file(sec, key)) continue;  // read_insect refuses other values than the body's
      std::string text;
      for (int c = 0; c < 3; ++c) {
        char buffer[32];
        const auto end = std::to_chars(buffer, buffer + sizeof buffer, h[c]).ptr;  // shortest exact form
        text += (c ? " " : "") + std::string(buffer, end);
      }
      values_[id(sec, key)] = std::array<double, 3>{h[0], h[1], h[2]};
      text_[id(sec, key)] = text;
    }
  }
}

bool Parameters::given(const std::string& section, const std::string& key) const {
  return values_.count(id(section, key)) > 0;
}

bool Parameters::in_file(const std::string& section, const std::string& key) const {
  return lines_.count(id(section, key)) > 0;
}

const Value& Parameters::get(const std::string& section, const std::string& key) const {
  const auto it = values_.find(id(section, key));
  if (it == values_.end()) throw std::logic_error("parameter [" + section + "] " + key + " is not in the schema");
  return it->second;
}

long Parameters::integer(const std::string& s, const std::string& k) const { return std::get<long>(get(s, k)); }
double Parameters::real(const std::string& s, const std::string& k) const { return std::get<double>(get(s, k)); }
bool Parameters::boolean(const std::string& s, const std::string& k) const { return std::get<bool>(get(s, k)); }
const std::string& Parameters::text(const std::string& s, const std::string& k) const {
  return std::get<std::string>(get(s, k));
}
std::array<double, 3> Parameters::vector3(const std::string& s, const std::string& k) const {
  return std::get<std::array<double, 3>>(get(s, k));
}
Length Parameters::length(const std::string& s, const std::string& k) const { return std::get<Length>(get(s, k)); }

std::string Parameters::where(const std::string& section, const std::string& key) const {
  const auto it = lines_.find(id(section, key));
  std::string out = file_;
  if (it != lines_.end()) out.append(":").append(std::to_string(it->second));  // GCC 12 -Wrestrict false positive on "..." + string&&
  out += ": [" + section + "] " + key + " = '" + text_.at(id(section, key)) + "': ";
  return out;
}

std::string Parameters::effective_ini() const {
  // A file the run found beside the parameter file (not in the working folder) by its absolute
  // path: params_used.ini, read from the run's folder by `wingbeat post`, names the same file.
  const auto as_found = [this](const std::string& value) {
    const std::size_t colons = value.find("::");
    if (std::filesystem::exists(colons == std::string::npos ? value : value.substr(colons + 2))) return value;
    const std::string beside = file_reference_beside(value, std::filesystem::path(file_).parent_path().string());
    return beside.empty() ? value : beside;
  };
  std::ostringstream o;
  o << "; Effective parameters of this run (Wingbeat), FLUSI dialect. Source: " << file_ << "\n";
  std::string section;
  for (const auto& s : schema()) {
    if (!s.supported) continue;
    if (s.section != section) o << (section.empty() ? "" : "\n") << "[" << s.section << "]\n";
    section = s.section;
    const auto it = text_.find(id(s.section, s.key));
    o << s.key << "=" << (it == text_.end() ? "" : as_found(it->second)) << ";\n";
  }
  for (int k = 1; k < insect_sections(); ++k) {
    const std::string name = insect_section(k);
    o << "\n[" << name << "]\n";
    for (const auto& s : schema()) {
      if (!s.supported || s.section != "Insects") continue;
      const auto it = text_.find(id(name, s.key));
      o << s.key << "=" << (it == text_.end() ? "" : as_found(it->second)) << ";\n";
    }
  }
  for (int k = 1; k < scalar_sections(); ++k) {
    const std::string name = scalar_section(k);
    o << "\n[" << name << "]\n";
    for (const auto& s : schema()) {
      if (!s.supported || s.section != "Scalar1") continue;
      const auto it = text_.find(id(name, s.key));
      o << s.key << "=" << (it == text_.end() ? "" : as_found(it->second)) << ";\n";
    }
  }
  return o.str();
}

}  // namespace wingbeat::io

#include "io/kinematics_file.hpp"

#include <cstdlib>
#include <sstream>

#include "io/ini_file.hpp"
#include "io/parameters.hpp"

namespace wingbeat::io {

namespace {

std::string text(const IniFile& f, const std::string& key, const std::string& fallback) {
  const IniEntry* e = f.find("kinematics", key);
  return e && !e->value.empty() ? e->value : fallback;
}

std::vector<double> numbers(const IniFile& f, const std::string& key) {
  std::vector<double> out;
  const IniEntry* e = f.find("kinematics", key);
  if (e == nullptr) return out;
  KeySpec real;
  real.kind = Kind::real;
  std::istringstream in(e->value);
  for (std::string w; in >> w;) {
    try {
      out.push_back(std::get<double>(parse_value(real, w)));
    } catch (const InputError& err) {
      throw InputError(where(f.name(), *e) + err.what());
    }
  }
  return out;
}

insect::FourierSeries series(const IniFile& f, const std::string& angle) {
  const std::string nkey = "nfft_" + angle;
  const IniEntry* n = f.find("kinematics", nkey);
  if (n == nullptr) throw InputError(f.name() + ": [kinematics] " + nkey + " is required");
  char* end = nullptr;
  const long count = std::strtol(n->value.c_str(), &end, 10);
  if (n->value.empty() || *end != '\0' || count < 0)
    throw InputError(where(f.name(), *n) + "must be an integer >= 0");
  const auto a0 = numbers(f, "a0_" + angle);
  if (a0.size() != 1) throw InputError(f.name() + ": [kinematics] a0_" + angle + " must be one number");
  insect::FourierSeries s{a0[0], numbers(f, "ai_" + angle), numbers(f, "bi_" + angle)};
  for (const auto* c : {&s.a, &s.b})
    if (static_cast<long>(c->size()) != count)
      throw InputError(f.name() + ": [kinematics] " + (c == &s.a ? "ai_" : "bi_") + angle + " has " +
                       std::to_string(c->size()) + " coefficients, " + nkey + " = " + std::to_string(count));
  return s;
}

}  // namespace

insect::FourierKinematics read_kinematics_file(const std::string& path) {
  const IniFile f = IniFile::read(path);
  const std::string type = text(f, "type", "fourier");
  if (type != "fourier")
    throw InputError(path + ": [kinematics] type = '" + type + "': not supported yet by Wingbeat (allowed: fourier)");
  insect::FourierKinematics k{series(f, "phi"), series(f, "alpha"), series(f, "theta"), true};
  const std::string units = text(f, "units", "degree");
  if (units != "degree" && units != "radian")
    throw InputError(path + ": [kinematics] units = '" + units + "' (allowed: degree, radian)");
  k.degrees = units == "degree";
  const std::string convention = text(f, "convention", "flusi");
  if (convention == "sisc") {  // the other sign of the deviation
    k.theta.a0 = -k.theta.a0;
    for (auto* c : {&k.theta.a, &k.theta.b})
      for (double& v : *c) v = -v;
  } else if (convention != "flusi") {
    throw InputError(path + ": [kinematics] convention = '" + convention + "' (allowed: flusi, sisc)");
  }
  return k;
}

}  // namespace wingbeat::io

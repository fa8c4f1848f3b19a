#include "io/kinematics_file.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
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

/// The numbers of one line of a Fortran list-directed file (blanks or commas between them).
std::vector<double> line_numbers(const std::string& path, int line_no, const std::string& line) {
  std::string text = line;
  for (char& c : text)
    if (c == ',') c = ' ';
  KeySpec real;
  real.kind = Kind::real;
  std::vector<double> out;
  std::istringstream in(text);
  for (std::string w; in >> w;) {
    try {
      out.push_back(std::get<double>(parse_value(real, w)));
    } catch (const InputError& err) {
      throw InputError(path + ":" + std::to_string(line_no) + ": " + err.what());
    }
  }
  return out;
}

}  // namespace

insect::AngleTable read_kinematics_loader_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot be read");
  int line_no = 0;
  std::string line;
  // The first number of the next line (FLUSI's read(10,*) x ignores the rest of the line).
  auto header = [&](const char* what) {
    ++line_no;
    if (!std::getline(in, line)) throw InputError(path + ":" + std::to_string(line_no) + ": missing " + what);
    const auto v = line_numbers(path, line_no, line);
    if (v.empty()) throw InputError(path + ":" + std::to_string(line_no) + ": missing " + what);
    return v[0];
  };
  const double t_period = header("t_period (the stroke period in s)");
  if (!(t_period > 0.0)) throw InputError(path + ":1: t_period must be > 0");
  header("r_wing (the wing length in mm)");  // normalises only the body's columns, unused
  const double count = header("nk (the number of rows)");
  constexpr int kMaxRows = 10000;  // FLUSI's nhrmt_max
  if (count != std::floor(count) || count < 2 || count > kMaxRows)
    throw InputError(path + ":3: nk must be an integer in [2, " + std::to_string(kMaxRows) + "]");
  const int nk = static_cast<int>(count);
  insect::AngleTable k;
  for (int j = 0; j < nk; ++j) {
    ++line_no;
    if (!std::getline(in, line))
      throw InputError(path + ":" + std::to_string(line_no) + ": missing row " + std::to_string(j + 1) + " of nk = " +
                       std::to_string(nk));
    const auto v = line_numbers(path, line_no, line);
    if (v.size() != 13)
      throw InputError(path + ":" + std::to_string(line_no) + ": " + std::to_string(v.size()) +
                       " numbers, a row has 13 (t phi alpha theta pitch vert horz and their six rates)");
    k.t.push_back(v[0] / t_period);
    k.phi.push_back(v[1]), k.alpha.push_back(v[2]), k.theta.push_back(v[3]);
    k.dphi.push_back(v[7] * t_period), k.dalpha.push_back(v[8] * t_period), k.dtheta.push_back(v[9] * t_period);
  }
  const double dt = k.t[1] - k.t[0];
  for (int j = 0; j < nk; ++j)
    if (!(dt > 0.0) || std::abs(k.t[j] - j * dt) > 1e-6 * dt)
      throw InputError(path + ":" + std::to_string(4 + j) +
                       ": the times must be t_k = k dt from t = 0 (FLUSI's interpolation assumes that grid)");
  return k;
}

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

#include "campaign/case_resolution.hpp"

#include <cmath>
#include <cstdio>

#include "io/ini_file.hpp"

namespace wingbeat::campaign {

namespace {

std::string number(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

}  // namespace

CaseAtResolution case_at_resolution(const io::Parameters& base, int points_per_R) {
  if (points_per_R < 4 || points_per_R > 4096)
    throw io::InputError("--resolution " + std::to_string(points_per_R) + ": points per R (allowed: 4 .. 4096)");
  CaseAtResolution c;
  const char* axes[3] = {"nx", "ny", "nz"};
  const char* lengths[3] = {"xl", "yl", "zl"};
  const double dx = 1.0 / points_per_R;
  const double old_dx = base.real("Geometry", "xl") / static_cast<double>(base.integer("Resolution", "nx"));
  c.points = 1;
  for (int a = 0; a < 3; ++a) {
    const double L = base.real("Geometry", lengths[a]);
    const double n = L * points_per_R;
    const long rounded = std::lround(n);
    if (std::abs(n - static_cast<double>(rounded)) > 1e-9 * n || rounded % 2 != 0)
      throw io::InputError(base.where("Geometry", lengths[a]) + "a box of " + number(L) + " R does not hold an even number of points at dx = R/" +
                           std::to_string(points_per_R) + " (" + number(n) + ")");
    c.overrides.push_back({"Resolution", axes[a], std::to_string(rounded)});
    c.n[static_cast<std::size_t>(a)] = rounded;
    c.points *= rounded;
  }
  const double nu = base.real("ReynoldsNumber", "nu");
  if (!(nu > 0.0)) throw io::InputError(base.where("ReynoldsNumber", "nu") + "the C_eta rule needs nu > 0");
  const double k_eta = std::sqrt(kPaperCEta * kPaperNu) / kPaperDx;
  const double c_eta = std::pow(k_eta * dx, 2) / nu;
  const std::string eps = number(c_eta);
  c.overrides.push_back({"Penalization", "eps", eps});
  c.notes.push_back("dx = R/" + std::to_string(points_per_R) + ", " + std::to_string(c.points) + " points; C_eta = (" +
                    number(k_eta) + " dx)^2 / nu = " + eps + " (was " + number(base.real("Penalization", "eps")) + ")");
  // Layers counted in grid points keep their thickness in R.
  const double ratio = old_dx / dx;
  const struct {
    const char *section, *key, *what;
  } layers[] = {{"Sponge", "sponge_thickness", "sponge"}, {"TurbulentInlet", "inlet_thickness", "inlet layer"}};
  const bool inlet = (base.given("TurbulentInlet", "use_turbulent_inlet") && base.boolean("TurbulentInlet", "use_turbulent_inlet")) ||
                     (base.given("TurbulentInlet", "laminar_inlet") && base.boolean("TurbulentInlet", "laminar_inlet"));
  const bool sponge = base.given("Sponge", "iVorticitySponge") && base.boolean("Sponge", "iVorticitySponge");
  for (const auto& l : layers) {
    if (!base.given(l.section, l.key) || !(l.section[0] == 'S' ? sponge : inlet)) continue;
    const long old_points = base.integer(l.section, l.key);
    const long points = std::max(1L, std::lround(old_points * ratio));
    c.overrides.push_back({l.section, l.key, std::to_string(points)});
    c.notes.push_back(std::string(l.what) + ": " + std::to_string(points) + " points (" + number(points * dx) + " R; was " +
                      std::to_string(old_points) + ")");
  }
  if (base.given("TurbulentInlet", "use_turbulent_inlet") && base.boolean("TurbulentInlet", "use_turbulent_inlet"))
    c.notes.push_back("the inflow field must now have ny x nz = " + c.overrides[1].value + " x " + c.overrides[2].value +
                      " points across: wingbeat post upsample (docs/guide/turbulent_bee.md)");
  if (base.given("Insects", "WingThickness") && !base.length("Insects", "WingThickness").in_dx)
    c.notes.push_back("[Insects] WingThickness = " + number(base.length("Insects", "WingThickness").value) +
                      " R is an absolute length and stays so: the project's rule is 4.0*dx");
  return c;
}

}  // namespace wingbeat::campaign

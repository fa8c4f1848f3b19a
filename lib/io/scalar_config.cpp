#include "io/scalar_config.hpp"

#include <sstream>

namespace wingbeat::io {

std::optional<scalar::PassiveScalarParameters> read_scalar_config(const Parameters& p, double c_eta) {
  if (!p.boolean("PassiveScalar", "use_passive_scalar")) return std::nullopt;
  const long n = p.integer("PassiveScalar", "n_scalars");
  if (n < 1)
    throw InputError(p.where("PassiveScalar", "n_scalars") +
                     "use_passive_scalar=1 computes n_scalars scalars: give 1 .. 9 (allowed: 1 .. 9)");
  // FLUSI steps its scalars in euler_startup and adamsbashforth only; its RK2 and RK4 abort
  // ("RK4 is not equipped for passive scalars"), and it knows no AB2_ETD.
  const std::string method = p.text("Time", "iTimeMethodFluid");
  if (method != "AB2" && method != "AB2_rigid_solid")
    throw InputError(p.where("Time", "iTimeMethodFluid") +
                     "use_passive_scalar=1 needs FLUSI's AB2: its scalars are stepped by AB2 only (allowed: AB2, AB2_rigid_solid)");
  scalar::PassiveScalarParameters s;
  s.stop_on_fail = p.text("PassiveScalar", "stop_on_fail") == "yes";
  s.gradient = p.text("PassiveScalar", "diffusivity_gradient") == "flusi" ? scalar::DiffusivityGradient::flusi
                                                                         : scalar::DiffusivityGradient::exact;
  s.c_eta = c_eta;
  s.size = p.given("Geometry", "Size") ? p.real("Geometry", "Size") : 0.0;  // FLUSI's default 0
  for (int j = 0; j < n; ++j) {
    const std::string section = Parameters::scalar_section(j);
    scalar::ScalarParameters q;
    q.kappa = p.real(section, "kappa");
    q.eps = p.given(section, "eps") ? p.real(section, "eps") : c_eta;
    q.inicond = scalar::parse_inicond(p.text(section, "inicond"));
    q.gauss_blob = p.text(section, "sourceterm") == "gauss_blob";
    if (q.gauss_blob) {
      // FLUSI's rate is [Penalization] eps, which FLUSI reads always and Wingbeat only with the
      // penalization on (it means nothing else there).
      if (!p.boolean("Penalization", "iPenalization"))
        throw InputError(p.where(section, "sourceterm") +
                         "gauss_blob relaxes the scalar at the rate 1/eps of [Penalization]: needs iPenalization=1");
      std::string text = p.text(section, "sourceterm_x0");
      for (auto& ch : text)
        if (ch == ',') ch = ' ';
      std::istringstream in(text);
      int k = 0;
      for (double v; k < 5 && in >> v;) {
        if (k < 4) q.blob[static_cast<std::size_t>(k)] = v;
        ++k;
      }
      if (k != 4 || !in.eof() || !(q.blob[3] > 0.0))
        throw InputError(p.where(section, "sourceterm_x0") +
                         "gauss_blob needs 4 numbers x0 y0 z0 w with the width w > 0 (allowed: 4 numbers, the last > 0)");
    }
    s.scalars.push_back(q);
  }
  return s;
}

}  // namespace wingbeat::io

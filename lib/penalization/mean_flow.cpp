#include "penalization/mean_flow.hpp"

#include <cstdio>
#include <stdexcept>

namespace wingbeat::penal {

MeanFlowMode parse_mean_flow_mode(const std::string& s) {
  if (s == "free" || s == "0" || s == "none") return MeanFlowMode::free;
  if (s == "fixed" || s == "constant" || s == "1") return MeanFlowMode::fixed;
  if (s == "dynamic") return MeanFlowMode::dynamic;
  throw std::invalid_argument("mean-flow mode '" + s + "' is unknown (allowed: free, fixed, dynamic)");
}

MeanFlow::MeanFlow(const grid::Grid& g, std::array<MeanFlowMode, 3> modes, std::array<double, 3> value,
                   double m_fluid, const Penalization* penalization)
    : modes_(modes), value_(value), m_fluid_(m_fluid), penalization_(penalization),
      owns_mean_mode_(g.s0_begin() == 0 && g.s0_count() > 0) {
  for (auto m : modes)
    if (m == MeanFlowMode::dynamic && (penalization == nullptr || !(m_fluid > 0.0)))
      throw std::invalid_argument("dynamic mean flow needs penalization and m_fluid > 0");
}

std::string MeanFlow::name() const {
  const char* names[] = {"free", "fixed", "dynamic"};
  char b[200];
  std::snprintf(b, sizeof b, "mean flow x %s, y %s, z %s (values %g %g %g, m_fluid %g)",
                names[int(modes_[0])], names[int(modes_[1])], names[int(modes_[2])], value_[0], value_[1],
                value_[2], m_fluid_);
  return b;
}

void MeanFlow::add_spectral(const fft::VectorField&, fft::VectorField& nhat, double) {
  if (!owns_mean_mode_) return;
  for (int c = 0; c < 3; ++c)
    if (modes_[c] == MeanFlowMode::dynamic)
      nhat[c].spectral()[0] = -penalization_->total_force_all_colours()[c] / m_fluid_;
}

void MeanFlow::after_step(fft::VectorField& uhat, double) {
  if (!owns_mean_mode_) return;
  for (int c = 0; c < 3; ++c)
    if (modes_[c] == MeanFlowMode::fixed) uhat[c].spectral()[0] = value_[c];
}

}  // namespace wingbeat::penal

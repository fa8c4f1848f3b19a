#include "time/integrating_factor.hpp"

#include <cmath>
#include <stdexcept>

namespace wingbeat::time {

IntegratingFactor::IntegratingFactor(const grid::Grid& g, const ops::DealiasMask& dealias, double nu)
    : g_(&g), dealias_(&dealias), nu_(nu) {
  if (!(nu >= 0.0)) throw std::invalid_argument("viscosity must be >= 0");
  for (int d = 0; d < 3; ++d) e_[d].assign(g.k2(d).size(), 1.0);
}

void IntegratingFactor::set_dt(double dt) {
  if (dt == dt_) return;
  dt_ = dt;
  for (int d = 0; d < 3; ++d) {
    const auto& k2 = g_->k2(d);
    for (std::size_t j = 0; j < k2.size(); ++j) e_[d][j] = std::exp(-nu_ * k2[j] * dt);
  }
}

}  // namespace wingbeat::time

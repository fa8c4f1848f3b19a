#pragma once
/// \file uniform_force.hpp
/// A uniform body force G per unit mass (a mean pressure gradient −∂p/∂x), added to the mean
/// mode of the right-hand side: what drives channel (Poiseuille) flows.

#include <array>
#include <cstdio>
#include <string>

#include "grid/grid.hpp"
#include "solver/term.hpp"

namespace wingbeat::solver {

class UniformForce : public Term {
 public:
  UniformForce(const grid::Grid& g, std::array<double, 3> force) : g_(g), force_(force) {}
  std::string name() const override {
    char b[96];
    std::snprintf(b, sizeof b, "uniform body force (%g, %g, %g)", force_[0], force_[1], force_[2]);
    return b;
  }
  void add_spectral(const fft::VectorField&, fft::VectorField& nhat, double) override {
    if (g_.s0_begin() != 0 || g_.s0_count() == 0) return;  // k = 0 lives on the first rank
    for (int c = 0; c < 3; ++c) nhat[c].spectral()[0] += force_[c];
  }

 private:
  const grid::Grid& g_;
  std::array<double, 3> force_;
};

}  // namespace wingbeat::solver

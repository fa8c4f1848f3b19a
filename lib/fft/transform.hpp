#pragma once
/// \file transform.hpp
/// FFTW-MPI 3-D real-to-complex transforms of Field buffers, in place. Plans are made once in
/// the constructor (RAII) and executed on any Field of the same grid.
/// Convention (FLUSI): the forward transform is normalized by 1/N, so û(0) is the mean.

#include <string>

#include "fft/field.hpp"
#include "grid/grid.hpp"

namespace wingbeat::fft {

/// FFTW planner rigour: estimate (tests, instant), measure / patient (production; slower
/// planning, faster transforms; a wisdom file makes re-planning instant).
enum class Planner { estimate, measure, patient };

/// Parses "estimate" | "measure" | "patient"; throws std::invalid_argument naming the choices.
Planner parse_planner(const std::string& name);

class Transform {
 public:
  /// wisdom_file: if non-empty, read before planning (when it exists) and rewritten after.
  Transform(const grid::Grid& grid, Planner planner = Planner::estimate,
            const std::string& wisdom_file = "");
  ~Transform();
  Transform(const Transform&) = delete;
  Transform& operator=(const Transform&) = delete;

  /// Physical -> spectral, normalized by 1/N.
  void forward(Field& f) const;
  /// Physical -> spectral without the 1/N factor (for callers that fold it into a later pass).
  void forward_unnormalized(Field& f) const;
  /// Spectral -> physical (no factor: the inverse of forward()). Destroys nothing else.
  void backward(Field& f) const;

  void forward(VectorField& v) const;
  void backward(VectorField& v) const;

  const grid::Grid& grid() const { return grid_; }

 private:
  const grid::Grid& grid_;
  void* forward_plan_ = nullptr;   // fftw_plan, kept opaque so the header needs no fftw3.h
  void* backward_plan_ = nullptr;
};

}  // namespace wingbeat::fft

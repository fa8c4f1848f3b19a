#pragma once
/// \file transform.hpp
/// FFTW-MPI 3-D real-to-complex transforms of Field buffers, in place. Plans are made once in
/// the constructor (RAII) and executed on any Field of the same grid.
/// Convention (FLUSI): the forward transform is normalized by 1/N, so û(0) is the mean.

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "fft/field.hpp"
#include "fft/pruned_transform.hpp"
#include "grid/grid.hpp"

namespace wingbeat::fft {

/// FFTW planner rigour: estimate (tests, instant), measure / patient (production; slower
/// planning, faster transforms; a wisdom file makes re-planning instant).
enum class Planner { estimate, measure, patient };

/// Parses "estimate" | "measure" | "patient"; throws std::invalid_argument naming the choices.
Planner parse_planner(const std::string& name);

class Transform {
 public:
  /// wisdom_file: if non-empty, read before planning (when it exists) and rewritten after,
  /// atomically; "auto": default_wisdom_file(). Not used with the estimate planner.
  /// truncation: the modes the *_truncated transforms keep (the solver's dealiasing box);
  /// none: they are the full transforms. prune = false runs them unpruned (the bit-for-bit
  /// reference; MODEL's results are the same either way).
  Transform(const grid::Grid& grid, Planner planner = Planner::estimate,
            const std::string& wisdom_file = "", std::optional<SpectralBox> truncation = std::nullopt,
            bool prune = true);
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

  /// Physical -> spectral where the caller keeps only the truncation box's modes (dealiased
  /// products): the modes outside it come out as exact zeros. normalize = false skips 1/N.
  void forward_truncated(Field& f, bool normalize = true) const;
  /// Spectral -> physical of a field without modes outside the truncation box (any there are
  /// ignored, as if zero).
  void backward_truncated(Field& f) const;
  void forward_truncated(VectorField& v, bool normalize = true) const;
  void backward_truncated(VectorField& v) const;
  /// As above, and visit(c, z_local, plane) sees every plane of component c as it is made
  /// (pruned), or right after (full transforms); in parallel, distinct planes.
  void backward_truncated(VectorField& v, const std::function<void(int c, int z_local, const double* plane)>& visit) const;

  /// The truncation the *_truncated transforms apply, if any (none on natural order with
  /// several ranks, where they fall back to the full transforms).
  const PrunedTransform* pruned() const { return pruned_.get(); }

  const grid::Grid& grid() const { return grid_; }

  /// Seconds the constructor spent planning (wisdom reading and writing included).
  double planning_seconds() const { return planning_seconds_; }
  /// The wisdom file used ("" none), whether it held wisdom, and why it could not be written
  /// ("" when written: the run goes on either way, wisdom only saves planning time).
  const std::string& wisdom_file() const { return wisdom_file_; }
  bool wisdom_read() const { return wisdom_read_; }
  const std::string& wisdom_problem() const { return wisdom_problem_; }

 private:
  void normalize(Field& f) const;

  const grid::Grid& grid_;
  void* forward_plan_ = nullptr;   // fftw_plan, kept opaque so the header needs no fftw3.h
  void* backward_plan_ = nullptr;
  std::unique_ptr<PrunedTransform> pruned_;
  std::string wisdom_file_, wisdom_problem_;
  bool wisdom_read_ = false;
  double planning_seconds_ = 0.0;
};

/// The wisdom file of a grid and layout: $WINGBEAT_WISDOM_DIR, else $XDG_CACHE_HOME/wingbeat,
/// else ~/.cache/wingbeat, named by nx ny nz, ranks, threads, spectral order and planner
/// (wisdom is only valid for the same plans on the same machine kind). "" without any of them.
std::string default_wisdom_file(const grid::Grid& g, Planner planner);

}  // namespace wingbeat::fft

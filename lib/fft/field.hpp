#pragma once
/// \file field.hpp
/// A distributed scalar field stored in one FFTW-aligned buffer that is either physical
/// (real, [z][y][padded x]) or spectral (complex, [s0][s1][kx]); the r2c/c2r transforms run in
/// place, so a field needs no second buffer. Vector fields are three of them.

#include <array>
#include <complex>
#include <cstddef>
#include <span>

#include "grid/grid.hpp"

namespace wingbeat::fft {

using Complex = std::complex<double>;

class Field {
 public:
  Field() = default;
  explicit Field(const grid::Grid& grid);  ///< zero-filled
  ~Field();
  Field(Field&& other) noexcept;
  Field& operator=(Field&& other) noexcept;
  Field(const Field&) = delete;
  Field& operator=(const Field&) = delete;

  double* real() { return reinterpret_cast<double*>(data_); }
  const double* real() const { return reinterpret_cast<const double*>(data_); }
  Complex* spectral() { return reinterpret_cast<Complex*>(data_); }
  const Complex* spectral() const { return reinterpret_cast<const Complex*>(data_); }
  /// Complex numbers held (>= the local spectral slab); 2x as many reals.
  std::size_t capacity() const { return capacity_; }

  void fill_zero();
  void copy_from(const Field& other);
  void swap(Field& other) noexcept;

 private:
  void* data_ = nullptr;
  std::size_t capacity_ = 0;
};

using VectorField = std::array<Field, 3>;

/// A zero-filled vector field (three components) on the grid.
VectorField make_vector_field(const grid::Grid& grid);

/// Bytes currently held by all Field buffers of this process (for memory-per-point reports).
std::size_t field_bytes_allocated();

}  // namespace wingbeat::fft

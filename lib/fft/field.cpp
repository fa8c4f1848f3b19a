#include "fft/field.hpp"

#include <fftw3.h>

#include <atomic>
#include <cstring>
#include <new>
#include <utility>

namespace wingbeat::fft {

namespace {
std::atomic<std::size_t> g_bytes{0};
}

std::size_t field_bytes_allocated() { return g_bytes.load(); }

Field::Field(const grid::Grid& grid) : capacity_(grid.alloc_complex()) {
  data_ = fftw_malloc(capacity_ * sizeof(Complex));
  if (data_ == nullptr) throw std::bad_alloc();
  g_bytes += capacity_ * sizeof(Complex);
  fill_zero();
}

Field::~Field() {
  if (data_ != nullptr) {
    fftw_free(data_);
    g_bytes -= capacity_ * sizeof(Complex);
  }
}

Field::Field(Field&& other) noexcept { swap(other); }

Field& Field::operator=(Field&& other) noexcept {
  swap(other);
  return *this;
}

void Field::swap(Field& other) noexcept {
  std::swap(data_, other.data_);
  std::swap(capacity_, other.capacity_);
}

void Field::fill_zero() {
  if (data_ != nullptr) std::memset(data_, 0, capacity_ * sizeof(Complex));
}

void Field::copy_from(const Field& other) {
  std::memcpy(data_, other.data_, capacity_ * sizeof(Complex));
}

VectorField make_vector_field(const grid::Grid& grid) {
  return {Field(grid), Field(grid), Field(grid)};
}

}  // namespace wingbeat::fft

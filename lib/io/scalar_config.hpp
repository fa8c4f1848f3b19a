#pragma once
/// \file scalar_config.hpp
/// FLUSI's passive scalars read from [PassiveScalar] and [Scalar1] .. [Scalar9], with the checks
/// that span sections (the fluid's time scheme, the source's rate).

#include <optional>

#include "io/parameters.hpp"
#include "scalar/passive_scalar.hpp"

namespace wingbeat::io {

/// The scalars of use_passive_scalar=1 (nullopt when it is 0). c_eta: the fluid's C_η, each
/// scalar's default ε and gauss_blob's rate. Throws InputError naming file, key and the allowed
/// values.
std::optional<scalar::PassiveScalarParameters> read_scalar_config(const Parameters& p, double c_eta);

}  // namespace wingbeat::io

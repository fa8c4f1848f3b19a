#pragma once
/// \file kinematics_file.hpp
/// FLUSI's wing-kinematics files, read unchanged: section [kinematics], type=fourier,
/// nfft_phi/alpha/theta, a0_*, ai_*, bi_* (space-separated, possibly empty), units=degree|radian,
/// convention=flusi|sisc (sisc flips the sign of the deviation θ). Hermite files are reported
/// as not supported yet.

#include <string>

#include "insect/kinematics.hpp"
#include "insect/kinematics_loader.hpp"

namespace wingbeat::io {

/// Throws InputError naming the file, line and key when the file is unreadable or inconsistent.
insect::FourierKinematics read_kinematics_file(const std::string& path);

/// FLUSI's kinematics-loader file (kineloader.f90, FlappingMotion=kinematics_loader::FILE): a
/// line with t_period (s), one with r_wing (mm), one with the count nk, then nk rows of 13
/// numbers: t, phi, alpha, theta, pitch, vert, horz and the rates of the six (deg and deg/s;
/// only the wing's three are used, as in FLUSI). Normalised as FLUSI does: t / t_period, rates
/// times t_period. FLUSI's interpolation needs t_k = k Δt; a time off that grid by more than
/// 1e-6 Δt is refused, as are nk < 2 and nk > 10000 (FLUSI keeps the first 10000 rows). Throws
/// InputError naming the file and the line.
insect::AngleTable read_kinematics_loader_file(const std::string& path);

}  // namespace wingbeat::io

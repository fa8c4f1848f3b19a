#pragma once
/// \file kinematics_file.hpp
/// FLUSI's wing-kinematics files, read unchanged: section [kinematics], type=fourier,
/// nfft_phi/alpha/theta, a0_*, ai_*, bi_* (space-separated, possibly empty), units=degree|radian,
/// convention=flusi|sisc (sisc flips the sign of the deviation θ). Hermite files are reported
/// as not supported yet.

#include <string>

#include "insect/kinematics.hpp"

namespace wingbeat::io {

/// Throws InputError naming the file, line and key when the file is unreadable or inconsistent.
insect::FourierKinematics read_kinematics_file(const std::string& path);

}  // namespace wingbeat::io

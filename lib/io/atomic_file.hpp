#pragma once
/// \file atomic_file.hpp
/// A small text file written whole or not at all: into NAME.tmp, then renamed over NAME, so a
/// kill leaves the old file or the new one, never a torn one (XDMF indexes, campaign markers).
#include <string>

namespace wingbeat::io {

/// Throws std::runtime_error naming the file if it cannot be written or renamed.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace wingbeat::io

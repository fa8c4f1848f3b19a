#pragma once
// The file readers take paths: each fuzz input is written to one scratch file per process.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace wingbeat::fuzz {

/// Writes the input to this process's scratch file (in $TMPDIR) and returns its path.
inline const std::string& write_scratch(const std::uint8_t* data, std::size_t size, const char* extension) {
  static const std::string path = [&] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir ? dir : "/tmp") + "/wingbeat_fuzz_" + std::to_string(getpid()) + extension;
  }();
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  return path;
}

}  // namespace wingbeat::fuzz

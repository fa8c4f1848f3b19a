// libFuzzer target: the wing-kinematics file reader (FLUSI's Fourier-coefficient INI files).
// Every input must give kinematics or an InputError naming the file.
#include <cstddef>
#include <cstdint>

#include "io/ini_file.hpp"
#include "io/kinematics_file.hpp"
#include "scratch_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = wingbeat::fuzz::write_scratch(data, size, ".ini");
  try {
    (void)wingbeat::io::read_kinematics_file(path);
  } catch (const wingbeat::io::InputError&) {
  }
  return 0;
}

// libFuzzer target: the INI reader, the schema and the run configuration's cross-key checks.
// Any input must end in a clear InputError or a valid configuration; anything else (another
// exception, a sanitizer report, a hang) is a defect.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/ini_file.hpp"
#include "io/parameters.hpp"
#include "io/run_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto ini = wingbeat::io::IniFile::parse(text, "fuzz.ini");
    const auto p = wingbeat::io::Parameters::from_ini(ini, size % 2 == 1);  // strict for odd sizes
    (void)wingbeat::io::RunConfig::from(p);
  } catch (const wingbeat::io::InputError&) {
  }
  return 0;
}

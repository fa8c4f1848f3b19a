// libFuzzer target: the `.t` time-series reader of `wingbeat post` and the per-beat means on
// what it read. Bad files must end in the reader's std::runtime_error (file and line named) or
// the averager's std::invalid_argument; anything else is a defect.
#include <cstddef>
#include <cstdint>
#include <stdexcept>

#include "post/cycle_average.hpp"
#include "scratch_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = wingbeat::fuzz::write_scratch(data, size, ".t");
  try {
    const auto series = wingbeat::post::read_time_series(path);
    (void)wingbeat::post::cycle_means(series, 1.0, 0.0);
  } catch (const std::runtime_error&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}

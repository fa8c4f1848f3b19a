#pragma once
// Where the tests find ../shared: FLUSI's parameter files and test references, read in place and
// never copied into the project. CTest hands over the configure-time WINGBEAT_SHARED_DIR in the
// environment (label `shared`), so that ci/test.sh can point the same binaries at a missing folder
// without rebuilding them; run by hand, the folder beside the checkout is used.
#include <cstdlib>
#include <filesystem>

namespace wingbeat::test {

inline std::filesystem::path shared_dir() {
  if (const char* from_ctest = std::getenv("WINGBEAT_SHARED_DIR"); from_ctest && *from_ctest) return from_ctest;
  return std::filesystem::path(WINGBEAT_SOURCE_DIR) / ".." / "shared";
}

}  // namespace wingbeat::test

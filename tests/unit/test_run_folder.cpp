// One run per output folder: the claim is exclusive, freed with its holder, and names the folder.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "io/run_folder.hpp"

using wingbeat::io::RunFolderClaim;
using wingbeat::io::RunFolderError;

namespace {
std::string fresh_folder(const std::string& name) {
  const auto path = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(path);
  std::filesystem::create_directories(path);
  return std::filesystem::canonical(path).string();
}
}  // namespace

TEST(RunFolderClaim, ASecondClaimOfAHeldFolderFailsNamingItAndTheFolderIsFreeAgainAfterwards) {
  const std::string folder = fresh_folder("wingbeat_claimed_folder");
  std::optional<RunFolderClaim> first(std::in_place, MPI_COMM_SELF, folder);
  EXPECT_TRUE(first->warning().empty()) << first->warning();
  // flock belongs to the open folder, not the process: a second opening is refused even here.
  try {
    RunFolderClaim second(MPI_COMM_SELF, folder);
    FAIL() << "a second claim of a held folder succeeded";
  } catch (const RunFolderError& e) {
    EXPECT_NE(std::string(e.what()).find("another process holds output folder '" + folder + "'"), std::string::npos)
        << e.what();
  }
  first.reset();
  EXPECT_NO_THROW(RunFolderClaim again(MPI_COMM_SELF, folder));
  EXPECT_TRUE(std::filesystem::is_empty(folder)) << "the claim wrote into the folder";
  std::filesystem::remove_all(folder);
}

TEST(RunFolderClaim, AMissingFolderIsAClearError) {
  try {
    RunFolderClaim claim(MPI_COMM_SELF, "/nonexistent-wingbeat-folder");
    FAIL() << "claimed a folder that does not exist";
  } catch (const RunFolderError& e) {
    EXPECT_NE(std::string(e.what()).find("'/nonexistent-wingbeat-folder' is not writable (No such file or directory)"),
              std::string::npos)
        << e.what();
  }
}

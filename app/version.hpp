#pragma once
/// \file version.hpp
/// What `wingbeat --version` prints: the project's version (CMake's) and the git commit the
/// program was built from. The commit lives in a small source that the build regenerates
/// (app/git_commit.cmake) whenever it changes, so a rebuild after a commit relinks without
/// recompiling anything else.
#include <string>

namespace wingbeat::app {

/// The commit's hash (12 digits), "+ uncommitted changes" where the tree differed from it, or
/// "unknown" where the build had no git checkout. Defined in the generated git_commit.cpp.
const char* git_commit();

inline std::string version_text() { return std::string("wingbeat ") + WINGBEAT_VERSION + " (commit " + git_commit() + ")"; }

}  // namespace wingbeat::app

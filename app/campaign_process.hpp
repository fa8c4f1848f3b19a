#pragma once
/// \file campaign_process.hpp
/// Child processes of `wingbeat campaign`: a run is `mpirun ... wingbeat run` in its folder,
/// with its output in the folder's log. Children die with the process that started them
/// (PR_SET_PDEATHSIG), so a killed campaign leaves no run holding a folder.

#include <sys/types.h>

#include <string>
#include <vector>

namespace wingbeat::app {

/// This program's own executable (what the runs and tasks start).
std::string self_executable();

/// Starts argv in folder `cwd` (unchanged if empty) with stdout and stderr appended to `log`
/// (the parent's if empty). Throws std::runtime_error if it cannot start.
pid_t spawn(const std::vector<std::string>& argv, const std::string& cwd, const std::string& log);

/// Waits for child `pid` (-1: any child); returns its pid and sets `code` to its exit status
/// (128 + signal number if a signal ended it). Returns -1 when there is no child.
pid_t wait_child(pid_t pid, int& code);

/// spawn + wait_child.
int run_command(const std::vector<std::string>& argv, const std::string& cwd, const std::string& log);

/// Runs argv and returns what it printed on stdout (its exit status in `code`).
std::string capture_command(const std::vector<std::string>& argv, int& code);

/// Splits a command line at blanks (no quoting: the launcher templates are plain words).
std::vector<std::string> split_words(const std::string& text);

}  // namespace wingbeat::app

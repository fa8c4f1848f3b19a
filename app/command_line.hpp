#pragma once
/// \file command_line.hpp
/// What the commands of the wingbeat program share: which rank prints, numbers from the command
/// line (a bad one is std::invalid_argument naming the option), `--key value` options parsed
/// against a command's table of options, and the nearest valid name for a misspelt one.
#include <mpi.h>

#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace wingbeat::app {

inline bool root() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r == 0;
}

/// Before MPI starts (help, version, a refused command line): rank 0 of an mpirun or srun
/// launch, as the launcher's environment says, or a process started alone.
bool first_rank_by_environment();

inline double number(const std::string& key, const std::string& value) {
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0') throw std::invalid_argument(key + " " + value + ": not a number");
  return v;
}

/// One option of a command, as its table in commands.hpp names it.
struct OptionSpec {
  const char* name;  ///< "--out"
  int values;        ///< how many values follow it (0: a switch)
};
using OptionList = std::vector<OptionSpec>;

/// Options of the form --key value (after the command) and the positional arguments.
struct Options {
  std::map<std::string, std::vector<std::string>> values;
  std::vector<std::string> positional;
  bool has(const std::string& k) const { return values.count(k) != 0; }
  double real(const std::string& k) const;
  double real(const std::string& k, double fallback) const { return has(k) ? real(k) : fallback; }
  std::string text(const std::string& k, const std::string& fallback) const {
    return has(k) ? values.at(k).front() : fallback;
  }
};

/// args[0] is the command; every argument starting with "--" must be one of `options` (else
/// std::invalid_argument naming the nearest), followed by its values; the rest are positional.
Options parse(const std::vector<std::string>& args, const OptionList& options);

/// A command's outputs must not replace existing files (a run's own outputs, an earlier
/// command's) unasked: std::invalid_argument naming the first that exists, unless `--force`.
void refuse_to_replace(const std::vector<std::string>& outputs, const Options& o);

/// The first argument after the command that starts with "--" and is not one of `options`
/// (skipping the values of those that are), or "" if there is none.
std::string unknown_option(const std::vector<std::string>& args, const OptionList& options);

/// " (did you mean 'NAME'?)" for the nearest candidate, or "".
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace wingbeat::app

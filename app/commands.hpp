#pragma once
/// \file commands.hpp
/// The commands of the wingbeat program. Two tables, each the one place a command's name,
/// synopsis, one-line summary, help and options live: the program's commands (main.cpp; FLUSI's
/// forms among them) and post's sub-commands (post_commands.cpp). Help, usage errors, the
/// nearest name for a misspelt one, docs/reference/commands.md and the dispatch all come from
/// them; each command parses its arguments against its own row's options.
/// Parsed by hand (command_line.hpp), not with a library such as CLI11: FLUSI's forms take any
/// argument holding ".ini" as the command and `--postprocess --MODE ARGS` with FLUSI's own
/// rules, and the options keep their spellings (`--n NX NY NZ`, `--beats FIRST LAST`).
#include <string>
#include <vector>

#include "command_line.hpp"

namespace wingbeat::app {

using Args = std::vector<std::string>;

struct Command {
  std::vector<std::string> names;  ///< what argv[1] is; "PARAMS.ini" stands for any argument with ".ini"
  const char* synopsis;            ///< after "wingbeat "
  const char* summary;             ///< one line, in the command list of `wingbeat --help`
  const char* details;             ///< the rest of `wingbeat help NAME` ("" for none)
  OptionList options;              ///< every option the command takes
  int (*handler)(const Args& args);  ///< args: argv[1..]
  bool mpi;                        ///< the command runs in MPI (help, version, campaign run before it)
  bool flusi;                      ///< FLUSI's form: FLUSI's rules for its arguments, not the options check
};
const std::vector<Command>& commands();
/// The row whose names hold `first`, or nullptr.
const Command* find_command(const std::string& first);

struct PostCommand {
  const char* name;
  const char* synopsis;  ///< after "wingbeat post "
  const char* summary;   ///< one line, in the list of `wingbeat post --help`
  const char* details;   ///< the rest of `wingbeat post NAME --help`
  OptionList options;
  int (*handler)(const Args& post_args);  ///< post_args[0] is the name
  bool collective;  ///< every rank runs it (field files); else rank 0 alone (text files), its exit code broadcast
};
const std::vector<PostCommand>& post_commands();
/// The row named `name` (std::out_of_range for a name not in the table).
const PostCommand& post_command_named(const std::string& name);

/// The help texts: each begins with its "usage: wingbeat ..." line.
std::string command_help(const Command& c);
std::string post_help(const PostCommand& c);
std::string post_list_help();
/// The usage line of a post command and where its help is (for a usage error's message).
std::string post_usage_hint(const std::string& name);
/// The same for a command of the main table, by any of its names.
std::string command_usage_hint(const std::string& name);

/// `run PARAMS.ini [...]` and `check PARAMS.ini [...]` (args[0] is "run" or "check").
int run_command(const Args& args);
/// `case BASE.ini --resolution N [...]`: a case file at another grid (no MPI).
int case_command(const Args& args);
/// `post CMD ...`: post_args[0] is the post command. MPI is running.
int post_command(const Args& post_args);
/// `post CMD --help`, `post --help`, or a refused post command line, before MPI starts: the exit
/// code, or -1 where the command is to run.
int post_front_door(const Args& post_args);

}  // namespace wingbeat::app

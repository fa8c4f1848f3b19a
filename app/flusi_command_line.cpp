#include "flusi_command_line.hpp"

#include <mpi.h>

#include <cstdio>
#include <fstream>

#include "command_line.hpp"
#include "commands.hpp"
#include "flusi_post_fields.hpp"

namespace wingbeat::app {

namespace {

/// FLUSI writes its verdict here at the end of every invocation (flusi.f90, compare_key.f90,
/// compare_timeseries.f90): "on some machines, returning an exit code does not work".
int with_return_file(int code) {
  if (root()) {
    std::ofstream out("return", std::ios::trunc);
    out << (code == 0 ? 0 : 1) << '\n';
    if (!out) std::fprintf(stderr, "wingbeat: cannot write FLUSI's 'return' file here\n");
  }
  return code;
}

void list_modes() {
  for (const auto& m : flusi_post_modes()) std::fprintf(stderr, "  %-22s %s\n", m.flusi, m.arguments);
  for (const auto& m : flusi_field_modes()) std::fprintf(stderr, "  %-22s %s\n", m.flusi, m.arguments);
}

int postprocess(const std::vector<std::string>& args) {
  if (args.size() < 2) {
    if (root()) {
      std::fprintf(stderr, "wingbeat --postprocess: no mode given; FLUSI's modes that Wingbeat answers:\n");
      list_modes();
    }
    return 2;
  }
  for (const auto& m : flusi_field_modes())
    if (args[1] == m.flusi) return run_flusi_field_mode(m, {args.begin() + 1, args.end()});
  for (const auto& m : flusi_post_modes())
    if (args[1] == m.flusi) {
      std::vector<std::string> post_args{m.wingbeat};
      post_args.insert(post_args.end(), args.begin() + 2, args.end());
      return post_command(post_args);
    }
  if (root()) {
    std::fprintf(stderr, "wingbeat --postprocess: FLUSI's mode '%s' is not provided by Wingbeat (docs/flusi.md); its "
                 "modes here:\n", args[1].c_str());
    list_modes();
    std::fprintf(stderr, "Wingbeat's own post-processing: wingbeat post (wingbeat --help)\n");
  }
  return 2;
}

}  // namespace

const std::vector<FlusiPostMode>& flusi_post_modes() {
  static const std::vector<FlusiPostMode> modes = {
      {"--keyvalues", "keyvalues", "FIELD.h5  (writes FIELD.key)"},
      {"--compare-keys", "compare-keys", "PRESENT.key REFERENCE.key"},
      {"--compare-timeseries", "compare-timeseries", "PRESENT.t REFERENCE.t"},
  };
  return modes;
}

int flusi_command(const std::vector<std::string>& args) {
  const std::string& first = args.at(0);
  if (first == "--postprocess" || first == "-p") return with_return_file(postprocess(args));
  if (first == "--dry-run") {
    if (args.size() != 2) {
      if (root()) std::fprintf(stderr, "wingbeat --dry-run: needs one parameter file (FLUSI: flusi --dry-run PARAMS.ini)\n");
      return with_return_file(2);
    }
    return with_return_file(run_command({"run", args[1], "--dry-run", "--force"}));
  }
  if (args.size() != 1) {
    if (root()) std::fprintf(stderr, "wingbeat %s: FLUSI's run takes the parameter file alone\n", first.c_str());
    return with_return_file(2);
  }
  return with_return_file(run_command({"run", first, "--force"}));
}

}  // namespace wingbeat::app

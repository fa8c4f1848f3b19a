#include "io/run_control.hpp"

#include <algorithm>
#include <csignal>
#include <fstream>
#include <sstream>

namespace wingbeat::io {

namespace {
volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_signal(int s) { g_signal = s; }

bool control_file_says_stop(const std::string& path) {
  std::ifstream in(path);
  if (!in) return false;
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  s.erase(std::remove_if(s.begin(), s.end(), [](char c) { return c == ' ' || c == '\t'; }), s.end());
  return s.find("runtime_control=save_stop") != std::string::npos;
}
}  // namespace

RunControl::RunControl(MPI_Comm comm, double wall_limit_hours, std::string control_file)
    : comm_(comm), start_(MPI_Wtime()), wall_limit_s_(wall_limit_hours * 3600.0),
      control_file_(std::move(control_file)) {
  std::signal(SIGTERM, on_signal);
  std::signal(SIGUSR1, on_signal);
}

double RunControl::elapsed_seconds() const { return MPI_Wtime() - start_; }

StopReason RunControl::poll(double poll_seconds) {
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  int reason = 0;
  if (g_signal != 0) reason = static_cast<int>(StopReason::signal);
  else if (wall_limit_s_ > 0 && elapsed_seconds() > wall_limit_s_) reason = static_cast<int>(StopReason::wall_time);
  else if (rank == 0 && elapsed_seconds() - last_poll_ >= poll_seconds) {
    last_poll_ = elapsed_seconds();
    if (control_file_says_stop(control_file_)) reason = static_cast<int>(StopReason::control_file);
  }
  MPI_Allreduce(MPI_IN_PLACE, &reason, 1, MPI_INT, MPI_MAX, comm_);
  return static_cast<StopReason>(reason);
}

void RunControl::acknowledge_control_file() {
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  if (rank == 0) std::ofstream(control_file_, std::ios::trunc) << "runtime_control=nothing;\n";
}

std::string RunControl::describe(StopReason r) {
  switch (r) {
    case StopReason::none: return "none";
    case StopReason::signal: return "signal (SIGTERM/SIGUSR1)";
    case StopReason::wall_time: return "wall-time limit wtimemax";
    case StopReason::control_file: return "runtime_control=save_stop";
  }
  return "?";
}

}  // namespace wingbeat::io

#include "campaign_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>

namespace wingbeat::app {

std::string self_executable() {
  // Read once, at the campaign's start: a rebuild while a campaign runs replaces the file, and
  // /proc/self/exe then names a deleted one; the path itself (now the new build) stays right.
  static const std::string path = [] {
    std::string p = std::filesystem::read_symlink("/proc/self/exe").string();
    const std::string deleted = " (deleted)";
    if (p.size() > deleted.size() && p.compare(p.size() - deleted.size(), deleted.size(), deleted) == 0)
      p.resize(p.size() - deleted.size());
    return p;
  }();
  return path;
}

std::vector<std::string> split_words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  std::string w;
  while (in >> w) words.push_back(w);
  return words;
}

namespace {

pid_t start(const std::vector<std::string>& argv, const std::string& cwd, int out_fd) {
  if (argv.empty()) throw std::runtime_error("empty command");
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot start a process: ") + std::strerror(errno));
  if (pid == 0) {
    // Only async-signal-safe calls from here to exec.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);  // the parent died before prctl took hold
    if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(126);
    if (out_fd >= 0) {
      dup2(out_fd, STDOUT_FILENO);
      dup2(out_fd, STDERR_FILENO);
    }
    execvp(args[0], args.data());
    _exit(127);
  }
  return pid;
}

}  // namespace

pid_t spawn(const std::vector<std::string>& argv, const std::string& cwd, const std::string& log) {
  int fd = -1;
  if (!log.empty()) {
    fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd < 0) throw std::runtime_error("cannot open the log " + log + ": " + std::strerror(errno));
  }
  // The log's descriptor is O_CLOEXEC, but dup2 clears that flag on the child's 1 and 2.
  const pid_t pid = start(argv, cwd, fd);
  if (fd >= 0) close(fd);
  return pid;
}

pid_t wait_child(pid_t pid, int& code) {
  int status = 0;
  pid_t got;
  do got = waitpid(pid, &status, 0);
  while (got < 0 && errno == EINTR);
  if (got < 0) return -1;
  code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  return got;
}

int run_command(const std::vector<std::string>& argv, const std::string& cwd, const std::string& log) {
  int code = 0;
  wait_child(spawn(argv, cwd, log), code);
  return code;
}

std::string capture_command(const std::vector<std::string>& argv, int& code) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  pid_t pid;
  try {
    pid = start(argv, "", fds[1]);
  } catch (...) {
    close(fds[0]), close(fds[1]);
    throw;
  }
  close(fds[1]);
  std::string out;
  char buffer[4096];
  ssize_t got;
  while ((got = read(fds[0], buffer, sizeof buffer)) != 0) {
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) break;
    out.append(buffer, static_cast<std::size_t>(got));
  }
  close(fds[0]);
  wait_child(pid, code);
  return out;
}

}  // namespace wingbeat::app

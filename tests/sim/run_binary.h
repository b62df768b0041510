// Runs the abrods binary (path from CMake) and captures exit code and stderr.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace abrods::testing {

struct RunResult {
  int code = -1;
  std::string out;  // stdout and stderr together
};

inline RunResult run_shell(const std::string& cmd) {
  RunResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

inline RunResult run_abrods(const std::string& args) {
  return run_shell(std::string(ABRODS_BIN) + " " + args + " 2>&1");
}

// Starts abrods with `args`, sends SIGINT after `seconds`, and prints its
// exit code as "rc=N" after whatever `then` (a shell command) prints.
inline RunResult interrupt_abrods(const std::string& args, int seconds, const std::string& then) {
  return run_shell(std::string(ABRODS_BIN) + " " + args + " & pid=$!; sleep " +
                   std::to_string(seconds) + "; kill -INT $pid; wait $pid; echo rc=$?; " + then);
}

}  // namespace abrods::testing

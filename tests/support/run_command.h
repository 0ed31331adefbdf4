// Runs a command line through the shell for the tests that drive
// atmosphere-render, capturing its exit code, stdout and stderr.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace atmosphere_test {

struct CommandResult {
  int exit_code = -1;  // the process's exit status; -1 if it did not exit normally
  std::string out;     // stdout
  std::string err;     // stderr
};

// Quotes `text` for a POSIX shell.
inline std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

// Runs `command` (a shell command line) with stderr captured to a file under
// `scratch_dir`, and stdout captured too or, where `stdout_path` is given,
// redirected to that file (e.g. /dev/full; `out` is then empty).
inline CommandResult run_command(const std::string& command, const std::string& scratch_dir,
                                 const std::string& stdout_path = "") {
  namespace fs = std::filesystem;
  static int counter = 0;
  fs::create_directories(scratch_dir);
  const std::string err_path = scratch_dir + "/stderr-" + std::to_string(::getpid()) + "-" +
                               std::to_string(counter++) + ".txt";
  CommandResult result;
  std::string line = command + " 2>'" + err_path + "'";
  if (!stdout_path.empty()) line += " >" + shell_quote(stdout_path);
  FILE* pipe = ::popen(line.c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) result.out.append(buffer, n);
  const int status = ::pclose(pipe);
  if (status != -1 && WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  std::ifstream err(err_path, std::ios::binary);
  result.err.assign(std::istreambuf_iterator<char>(err), std::istreambuf_iterator<char>());
  err.close();
  fs::remove(err_path);
  return result;
}

}  // namespace atmosphere_test

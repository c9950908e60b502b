#pragma once
// Runs a shell command for the end-to-end tests, returning its exit code and combined output.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace cobeam::test {

struct ShellResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

inline ShellResult shell(const std::string& command) {
  ShellResult r;
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return {-1, "popen failed"};
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe)) r.output += buffer;
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

/// Shorthand: runs `command`, stores its output in `output`, returns the exit code.
inline int run(const std::string& command, std::string& output) {
  ShellResult r = shell(command);
  output = std::move(r.output);
  return r.exit_code;
}

/// Runs the Python `script` (written to dir/check.py) with the run folder as its argument: the
/// end-to-end tests that read a run's files with numpy and meshio.
inline ShellResult python_check(const std::filesystem::path& dir, const char* script,
                                const std::filesystem::path& run_dir) {
  std::ofstream(dir / "check.py") << script;
  return shell(std::string(COBEAM_PYTHON) + " " + (dir / "check.py").string() + " " + run_dir.string());
}

}  // namespace cobeam::test

// Helpers of the command-line tests (test_cli*.cpp): run the program built in this tree as a
// user runs it, with its stderr captured, in fresh temporary folders.

#ifndef AG_CLI_TEST_SUPPORT_H
#define AG_CLI_TEST_SUPPORT_H

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#ifdef AG_CLI_EXECUTABLE

namespace ag_cli_test {

namespace fs = std::filesystem;

/// The exit status and the stderr of one run.
struct Cli_run
{
  int status;
  std::string err;
};

/// Runs the program with `args` (stdout discarded, stderr captured). CTest runs every test in a
/// process of its own, so the process id makes the file names unique.
inline Cli_run run_cli(const std::string& args)
{
  const fs::path err = fs::temp_directory_path() / ("ag_cli_err_" + std::to_string(::getpid()) + ".txt");
  const std::string cmd = std::string(AG_CLI_EXECUTABLE) + " " + args + " > /dev/null 2> " + err.string();
  const int raw = std::system(cmd.c_str());
  std::ifstream f(err);
  std::stringstream s;
  s << f.rdbuf();
  fs::remove(err);
  return Cli_run{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, s.str()};
}

/// A temporary folder path for `name`, removed if it exists.
inline fs::path fresh_dir(const std::string& name)
{
  const fs::path d = fs::temp_directory_path() / ("ag_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

/// The JSON file `p`.
inline nlohmann::json read_json(const fs::path& p)
{
  std::ifstream f(p);
  return nlohmann::json::parse(f);
}

} // namespace ag_cli_test

#endif // AG_CLI_EXECUTABLE

#endif // AG_CLI_TEST_SUPPORT_H

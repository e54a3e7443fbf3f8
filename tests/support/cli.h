// Running the quern binary from tests, capturing what it prints.
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/temp_dir.h"

namespace quern::testing {

struct CliResult {
  int exit_code;
  std::string out;  // stdout
  std::string err;  // stderr
};

// env: assignments put before the command ("QUERN_PYTHON=x PATH=...").
inline CliResult runQuern(const std::string& args, const TempDir& dir,
                          const std::string& env = "") {
  const std::string err_file = dir.file("stderr.txt");
  const std::string command = env + (env.empty() ? "" : " ") + std::string(QUERN_BINARY_DIR) +
                              "/quern " + args + " 2>" + err_file;
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out, readFile(err_file)};
}

// Starts quern with `args` (stdout and stderr into `log_file`) and returns its pid, for tests that
// signal it while it runs.
inline pid_t startQuern(const std::vector<std::string>& args, const std::string& log_file) {
  std::vector<std::string> argv_text{std::string(QUERN_BINARY_DIR) + "/quern"};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, STDOUT_FILENO, log_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&files, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &files, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&files);
  return rc == 0 ? pid : -1;
}

// Polls `ready` every 100 ms for at most `limit`: whether it came true. For tests that signal a
// command once it has got far enough (a case under way, an evaluation done).
template <class Ready>
bool pollUntil(const Ready& ready, std::chrono::seconds limit = std::chrono::seconds(300)) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (!ready()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return true;
}

// Waits for it: its exit code, or 128 + the signal that killed it.
inline int waitQuern(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace quern::testing

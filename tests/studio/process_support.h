// Starting the real studio (and xdotool) from a test: run a program to the end with its
// output in a file, or keep one running in the background until the fixture ends.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace cogddn::test {

// A child process with stdout and stderr in `log`; killed and reaped when destroyed.
class ChildProcess {
 public:
  ChildProcess(const std::vector<std::string>& args, const std::string& log) : log_(log) {
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&files, 1, 2);
    if (posix_spawnp(&pid_, argv[0], &files, nullptr, argv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&files);
  }
  ~ChildProcess() {
    if (pid_ <= 0 || exit_status_ >= 0) return;
    kill(pid_, SIGTERM);
    wait();
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0; }
  // Waits for the exit; the exit code, or 128 + the signal.
  int wait() {
    if (pid_ <= 0) return -1;
    if (exit_status_ >= 0) return exit_status_;
    int status = 0;
    waitpid(pid_, &status, 0);
    exit_status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return exit_status_;
  }
  // Whether it has exited (without waiting).
  bool exited() {
    if (pid_ <= 0 || exit_status_ >= 0) return true;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) != pid_) return false;
    exit_status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return true;
  }
  std::string output() const {
    std::ifstream in(log_);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

 private:
  std::string log_;
  pid_t pid_ = -1;
  int exit_status_ = -1;
};

struct Finished {
  int exit_status = -1;
  std::string output;
};

// Runs a program (looked up on PATH) to the end.
inline Finished run_program(const std::vector<std::string>& args, const std::string& log) {
  ChildProcess child(args, log);
  Finished out;
  out.exit_status = child.wait();
  out.output = child.output();
  return out;
}

}  // namespace cogddn::test

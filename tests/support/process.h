#pragma once
// Start the overtop binary as a child process (stdout/stderr to a file), for end-to-end tests.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace overtop::test {

struct Child {
  pid_t pid = -1;
  std::filesystem::path log;
};

// Runs OVERTOP_BINARY with args in `cwd`; output to `log`. SIGINT is reset to its default in the
// child, so that a test runner that ignores it does not pass that on through exec. `in_child`
// runs in the child before exec (a resource limit, say).
inline Child start_overtop(const std::vector<std::string>& args, const std::filesystem::path& cwd,
                           const std::filesystem::path& log, void (*in_child)() = nullptr) {
  Child c;
  c.log = log;
  c.pid = fork();
  if (c.pid == 0) {
    signal(SIGINT, SIG_DFL);
    if (in_child) in_child();
    if (chdir(cwd.c_str()) != 0) _exit(127);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    std::vector<char*> argv;
    std::string exe = OVERTOP_BINARY;
    argv.push_back(exe.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  return c;
}

inline int wait_exit(const Child& c) {
  int status = 0;
  waitpid(c.pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

inline int run_overtop(const std::vector<std::string>& args, const std::filesystem::path& cwd,
                       std::string* output = nullptr) {
  const auto log = cwd / "overtop.log";
  const int code = wait_exit(start_overtop(args, cwd, log));
  if (output) {
    std::ifstream f(log);
    std::stringstream s;
    s << f.rdbuf();
    *output = s.str();
  }
  return code;
}

inline std::size_t count_lines(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::size_t n = 0;
  std::string line;
  while (std::getline(f, line)) ++n;
  return n;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

}  // namespace overtop::test

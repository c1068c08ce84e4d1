// SPDX-License-Identifier: Apache-2.0
// Runs the real `biimaps` executable as a child process, for tests that
// need its exit status, a resource limit, or to kill it part-way.
#ifndef BIIMAPS_TESTS_CLI_SUBPROCESS_H_
#define BIIMAPS_TESTS_CLI_SUBPROCESS_H_

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/ptrace.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <sys/user.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <vector>

namespace biimaps::cli::testing {

inline std::string BiimapsExecutable() {
  return std::string(BIIMAPS_BINARY_DIR) + "/cli/biimaps";
}

struct ChildOptions {
  // RLIMIT_FSIZE for the child (0: none); SIGXFSZ is ignored, so a write
  // beyond it fails with EFBIG as on a full disk.
  rlim_t max_file_bytes = 0;
  double timeout_seconds = 120;
};

struct ChildResult {
  bool exited = false;  // false: killed by a signal (see signal)
  int exit_code = -1;
  int signal = 0;
  bool timed_out = false;
  std::string out;  // stdout and stderr, interleaved
  double seconds = 0;
};

class Child {
 public:
  Child(const std::vector<std::string>& args, const ChildOptions& options)
      : options_(options) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) return;
    std::vector<std::string> argv_storage = args;
    argv_storage.insert(argv_storage.begin(), BiimapsExecutable());
    std::vector<char*> argv;
    for (std::string& a : argv_storage) argv.push_back(a.data());
    argv.push_back(nullptr);
    start_ = std::chrono::steady_clock::now();
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(fds[1], 1);
      ::dup2(fds[1], 2);
      if (options.max_file_bytes > 0) {
        ::signal(SIGXFSZ, SIG_IGN);
        rlimit limit{options.max_file_bytes, options.max_file_bytes};
        ::setrlimit(RLIMIT_FSIZE, &limit);
      }
      ::execv(argv[0], argv.data());
      std::perror("execv");
      ::_exit(127);
    }
    ::close(fds[1]);
    out_fd_ = fds[0];
  }
  ~Child() {
    if (pid_ > 0 && !reaped_) {
      ::kill(pid_, SIGKILL);
      (void)Wait();
    }
    if (out_fd_ >= 0) ::close(out_fd_);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  [[nodiscard]] pid_t pid() const { return pid_; }
  void Kill() const {
    if (pid_ > 0 && !reaped_) ::kill(pid_, SIGKILL);
  }

  // Collects the output until the child closes it, then reaps it; kills
  // it at the timeout.
  ChildResult Wait() {
    ChildResult result;
    if (pid_ <= 0) return result;
    const auto deadline =
        start_ +
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
            std::chrono::duration<double>(options_.timeout_seconds));
    char buffer[4096];
    while (out_fd_ >= 0) {
      auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                      deadline - std::chrono::steady_clock::now())
                      .count();
      if (left <= 0) {
        result.timed_out = true;
        ::kill(pid_, SIGKILL);
        break;
      }
      pollfd p{out_fd_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(left)) <= 0) continue;
      ssize_t n = ::read(out_fd_, buffer, sizeof buffer);
      if (n <= 0) break;
      out_.append(buffer, static_cast<size_t>(n));
    }
    int status = 0;
    ::waitpid(pid_, &status, 0);
    reaped_ = true;
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_)
            .count();
    result.exited = WIFEXITED(status);
    result.exit_code = result.exited ? WEXITSTATUS(status) : -1;
    result.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
    result.out = out_;
    return result;
  }

 private:
  ChildOptions options_;
  pid_t pid_ = -1;
  int out_fd_ = -1;
  bool reaped_ = false;
  std::string out_;
  std::chrono::steady_clock::time_point start_;
};

inline ChildResult RunChild(const std::vector<std::string>& args,
                            const ChildOptions& options = {}) {
  Child child(args, options);
  return child.Wait();
}

#if defined(__x86_64__)
#define BIIMAPS_CAN_TRACE_SYSCALLS 1

// Runs `biimaps ARGS...` under ptrace (output to /dev/null) and kills it
// with SIGKILL as it enters its `nth` (from 1) call of any of `syscalls`:
// an interrupted run at an exact point, e.g. just before the rename of a
// finished temporary file. Returns whether the child got that far (else it
// ran to its end).
inline bool KillAtSyscall(const std::vector<std::string>& args,
                          std::initializer_list<long> syscalls, int nth = 1) {
  std::vector<std::string> argv_storage = args;
  argv_storage.insert(argv_storage.begin(), BiimapsExecutable());
  std::vector<char*> argv;
  for (std::string& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = ::fork();
  if (pid == 0) {
    int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::ptrace(PTRACE_TRACEME, 0, nullptr, nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  if (pid < 0) return false;
  int status = 0;
  ::waitpid(pid, &status, 0);  // the stop at exec
  if (!WIFSTOPPED(status)) return false;
  ::ptrace(PTRACE_SETOPTIONS, pid, nullptr,
           PTRACE_O_TRACESYSGOOD | PTRACE_O_EXITKILL);
  bool entering = true;
  int seen = 0;
  int deliver = 0;
  for (;;) {
    ::ptrace(PTRACE_SYSCALL, pid, nullptr, deliver);
    deliver = 0;
    if (::waitpid(pid, &status, 0) < 0 || WIFEXITED(status) ||
        WIFSIGNALED(status)) {
      return false;
    }
    if (!WIFSTOPPED(status)) continue;
    if (WSTOPSIG(status) != (SIGTRAP | 0x80)) {
      deliver = WSTOPSIG(status);  // a real signal: pass it on
      continue;
    }
    if (entering) {
      user_regs_struct regs{};
      ::ptrace(PTRACE_GETREGS, pid, nullptr, &regs);
      for (long call : syscalls) {
        if (static_cast<long>(regs.orig_rax) == call && ++seen == nth) {
          ::kill(pid, SIGKILL);
          ::waitpid(pid, &status, 0);
          return true;
        }
      }
    }
    entering = !entering;
  }
}
#endif

}  // namespace biimaps::cli::testing

#endif  // BIIMAPS_TESTS_CLI_SUBPROCESS_H_

// Unit tests of tools/quern/interrupt: the first SIGINT or SIGTERM only sets the flag (the run
// stops at its next step and writes what it has), a second one exits at once with 128 + the
// signal, and tracked children get each signal forwarded. Each case runs in a forked child, whose
// exit code carries the verdict, so the test runner's own signal handling is untouched.
#include "tools/quern/interrupt.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <functional>

namespace quern::cli {
namespace {

// Runs `body` in a forked child and returns its exit code (or 128 + the signal that killed it).
int inChild(const std::function<int()>& body) {
  const pid_t pid = fork();
  if (pid == 0) _exit(body());
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(Interrupt, TheFirstSignalOnlySetsTheFlag) {
  for (int signal : {SIGINT, SIGTERM}) {
    const int code = inChild([signal] {
      installInterruptHandlers();
      if (interruptSignal() != 0 || interruptExitCode() != 0) return 10;
      raise(signal);
      if (interruptSignal() != signal) return 11;
      if (interruptName() != (signal == SIGINT ? "SIGINT" : "SIGTERM")) return 12;
      return interruptExitCode();
    });
    EXPECT_EQ(code, 128 + signal) << "signal " << signal;  // the child lived on to return it
  }
}

TEST(Interrupt, ASecondSignalExitsAtOnce) {
  const int code = inChild([] {
    installInterruptHandlers();
    raise(SIGINT);
    raise(SIGINT);  // does not return
    return 0;
  });
  EXPECT_EQ(code, 130);
  // A SIGTERM after a Ctrl-C is a second signal too, and its own exit code.
  EXPECT_EQ(inChild([] {
              installInterruptHandlers();
              raise(SIGINT);
              raise(SIGTERM);
              return 0;
            }),
            143);
}

TEST(Interrupt, TrackedChildrenGetEachSignalForwarded) {
  const int code = inChild([] {
    installInterruptHandlers();
    int ack[2];
    if (pipe(ack) != 0) return 20;
    const pid_t grandchild = fork();
    if (grandchild == 0) {
      // Reports each signal it gets (one byte each); exits with the count once it has two, or
      // with 99 after 10 s.
      static volatile sig_atomic_t got = 0;
      signal(SIGTERM, [](int) { got = got + 1; });
      (void)!write(ack[1], "r", 1);
      int told = 0;
      for (int k = 0; k < 1000 && got < 2; ++k) {
        for (; told < got; ++told) (void)!write(ack[1], "s", 1);
        usleep(10000);
      }
      _exit(got < 2 ? 99 : got);
    }
    char c;
    if (read(ack[0], &c, 1) != 1) return 21;  // ready
    trackChild(grandchild);
    raise(SIGTERM);                                       // forwarded; we live on
    if (read(ack[0], &c, 1) != 1 || c != 's') return 22;  // it got that one
    untrackChild(grandchild);
    kill(grandchild, SIGTERM);  // untracked: only this one reaches it
    int status = 0;
    waitpid(grandchild, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 98;
  });
  EXPECT_EQ(code, 2);
}

TEST(Interrupt, AChildTrackedAfterTheSignalGetsItThen) {
  // A case forked just as the signal came must not run on unstopped.
  const int code = inChild([] {
    installInterruptHandlers();
    raise(SIGINT);
    const pid_t grandchild = fork();
    if (grandchild == 0) {
      signal(SIGINT, SIG_DFL);
      for (int k = 0; k < 1000; ++k) usleep(10000);
      _exit(0);
    }
    trackChild(grandchild);
    int status = 0;
    waitpid(grandchild, &status, 0);
    // Stopped by the SIGINT (the default action, or the handler it had not yet reset).
    return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? 1 : 0;
  });
  EXPECT_EQ(code, 0);
}

}  // namespace
}  // namespace quern::cli

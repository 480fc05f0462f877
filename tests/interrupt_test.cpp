// Tests of output/interrupt.h that need a process of their own: each trial
// forks a child that installs the handlers (a program's decision, so never
// in this test process), sets up what a run has at the moment of a signal,
// and is sent SIGTERM; the test then checks what outlives it.

#include "vic/output/interrupt.h"

#include <gtest/gtest.h>
#include <pthread.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "output_test_support.h"
#include "test_support.h"
#include "vic/output/output_set.h"

namespace vic::output {
namespace {

using vic::testing::Ended;
using vic::testing::TempDir;

// The PIDs, one a line, in `file`.
std::vector<pid_t> ReadPids(const std::string& file) {
  std::ifstream in(file);
  std::vector<pid_t> pids;
  for (long pid = 0; in >> pid;) pids.push_back(static_cast<pid_t>(pid));
  return pids;
}

// A signal while another thread is about to start a child (here: the
// handler stops the running child, and that thread at once starts the next
// while the handler still removes a staging folder of 2000 files): no child
// started for the run outlives it. Before the handler marked the process
// as ending, the second child was started behind its back and lived on, in
// every trial.
TEST(Interrupt, NoChildIsStartedBehindTheHandler) {
  TempDir dir("interrupt_spawn");
  const std::string pids = dir / "pids";
  constexpr int kTrials = 5;
  // Each child writes its PID and sleeps far longer than a trial takes.
  const std::vector<std::string> child_argv = {"sh", "-c",
                                               "echo $$ >> '" + pids + "'; exec sleep 20"};
  for (int trial = 0; trial < kTrials; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    std::remove(pids.c_str());
    const pid_t run = ::fork();
    if (run == 0) {
      InstallInterruptHandlers();
      try {
        OutputSet set({{dir / ("out" + std::to_string(trial) + "/file.txt")}}, false);
        for (int i = 0; i < 2000; ++i) {
          std::ofstream(set.StagingFolder() + "/f" + std::to_string(i)) << i;
        }
        std::thread spawner([&] {
          // The signal goes to the main thread, never to this one.
          sigset_t block;
          sigemptyset(&block);
          for (int s : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&block, s);
          ::pthread_sigmask(SIG_BLOCK, &block, nullptr);
          std::string output;
          for (;;) RunCapturingOutput(child_argv, &output);
        });
        for (;;) ::pause();
      } catch (...) {
      }
      ::_exit(3);
    }
    // Signal once the first child runs.
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (ReadPids(pids).empty() && std::chrono::steady_clock::now() < end) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ASSERT_FALSE(ReadPids(pids).empty()) << "the run never started its child";
    ::kill(run, SIGTERM);
    int status = 0;
    ::waitpid(run, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << "status " << status;
    // A child started at the last moment needs a moment to write its PID.
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    for (pid_t child : ReadPids(pids)) {
      bool ended = Ended(child);
      for (int i = 0; i < 100 && !ended; ++i) {  // the handler's SIGTERM takes effect
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        ended = Ended(child);
      }
      EXPECT_TRUE(ended) << "child " << child << " outlived the interrupted run";
      if (!ended) ::kill(child, SIGKILL);
    }
    EXPECT_EQ(dir.Files(), std::vector<std::string>{"pids"});
  }
}

}  // namespace
}  // namespace vic::output

// What every command leaves in its output folder (output/output_set.h
// through the `vic` binary): the folders of an output path are created, an
// unwritable or foreign destination is refused before the work, and a
// `vic design` killed with SIGKILL or SIGTERM at any moment leaves nothing
// or a complete set whose certificate matches its files.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "output_test_support.h"
#include "reduced_design_problem.h"
#include "test_support.h"
#include "vic/io/sha256.h"

namespace vic::output {
namespace {

namespace fs = std::filesystem;
using vic::testing::Ended;
using vic::testing::Leftovers;
using vic::testing::ReadText;
using vic::testing::RunVic;
using vic::testing::TempDir;
using vic::testing::WriteText;

TEST(OutputCli, EveryCommandCreatesTheFoldersOfItsOutputPath) {
  TempDir dir("ocli_folders");
  const std::string data = std::string(VIC_SOURCE_DIR) + "/data/";
  // simulate: a prefix ending in / is a folder with the default names.
  const std::string scenario = dir / "short.yaml";
  WriteText(scenario, "name: short\nleg: " + data + "paper_leg.yaml\ngait: " + data +
                          "paper_gait.yaml\nintegration: {duration_s: 0.02, dt_s: 1.0e-3}\n");
  auto r = RunVic("simulate " + scenario + " --no-plots --out " + (dir / "so2/"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "so2/short.csv"));
  EXPECT_FALSE(fs::exists(dir / "so2/.csv"));
  r = RunVic("simulate " + scenario + " --no-plots --out " + (dir / "deep/er/run"));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "deep/er/run.csv"));
  // verify --plot into a missing folder.
  r = RunVic("verify --plot " + (dir / "plots/margins.png"));
  EXPECT_NE(r.exit_code, 2) << r.err;
  EXPECT_TRUE(fs::exists(dir / "plots/margins.png"));
  EXPECT_TRUE(Leftovers(dir.str()).empty());
}

// A command's files in one folder are one set, whichever options name
// them: a report beside a run's CSV or beside a verify plot lands with it,
// in a new folder and in an empty one.
TEST(OutputCli, AReportBesideTheOtherOutputsLandsWithThem) {
  TempDir dir("ocli_beside");
  for (const std::string sub : {"new", "empty"}) {
    const std::string d = dir / sub;
    if (sub == "empty") fs::create_directory(d);
    auto r = RunVic("simulate --duration 0.02 --no-plots --out " + d + "/run --report " + d +
                    "/run.html");
    EXPECT_EQ(r.exit_code, 0) << sub << ": " << r.err;
    EXPECT_TRUE(fs::exists(d + "/run.csv")) << sub;
    EXPECT_TRUE(fs::exists(d + "/run.html")) << sub;
    r = RunVic("verify --quiet --plot " + d + "/v/margins.png --report " + d + "/v/verify.html");
    EXPECT_NE(r.exit_code, 2) << sub << ": " << r.err;
    EXPECT_TRUE(fs::exists(d + "/v/margins.png")) << sub;
    EXPECT_TRUE(fs::exists(d + "/v/verify.html")) << sub;
    EXPECT_TRUE(Leftovers(d).empty()) << sub;
  }
}

TEST(OutputCli, AnExportNeverLeavesAnEarlierCertificateBesideNewFiles) {
  TempDir dir("ocli_export_cert");
  const std::string schedule = std::string(VIC_SOURCE_DIR) + "/data/paper_schedule.yaml";
  const std::string export_cmd =
      "export " + schedule + " --rate 10 --allow-uncertified --out " + (dir / "robot/gains");
  // robot/ does not exist; the paper's schedule is not certified on the
  // default problem (exit 1), written anyway and marked so.
  auto r = RunVic(export_cmd + " --format csv --format certificate");
  ASSERT_EQ(r.exit_code, 1) << r.err;
  const std::string cert = ReadText(dir / "robot/gains_certificate.json");
  ASSERT_FALSE(cert.empty());
  // A header beside a certificate that does not list it: refused, nothing written...
  r = RunVic(export_cmd + " --format header");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("certificate"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "robot/gains.h"));
  EXPECT_EQ(ReadText(dir / "robot/gains_certificate.json"), cert);
  // ... and with --force the old certificate goes, and the user is told.
  r = RunVic(export_cmd + " --format header --force");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(fs::exists(dir / "robot/gains.h"));
  EXPECT_FALSE(fs::exists(dir / "robot/gains_certificate.json"));
  EXPECT_NE(r.out.find("removed " + (dir / "robot/gains_certificate.json")), std::string::npos)
      << r.out;
  EXPECT_TRUE(Leftovers(dir.str()).empty());
}

TEST(OutputCli, AnUnwritableDestinationFailsBeforeTheWork) {
  const auto start = std::chrono::steady_clock::now();
  const auto r = RunVic("design --out /proc --quiet");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("/proc"), std::string::npos) << r.err;
  EXPECT_LT(seconds, 5.0) << "the search ran before the destination was checked";
}

TEST(OutputCli, AnInputErrorLeavesNoOutputFolder) {
  TempDir dir("ocli_input_error");
  const std::string bad = dir / "bad.yaml";
  const std::string data = std::string(VIC_SOURCE_DIR) + "/data/";
  WriteText(bad, "name: bad\nleg: " + data + "paper_leg.yaml\ngait: " + data +
                     "paper_gait.yaml\nintegration: {duration_s: -1}\n");
  auto r = RunVic("simulate " + bad + " --out " + (dir / "new/run"));
  EXPECT_EQ(r.exit_code, 2);
  std::string problem = vic::testing::kReducedProblem;
  problem.replace(problem.find("eps: 1.0e-3"), 11, "eps: -1");
  WriteText(dir / "problem.yaml", problem);
  r = RunVic("design " + (dir / "problem.yaml") + " --quiet --out " + (dir / "newer/design"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(dir.Files(), (std::vector<std::string>{"bad.yaml", "problem.yaml"}));
}

// Is `out` absent, or the complete set of a design run whose certificate
// matches every file it lists (and is named by the ROS 2 parameter file)?
// (An empty folder is neither.)
::testing::AssertionResult NothingOrComplete(const std::string& out) {
  if (!fs::exists(out)) return ::testing::AssertionSuccess();
  const std::vector<std::string> expected = {
      "certificate.json", "constant_schedule.yaml", "gain_table.csv",  "gain_table.h", "report.txt",
      "ros2_params.yaml", "schedule.yaml",          "comparison.json", "report.html"};
  std::vector<std::string> present;
  for (const auto& e : fs::directory_iterator(out)) present.push_back(e.path().filename());
  if (present.empty()) return ::testing::AssertionFailure() << out << " is an empty folder";
  for (const std::string& f : expected) {
    if (!fs::exists(out + "/" + f)) return ::testing::AssertionFailure() << out << " lacks " << f;
  }
  const nlohmann::json cert = nlohmann::json::parse(ReadText(out + "/certificate.json"));
  int checked = 0;
  for (const auto& [key, entry] : cert.at("files").items()) {
    if (entry.at("file").is_null()) continue;
    const std::string file = out + "/" + entry.at("file").get<std::string>();
    if (io::Sha256Hex(ReadText(file)) != entry.at("sha256").get<std::string>()) {
      return ::testing::AssertionFailure() << file << " does not match certificate.json";
    }
    ++checked;
  }
  if (checked < 3) return ::testing::AssertionFailure() << "certificate lists " << checked;
  // The ROS 2 parameter file, which the certificate cannot list, names it.
  const std::string ros2 = ReadText(out + "/ros2_params.yaml");
  if (ros2.find("certificate_sha256: \"" + io::Sha256Hex(ReadText(out + "/certificate.json")) +
                "\"") == std::string::npos) {
    return ::testing::AssertionFailure() << "ros2_params.yaml does not name certificate.json";
  }
  return ::testing::AssertionSuccess();
}

// Starts `vic ARGS...` as a child with its output discarded (and PATH
// starting with `path_first`, when given). With `stdout_fd`, its standard
// output goes to a pipe whose reading end is returned there.
pid_t Spawn(const std::vector<std::string>& args, const std::string& path_first = "",
            int* stdout_fd = nullptr) {
  int fds[2] = {-1, -1};
  if (stdout_fd != nullptr && ::pipe(fds) != 0) return -1;
  const pid_t pid = ::fork();
  if (pid == 0) {
    // A runner started in the background or under nohup ignores SIGINT or
    // SIGHUP, and `vic` keeps an ignored signal ignored: undo that here.
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::signal(sig, SIG_DFL);
    if (!path_first.empty()) {
      const char* path = std::getenv("PATH");
      ::setenv("PATH", (path_first + ":" + (path ? path : "/usr/bin:/bin")).c_str(), 1);
    }
    std::vector<char*> argv;
    const std::string vic = std::string(VIC_BINARY_DIR) + "/vic";
    argv.push_back(const_cast<char*>(vic.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    if (stdout_fd != nullptr) {
      ::dup2(fds[1], STDOUT_FILENO);
      ::close(fds[0]);
      ::close(fds[1]);
    }
    ::execv(vic.c_str(), argv.data());
    ::_exit(127);
  }
  if (stdout_fd != nullptr) {
    ::close(fds[1]);
    *stdout_fd = fds[0];
  }
  return pid;
}

// The moments, as fractions of a whole run, at which the kill tests below
// signal a `vic design`: `all`, or the comma-separated fractions in the
// environment variable VIC_TEST_KILL_MOMENTS. scripts/sanitize.sh sets one
// moment near the commit: under AddressSanitizer each design of these tests
// costs a minute or more, and what the sanitizers add -- the signal handler,
// the next run's removal or completion of a dead run's staging -- runs at
// every moment. Empty if the variable holds anything but such fractions.
std::vector<double> KillMoments(const std::vector<double>& all) {
  const char* env = std::getenv("VIC_TEST_KILL_MOMENTS");
  if (env == nullptr) return all;
  std::vector<double> moments;
  for (const char* p = env; *p;) {
    char* end = nullptr;
    const double m = std::strtod(p, &end);
    if (end == p || !(m > 0.0 && m <= 2.0) || (*end != ',' && *end != '\0')) return {};
    moments.push_back(m);
    p = *end == ',' ? end + 1 : end;
  }
  return moments;
}

TEST(OutputCli, AKilledDesignLeavesNothingOrTheCompleteSet) {
  TempDir dir("ocli_kill");
  const std::string problem = dir / "problem.yaml";
  WriteText(problem, vic::testing::kReducedProblem);
  auto args = [&](const std::string& out, bool force) {
    std::vector<std::string> a = {"design", problem, "--out", out, "--quiet", "--no-plots"};
    if (force) a.push_back("--force");
    return a;
  };
  // How long a whole run takes here.
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t full = Spawn(args(dir / "full", false));
  int status = 0;
  ::waitpid(full, &status, 0);
  const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the reduced design failed";
  ASSERT_TRUE(NothingOrComplete(dir / "full"));

  // Kill fresh runs and reruns over a complete set at moments spread over a
  // run, the last ones near its end (where the files are staged and moved).
  const std::vector<double> moments = KillMoments({0.05, 0.3, 0.6, 0.85, 0.95, 0.99, 1.0, 1.02});
  ASSERT_FALSE(moments.empty()) << "VIC_TEST_KILL_MOMENTS: expected fractions in (0, 2] and commas";
  int n = 0;
  for (double m : moments) {
    for (bool rerun : {false, true}) {
      const std::string out = rerun ? dir / "full" : dir / ("fresh" + std::to_string(n++));
      const pid_t child = Spawn(args(out, rerun));
      std::this_thread::sleep_for(std::chrono::duration<double>(m * run_s));
      ::kill(child, SIGKILL);
      ::waitpid(child, &status, 0);
      EXPECT_TRUE(NothingOrComplete(out)) << "killed at " << m << " of a run";
      if (rerun) {
        EXPECT_TRUE(fs::exists(dir / "full/certificate.json"));
      }
    }
  }
  // The next run cleans up after every dead one beside and inside its folder.
  const pid_t next = Spawn(args(dir / "full", true));
  ::waitpid(next, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_TRUE(NothingOrComplete(dir / "full"));
  EXPECT_TRUE(Leftovers(dir / "full").empty());
  for (const auto& e : fs::directory_iterator(dir.str())) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".vic-staging."), std::string::npos) << name << " left beside the output";
  }
}

// No staging folder of any run left in `root` or below (nor temporaries).
::testing::AssertionResult NoStaging(const std::string& root) {
  const std::vector<std::string> left = Leftovers(root);
  if (left.empty()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << left.front() << " left behind";
}

// Waits for `file` to hold a PID (at most `seconds`); 0 if it never does.
pid_t WaitForPidFile(const std::string& file, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    std::ifstream in(file);
    long pid = 0;
    if (in >> pid && pid > 0) return static_cast<pid_t>(pid);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return 0;
}

// SIGINT, SIGTERM or SIGHUP while `vic simulate` waits for gnuplot (a
// stand-in that sleeps, so the moment is certain): the run ends as killed
// by that signal, its gnuplot is stopped, and neither its output folder nor
// a staging folder is left.
TEST(OutputCli, AnInterruptedRunStopsGnuplotAndLeavesNothing) {
  TempDir dir("ocli_signal");
  const std::string bin = dir / "bin";
  fs::create_directories(bin);
  const std::string pid_file = dir / "gnuplot.pid";
  WriteText(bin + "/gnuplot", "#!/bin/sh\necho $$ > '" + pid_file + "'\nexec sleep 60\n");
  fs::permissions(bin + "/gnuplot", fs::perms::owner_all);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    SCOPED_TRACE(::strsignal(sig));
    fs::remove(pid_file);
    const std::string out = dir / ("run" + std::to_string(sig));
    // The built-in paper scenario, 0.2 s of it.
    const pid_t vic = Spawn({"simulate", "--out", out + "/", "--duration", "0.2"}, bin);
    const pid_t gnuplot = WaitForPidFile(pid_file, 300.0);
    ASSERT_GT(gnuplot, 0) << "vic simulate never started gnuplot";
    EXPECT_FALSE(Ended(gnuplot));
    ::kill(vic, sig);
    int status = 0;
    ::waitpid(vic, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == sig)
        << "status " << status << ": not ended by the signal";
    bool ended = false;
    for (int i = 0; i < 500 && !ended; ++i) {
      ended = Ended(gnuplot);
      if (!ended) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_TRUE(ended) << "gnuplot (PID " << gnuplot << ") outlived the interrupted vic";
    if (!ended) ::kill(gnuplot, SIGKILL);
    EXPECT_FALSE(fs::exists(out)) << "the output folder of an interrupted run";
    EXPECT_TRUE(NoStaging(dir.str()));
  }
}

// Waits `seconds` for `child` to end by itself, then sends it `sig` and reaps
// it. Returns the seconds the child took if it ended before the signal was
// due, or a negative number if it was signalled.
double EndedOrSignalled(pid_t child, double seconds, int sig, int* status) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto due = t0 + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < due) {
    if (::waitpid(child, status, WNOHANG) == child) {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ::kill(child, sig);
  ::waitpid(child, status, 0);
  return -1.0;
}

// SIGTERM at moments spread over a `vic design` (with its plots: gnuplot
// runs near the end), fresh and over a complete set: the folder holds
// nothing or a complete, consistent set, and no staging is left at once,
// without a later run to clean up. The moments are fractions of a first
// whole run; a run that ends before its moment (the first one was slowed by
// a neighbouring test) shortens that estimate and is tried once more.
TEST(OutputCli, ASigtermedDesignLeavesNothingOrTheCompleteSetAndNoStaging) {
  TempDir dir("ocli_term");
  const std::string problem = dir / "problem.yaml";
  WriteText(problem, vic::testing::kReducedProblem);
  auto args = [&](const std::string& out, bool force) {
    std::vector<std::string> a = {"design", problem, "--out", out, "--quiet"};
    if (force) a.push_back("--force");
    return a;
  };
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t full = Spawn(args(dir / "full", false));
  int status = 0;
  ::waitpid(full, &status, 0);
  double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "the reduced design failed";
  ASSERT_TRUE(NothingOrComplete(dir / "full"));
  const std::vector<double> moments = KillMoments({0.1, 0.5, 0.9, 0.97});
  ASSERT_FALSE(moments.empty()) << "VIC_TEST_KILL_MOMENTS: expected fractions in (0, 2] and commas";
  int signalled = 0, n = 0;
  for (double m : moments) {
    for (bool rerun : {false, true}) {
      for (int attempt = 0; attempt < 2; ++attempt) {
        const std::string out = rerun ? dir / "full" : dir / ("fresh" + std::to_string(n++));
        const pid_t child = Spawn(args(out, rerun));
        const double ended_after = EndedOrSignalled(child, m * run_s, SIGTERM, &status);
        const bool by_signal = WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM;
        signalled += by_signal;
        EXPECT_TRUE(by_signal || (WIFEXITED(status) && WEXITSTATUS(status) == 0))
            << "status " << status << " at " << m << " of a run";
        EXPECT_TRUE(NothingOrComplete(out)) << "SIGTERM at " << m << " of a run";
        // A signal after the commit (while the run prints what it wrote and
        // ends) kills a run whose set is complete: NothingOrComplete, which
        // refuses an empty folder, is the whole promise.
        if (rerun) {
          EXPECT_TRUE(fs::exists(dir / "full/certificate.json"));
        }
        EXPECT_TRUE(NoStaging(dir.str())) << "SIGTERM at " << m << " of a run";
        if (ended_after < 0.0) break;
        run_s = std::min(run_s, ended_after);
      }
    }
  }
  // Half the runs: the last moments may fall after a run's end.
  EXPECT_GE(signalled, static_cast<int>(moments.size()))
      << "most runs should have been interrupted";
}

// An output path that is a device, a FIFO or a socket is refused, with or
// without --force, and survives as it was (as root a mknod'ed /dev/null
// twin too): no command replaces what is not a file of its own.
TEST(OutputCli, NoOutputReplacesADeviceAFifoOrASocket) {
  TempDir dir("ocli_special");
  std::vector<std::string> specials = {dir / "fifo.png"};
  ASSERT_EQ(::mkfifo(specials[0].c_str(), 0644), 0);
  if (::geteuid() == 0) {
    specials.push_back(dir / "null.png");
    ASSERT_EQ(::mknod(specials[1].c_str(), S_IFCHR | 0666, ::makedev(1, 3)), 0);
  }
  const int sock = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(sock, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  const std::string sock_path = dir / "sock.png";
  ASSERT_LT(sock_path.size(), sizeof addr.sun_path);
  std::strcpy(addr.sun_path, sock_path.c_str());
  ASSERT_EQ(::bind(sock, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  specials.push_back(sock_path);
  for (const std::string& p : specials) {
    struct stat before {};
    ASSERT_EQ(::lstat(p.c_str(), &before), 0);
    for (const std::string force : {"", " --force"}) {
      const auto r = RunVic("verify --plot " + p + force);
      EXPECT_EQ(r.exit_code, 2) << p << force << ": " << r.err;
      EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
      struct stat after {};
      ASSERT_EQ(::lstat(p.c_str(), &after), 0) << p;
      EXPECT_EQ(after.st_mode & S_IFMT, before.st_mode & S_IFMT) << p << force << " replaced";
      EXPECT_EQ(after.st_rdev, before.st_rdev) << p;
    }
  }
  // The same for a file of a set: simulate's CSV as a FIFO.
  ASSERT_EQ(::mkfifo((dir / "run.csv").c_str(), 0644), 0);
  const auto s = RunVic("simulate --no-plots --duration 0.01 --force --out " + (dir / "run"));
  EXPECT_EQ(s.exit_code, 2) << s.err;
  struct stat st {};
  ASSERT_EQ(::lstat((dir / "run.csv").c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  ::close(sock);
}

// A destination that cannot be written is found before the work: a
// dangling symbolic link, a symbolic link loop and (for a user who is not
// root: the run drops to `nobody` when the test runs as root) a read-only
// folder, each in well under the seconds a search takes.
TEST(OutputCli, ADestinationThatCannotBeWrittenIsFoundBeforeTheWork) {
  TempDir dir("ocli_unwritable");
  fs::permissions(dir.str(), fs::perms::all);  // nobody may enter it
  const std::string problem = dir / "problem.yaml";
  WriteText(problem, vic::testing::kReducedProblem);
  fs::create_symlink(dir / "nowhere", dir / "dangling");
  fs::create_symlink(dir / "loop", dir / "loop");
  fs::create_directories(dir / "readonly");
  fs::permissions(dir / "readonly", fs::perms::owner_read | fs::perms::owner_exec |
                                        fs::perms::group_read | fs::perms::group_exec |
                                        fs::perms::others_read | fs::perms::others_exec);
  const std::string as_user =
      ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "";
  for (const char* out : {"dangling", "loop", "readonly"}) {
    SCOPED_TRACE(out);
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = vic::testing::RunCommand(as_user + VIC_BINARY_DIR + "/vic design " + problem +
                                            " --quiet --no-plots --out " + (dir / out));
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(dir / out), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("nothing was written"), std::string::npos)
        << "after the search: " << r.err;
    EXPECT_LT(s, 2.0) << "the search ran before the destination was checked";
  }
  EXPECT_TRUE(fs::is_empty(dir / "readonly"));
}

// A set written with --force replaces the whole set it owns: a rerun with
// --no-plots leaves none of the earlier run's plots beside the new files
// (for simulate's prefix in a shared folder as for design's folder).
TEST(OutputCli, AForcedRerunWithoutPlotsRemovesTheEarlierPlots) {
  TempDir dir("ocli_noplots");
  WriteText(dir / "notes.txt", "mine");
  const std::string sim = "simulate --no-plots --duration 0.01 --out " + (dir / "run");
  ASSERT_EQ(RunVic(sim).exit_code, 0);
  for (const char* p :
       {"run_position.png", "run_error.png", "run_torque.png", "run_force.png", "run_lyapunov.png"})
    WriteText(dir / p, "an earlier plot");
  auto r = RunVic(sim + " --force");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(dir.Files(), (std::vector<std::string>{"notes.txt", "run.csv"}));

  const std::string problem = dir / "problem.yaml";
  WriteText(problem, vic::testing::kReducedProblem);
  const std::string design = "design " + problem + " --quiet --no-plots --out " + (dir / "set");
  ASSERT_EQ(RunVic(design).exit_code, 0);
  for (const char* p : {"schedule.png", "margins.png", "validation.png"})
    WriteText(dir / (std::string("set/") + p), "an earlier plot");
  r = RunVic(design + " --force");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* p : {"schedule.png", "margins.png", "validation.png"})
    EXPECT_FALSE(fs::exists(dir / (std::string("set/") + p))) << p << " left from the earlier set";
  EXPECT_TRUE(NothingOrComplete(dir / "set"));
}

// Two `vic export` runs onto one new folder at once, three times: one wins,
// its set complete and re-checkable (every file the certificate lists has
// its hash); the other fails (exit 2) without touching the winner's files.
TEST(OutputCli, TwoRunsOntoOneNewFolderLeaveTheWinnersSetComplete) {
  TempDir dir("ocli_race");
  const std::string schedule = std::string(VIC_SOURCE_DIR) + "/data/paper_schedule.yaml";
  for (int trial = 0; trial < 3; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const std::string out = dir / ("new" + std::to_string(trial));
    const std::vector<std::string> args = {
        "export", schedule, "--rate", "10", "--allow-uncertified", "--out", out + "/gains"};
    const pid_t a = Spawn(args), b = Spawn(args);
    int sa = 0, sb = 0;
    ::waitpid(a, &sa, 0);
    ::waitpid(b, &sb, 0);
    ASSERT_TRUE(WIFEXITED(sa) && WIFEXITED(sb));
    const std::vector<int> codes = {WEXITSTATUS(sa), WEXITSTATUS(sb)};
    // The paper's schedule is not certified on the default problem: exit 1.
    EXPECT_EQ(std::count(codes.begin(), codes.end(), 1), 1) << codes[0] << " " << codes[1];
    EXPECT_EQ(std::count(codes.begin(), codes.end(), 2), 1) << codes[0] << " " << codes[1];
    const std::string cert = out + "/gains_certificate.json";
    ASSERT_TRUE(fs::exists(cert)) << "the winner's certificate is gone";
    const nlohmann::json j = nlohmann::json::parse(ReadText(cert));
    int checked = 0;
    for (const auto& [key, entry] : j.at("files").items()) {
      if (entry.at("file").is_null()) continue;
      const std::string file = out + "/" + entry.at("file").get<std::string>();
      EXPECT_EQ(io::Sha256Hex(ReadText(file)), entry.at("sha256").get<std::string>()) << file;
      ++checked;
    }
    EXPECT_GE(checked, 3);
    EXPECT_TRUE(Leftovers(dir.str()).empty());
  }
}

// A SIGTERM that lands after the files are in place, while the run prints
// what it wrote and ends, kills a run whose set is complete: that is the
// promise (nothing or the complete set), never an empty folder.
TEST(OutputCli, ASigtermAfterTheCommitLeavesTheCompleteSet) {
  TempDir dir("ocli_term_late");
  const std::string problem = dir / "problem.yaml";
  WriteText(problem, vic::testing::kReducedProblem);
  const std::string out = dir / "set";
  int fd = -1;
  const pid_t child = Spawn({"design", problem, "--quiet", "--no-plots", "--out", out}, "", &fd);
  ASSERT_GT(child, 0);
  // Signal as soon as the first "wrote" line arrives.
  std::string seen;
  char buffer[256];
  for (ssize_t n;
       seen.find("wrote ") == std::string::npos && (n = ::read(fd, buffer, sizeof buffer)) > 0;) {
    seen.append(buffer, static_cast<std::size_t>(n));
  }
  ::kill(child, SIGTERM);
  ::close(fd);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_NE(seen.find("wrote "), std::string::npos) << "the design wrote nothing: " << seen;
  EXPECT_TRUE(fs::exists(out + "/certificate.json")) << "status " << status;
  std::cout << (WIFSIGNALED(status) ? "killed by signal " + std::to_string(WTERMSIG(status))
                                    : "exited " + std::to_string(WEXITSTATUS(status)))
            << " after the commit\n";
  EXPECT_TRUE(NothingOrComplete(out));
  EXPECT_TRUE(Leftovers(dir.str()).empty());
}

}  // namespace
}  // namespace vic::output

#!/usr/bin/env bash
# Builds the whole project (but the benchmarks) with AddressSanitizer +
# UndefinedBehaviorSanitizer and runs the test suite under them. Any
# report -- a memory error, a leak, undefined behaviour -- stops the
# offending process and fails its test: the `vic` runs of the command-line
# tests are instrumented too.
#
# The build is the one scripts/fuzz.sh uses (build-fuzz: clang, -O1 -g,
# assertions on, frame pointers kept, -fsanitize=address,undefined plus the
# fuzzer's coverage counters), so that CI compiles the instrumented project
# once for both; the counters cost the tests a little speed, nothing else.
#
# What CI's run (this script without --all) leaves out, and why: one whole
# design of the reduced test problem takes about 3 min here under these
# sanitizers, and a few tests run many of them.
#   - The 20 tests labelled whole_design (tests/test_labels.cmake: Design.*,
#     SearchScreening.*, Search.NeverLosesItsFeasibleStartAndEndsFeasible once per gradient
#     method, three DesignCli tests, among them the Pareto sweep, and
#     SweepParetoFronts.*): 1.5 to
#     13 min each, about 30 min together when there were 7 (measured under
#     load in the session before this script ran in CI). Their code still
#     runs instrumented: the SIGTERM test below runs `vic design` of the
#     reduced problem whole, with its plots, and the optimiser-adapter,
#     objective, gradient, certifier, acceptance and export tests run its
#     parts.
#   - The 3 tests labelled slow_instrumented: 2 to 6 s each in the release
#     build, 5 to 10 min each here. TrajectoryCertifier's knee-back and
#     worst-margin tests decide Assumption 3 for all t by interval
#     arithmetic, which these sanitizers slow about 200 times; the same
#     enclosures and tube checks run instrumented in InertiaEnclosure.* (the
#     knee-back legs among them) and the other TrajectoryCertifier tests.
#     VerifyCli's progress test verifies a 4000 s horizon to see progress
#     lines; its callback runs after each verdict of every instrumented
#     `vic verify` without --quiet, and prints in those that pass a second.
#   - OutputCli.AKilledDesignLeavesNothingOrTheCompleteSet (SIGKILL; 12 min
#     here even at one moment). A killed process runs nothing after the
#     signal that a sanitizer could check; the instrumented code it runs is
#     two whole designs (as the SIGTERM test does) and the next run's removal
#     or completion of dead runs' staging, which
#     OutputSet.RemovesTheStagingOfDeadRunsAndLeavesLiveOnesAlone and
#     OutputSet.TheNextRunFinishesACommitInterruptedBetweenItsRenames run
#     under the sanitizers.
#   - OutputCli.ASigtermedDesign... signals a run at one moment, 0.9 of a
#     run (VIC_TEST_KILL_MOMENTS), instead of at 4: each moment costs two
#     designs, and the signal handler, the removal of the staging folders
#     and the stopping of gnuplot run at every moment.
# All of them run in the release build's suite (scripts/test.sh).
# Measured in a whole .ci/run from a fresh clone on the 2-core machine
# while this session built beside it (2026-12-24): this script's 623 tests
# took 13.7 min (ctest -j2; no sanitizer report), the whole .ci/run 65.7
# min of wall time, 74 min of CPU (user + sys) in its own processes.
# Usage: scripts/sanitize.sh [--all] [extra ctest arguments, e.g. -R OutputSet]
#   --all: every test, the kill tests at every moment (never timed whole:
#   the left-out tests add far more than this run costs).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--all" ]; then
  shift
  subset=()
else
  subset=(-LE 'whole_design|slow_instrumented' -E '^OutputCli[.]AKilledDesignLeavesNothingOrTheCompleteSet$')
  export VIC_TEST_KILL_MOMENTS=0.9
fi
scripts/setup.sh
source scripts/instrumented-build.sh
cmake --build build-fuzz -j"$(nproc)"
ctest --test-dir build-fuzz --output-on-failure -j"$(nproc)" "${subset[@]}" "$@"

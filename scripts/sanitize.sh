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
#   - The 7 tests labelled whole_design (tests/test_labels.cmake: Design.*,
#     Search.NeverLosesItsFeasibleStartAndEndsFeasible and three DesignCli
#     tests, among them the Pareto sweep): 1.5 to 13 min each, about 30 min
#     together (measured under load in the session before this script ran
#     in CI). Their code still runs instrumented: the two kill tests below
#     run `vic design` of the reduced problem whole (with plots and
#     without), and the search, objective, gradient, certifier and export
#     tests run its parts.
#   - The kill tests of `vic design` (OutputCli.AKilledDesign... and
#     OutputCli.ASigtermedDesign...) signal a run at one moment, 0.9 of a
#     run (VIC_TEST_KILL_MOMENTS), instead of at 8 and 4 moments: each
#     moment costs two designs, and the signal handler, the removal of the
#     staging folders and the next run's clean-up run at every moment.
# Measured on the 2-core machine, shared with another session's builds
# (load average 4.7): the tests of this run took 17.6 min (ctest -j2), of
# which the two kill tests took 11 and 9 min side by side.
# Usage: scripts/sanitize.sh [--all] [extra ctest arguments, e.g. -R OutputSet]
#   --all: every test, the kill tests at every moment (hours on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${1:-}" = "--all" ]; then
  shift
  subset=()
else
  subset=(-LE whole_design)
  export VIC_TEST_KILL_MOMENTS=0.9
fi
scripts/setup.sh
source scripts/instrumented-build.sh
cmake --build build-fuzz -j"$(nproc)"
ctest --test-dir build-fuzz --output-on-failure -j"$(nproc)" "${subset[@]}" "$@"

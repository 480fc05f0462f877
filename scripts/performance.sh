#!/usr/bin/env bash
# Measures the hot paths (build/bench/vic_bench) and the main commands, and
# writes docs/performance.md: one current table of each, with the machine,
# the build and what each ratio compares.
#
#   scripts/performance.sh           measure and rewrite docs/performance.md
#   scripts/performance.sh --check   change nothing; fail (exit 1) if a benchmark
#                                    or a command the table names is gone or fails,
#                                    or if docs/performance.md does not have the
#                                    rows and columns this script writes
#
# Timings vary from run to run on a shared machine, so --check never
# compares them: it runs every benchmark once, briefly, and every command
# once, and compares the shape of the page. The ratios are the reliable
# part of a measurement: each is taken within one run of vic_bench.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)

source scripts/check-option.sh
parse_check_option performance 16 "$@"

build=${VIC_BUILD_DIR:-build}
page=docs/performance.md
if [ ! -x "$build/bench/vic_bench" ] || [ ! -x "$build/vic" ]; then
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  [ -f "$build/CMakeCache.txt" ] ||
    cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DVIC_BUILD_BENCH=ON "${launcher[@]}" >/dev/null
  cmake --build "$build" -j"$(nproc)" --target vic vic_bench >/dev/null
fi
for tool in jq /usr/bin/time; do
  command -v "$tool" >/dev/null || {
    echo "performance: $tool is missing (scripts/setup.sh installs it)" >&2
    exit 2
  }
done

# The benchmark table, one row per line: the benchmark's full name as
# vic_bench reports it | what it measures | the benchmark of an earlier row
# it is compared with (empty: none). The one list of what the page names.
benchmarks=(
  "BM_EvaluateDynamics|one dynamics evaluation (M, C thetad, G, foot, J, Jdot thetad)|"
  "BM_EvaluateDynamicsGeneralChain|the same on a general chain (the paper's leg, thigh joint and foot moved off its axes; axes x, y, y as in the URDFs of data/robots/)|BM_EvaluateDynamics"
  "BM_EvaluateDynamicsGeneralChainPrepared|the same on a prepared leg (its constant terms computed once), as a simulation step evaluates it|BM_EvaluateDynamicsGeneralChain"
  "BM_EvaluateDynamicsTiltedChainPrepared|the same, prepared, with the thigh joint's frame and the knee's axis tilted (every turn a full matrix)|BM_EvaluateDynamicsGeneralChainPrepared"
  "BM_CoriolisMatrixChristoffel|C(theta, thetad) from Christoffel symbols (Jets; not on the hot path)|BM_EvaluateDynamics"
  "BM_ClosedLoopStepOwnModel|one closed-loop RK4 step, the controller on its own model|BM_EvaluateDynamics"
  "BM_ClosedLoopStepSharedModel|one closed-loop RK4 step, the controller sharing the plant's evaluation|BM_ClosedLoopStepOwnModel"
  "BM_ClosedLoopStepGeneralChain|one closed-loop RK4 step on that general chain, the controller on its own model|BM_ClosedLoopStepOwnModel"
  "BM_ClosedLoopStepTiltedChain|the same on the tilted chain|BM_ClosedLoopStepOwnModel"
  "BM_SimulateOneSecond/0|one second of the paper's free scenario at 1e-4 s, metrics only|BM_ClosedLoopStepOwnModel"
  "BM_PreparedMarginPaperC2|one condition margin, the paper's C2|BM_EvaluateDynamics"
  "BM_PreparedMarginFullC4|one condition margin, a 5-harmonic full C4|BM_PreparedMarginPaperC2"
  "BM_CertifyPaperRederived|certify every rederived condition of the paper's schedule over a period|"
  "BM_DecidePaperRederived|decide the same set through the verify pipeline|BM_CertifyPaperRederived"
  "BM_ExactDecision/N:10/full:1/tight:1|exact decision of one condition, 10 harmonics, full matrices|BM_CertifyPaperRederived"
  "BM_CertifyFullRederived|certify the rederived set of a full 5-harmonic schedule over a period|BM_CertifyPaperRederived"
  "BM_TrajectoryProfilePaper|the gait's profile for the trajectory checks (IK, M_e and Mdot_e along the gait)|"
  "BM_TrajectoryChecksPaper|Assumption 3 and Theorem 1 sampled on that profile (the fast mode)|BM_TrajectoryProfilePaper"
  "BM_ExactMinimum/N:10/full:1|the exact minimum margin of that condition|BM_ExactDecision/N:10/full:1/tight:1"
  "BM_CertifyC2WithEnclosure/N:5|certify C2 of a full 5-harmonic schedule, its worst margin's enclosure refined to 1e-9 relative|"
  "BM_CertifyC2WithEnclosure/N:64|the same at 64 harmonics (the exact path's limit)|BM_CertifyC2WithEnclosure/N:5"
  "BM_CertifyTrajectoryPaper|Assumption 3 (lower side) and Theorem 1 for all t on the paper's desired motion (interval enclosures of M_e)|BM_TrajectoryChecksPaper"
  "BM_FitPaperTable|fit the smooth interpolant of the paper's 4001-row gain table|"
  "BM_DefaultObjective/1/1/real_time|one objective evaluation of the default problem (every scenario once, 1 thread)|"
  "BM_DefaultObjectiveGradient/1/0/real_time|its exact gradient, forward-mode Jets, 1 thread|BM_DefaultObjective/1/1/real_time"
  "BM_DefaultObjectiveGradient/1/1/real_time|its exact gradient, adjoint of the control loop, 1 thread|BM_DefaultObjective/1/1/real_time"
  "BM_DefaultObjectiveGradient/2/1/real_time|the adjoint gradient on 2 threads|BM_DefaultObjectiveGradient/1/1/real_time"
  "BM_CheapConstraints/0|the default problem's cheap constraints|"
  "BM_CheapConstraints/1|the same with their Jacobian (chain rule through the coefficients)|BM_CheapConstraints/0"
  "BM_CheapConstraintsForwardModeJacobian|their Jacobian by forward-mode Jets through the sample pass|BM_CheapConstraints/1"
  "BM_GroundScenarioOnDouble|one ground scenario run on double|"
  "BM_GroundScenarioOnJet<8>|the same run on Jet<8> (8 derivative lanes)|BM_GroundScenarioOnDouble"
)

# The command table: a label | the command line (`vic` is the build's), run
# from the repository with $T a fresh temporary folder. Each runs once with
# /usr/bin/time.
commands=(
  "one default design, seed 1, 2 threads|vic design --quiet --no-plots --out \$T/design"
  "verify the designed schedule|vic verify \$T/design/schedule.yaml"
  "verify it, every condition decided exactly|vic verify --exact \$T/design/schedule.yaml"
  "verify it, Assumption 3 and Theorem 1 sampled (the fast mode)|vic verify --sampled \$T/design/schedule.yaml"
  "simulate the Go1 leg on uneven ground (1.6 s)|vic simulate data/go1_ground.yaml --no-plots --out \$T/go1"
  "a Pareto sweep of 8 force limits|vic design --quiet --no-plots --pareto 8 --out \$T/pareto"
)

T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT

filter=$(printf '%s\n' "${benchmarks[@]}" | cut -d'|' -f1 | sed -e 's/[][<>/:.]/./g' -e 's/^/^/' -e 's/$/$/' | paste -sd'|')
min_time=0.5
$check && min_time=0.01
echo "performance: running vic_bench (${#benchmarks[@]} benchmarks)" >&2
"$build/bench/vic_bench" --benchmark_filter="$filter" --benchmark_min_time="$min_time" \
  --benchmark_format=json >"$T/bench.json" 2>"$T/bench.err" || {
  cat "$T/bench.err" >&2
  echo "performance: vic_bench failed" >&2
  exit 1
}

declare -a cpu_ns
for i in "${!benchmarks[@]}"; do
  name=${benchmarks[$i]%%|*}
  ns=$(jq -r --arg n "$name" '[.benchmarks[] | select(.name == $n and .run_type == "iteration")
        | (if .time_unit == "ns" then 1 elif .time_unit == "us" then 1e3
           elif .time_unit == "ms" then 1e6 else 1e9 end)
          * (if (.name | endswith("/real_time")) then .real_time else .cpu_time end)][0] // empty' "$T/bench.json")
  if [ -z "$ns" ]; then
    echo "performance: vic_bench reported no benchmark named '$name' (renamed or removed? update the list in $0)" >&2
    exit 1
  fi
  cpu_ns[$i]=$ns
done

human() { # nanoseconds -> a number with its unit, 3 significant digits
  awk -v t="$1" 'BEGIN {
    if (t < 1e3) printf "%.3g ns", t; else if (t < 1e6) printf "%.3g us", t / 1e3;
    else if (t < 1e9) printf "%.3g ms", t / 1e6; else printf "%.3g s", t / 1e9 }'
}

bench_table() {
  echo "| # | benchmark | what | time | ratio |"
  echo "|---|---|---|---|---|"
  for i in "${!benchmarks[@]}"; do
    IFS='|' read -r name what ref <<<"${benchmarks[$i]}"
    ratio=""
    if [ -n "$ref" ]; then
      r=""
      for j in $(seq 0 $((i - 1))); do [ "${benchmarks[$j]%%|*}" = "$ref" ] && r=$j; done
      if [ -z "$r" ]; then
        echo "performance: row '$name' is compared with '$ref', which is not an earlier row" >&2
        exit 1
      fi
      ratio=$(awk -v a="${cpu_ns[$i]}" -v b="${cpu_ns[$r]}" -v r="$((r + 1))" \
        'BEGIN { printf "%.3g x row %d", a / b, r }')
    fi
    echo "| $((i + 1)) | \`$name\` | $what | $(human "${cpu_ns[$i]}") | $ratio |"
  done
}

command_table() {
  echo "| command | wall time | CPU time | peak memory |"
  echo "|---|---|---|---|"
  for row in "${commands[@]}"; do
    label=${row%%|*}
    cmd=${row#*|}
    cmd="$build/${cmd//\$T/$T}"
    echo "performance: $label" >&2
    # shellcheck disable=SC2086 # the command line is split into words on purpose
    if ! /usr/bin/time -f '%e %U %S %M' -o "$T/time" $cmd >"$T/out" 2>"$T/err"; then
      cat "$T/err" >&2
      echo "performance: '$cmd' failed" >&2
      exit 1
    fi
    read -r wall user sys kb <"$T/time"
    cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN { printf "%.2f", u + s }')
    shown=${row#*|}
    shown=${shown//\$T/OUT}
    echo "| $label: \`$shown\` | $wall s | $cpu s | $((kb / 1024)) MB |"
  done
}

# The page's shape: every line but the numbers, which --check must not compare.
shape() {
  sed -E -e '/^\| [0-9]+ \|/ s/\| [^|]* \| [^|]* \|$/| T | R |/' \
    -e '/^\| [^|#-][^|]*: `/ s/\| [^|]* \| [^|]* \| [^|]* \|$/| W | C | M |/' \
    -e '/^Measured on /d' "$1"
}

{
  echo "# Performance"
  echo
  echo "What the hot paths and the main commands cost, measured by"
  echo "\`scripts/performance.sh\`, which rewrites this page (CI checks that every"
  echo "benchmark and command below still exists and runs, never the timings)."
  echo "Timings vary from run to run on a shared machine; the ratios, each taken"
  echo "within one run of \`build/bench/vic_bench\`, are the reliable part."
  echo
  echo "Measured on $(date -u +%Y-%m-%d): $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, load average $(cut -d' ' -f1 /proc/loadavg) at the start; $(git -C "$root" rev-parse --short HEAD) built as \`scripts/test.sh\` builds it (Release, \`-march=native\`)."
  echo
  echo "## Hot paths"
  echo
  echo "One run of \`vic_bench\` (one thread unless a row says otherwise): the CPU time"
  echo "per call, or the wall time for a benchmark whose name ends in \`/real_time\` (those"
  echo "that run threads). The ratio compares a row with the row it names, in the same run."
  echo
  bench_table
  echo
  echo "## Commands"
  echo
  echo "Each command once, from the repository, with \`/usr/bin/time\` (\`OUT\` is a"
  echo "fresh temporary folder; a design uses both cores)."
  echo
  command_table
} >"$T/page.md"

if $check; then
  if ! diff <(shape "$page") <(shape "$T/page.md") >"$T/diff"; then
    cat "$T/diff" >&2
    echo "performance: $page does not have the shape this script writes; run scripts/performance.sh" >&2
    exit 1
  fi
  echo "performance: every benchmark and command of $page runs, and the page has its shape" >&2
else
  cp "$T/page.md" "$page"
  echo "performance: wrote $page" >&2
fi

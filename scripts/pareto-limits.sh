#!/usr/bin/env bash
# Draws docs/images/design_pareto_limits.png: the designed schedule's Pareto
# front (swing tracking error against peak contact force, certified points)
# of the default problem and of three copies of it, each with one of the
# limits the design issue suspected lifted: actuators of 30 N m instead of
# 15, control at 1 kHz instead of 500 Hz, a stiffness box up to 80000 N/m
# instead of 20000 (more room for the conditions' rate limits on K). The
# switched schedule's front of the default problem is drawn too: it
# changes its gains instantly, with no rate limit at all.
#
#   scripts/pareto-limits.sh [OUT.png]    (default docs/images/design_pareto_limits.png)
#
# Four `vic design --pareto 8` runs (seed 1, two threads): several minutes.
# A measurement like the Speed figures, not a generated block: CI does not
# rerun it (docs/design.md quotes when it was drawn).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
out=${1:-docs/images/design_pareto_limits.png}
case "$out" in /*) ;; *) out="$root/$out" ;; esac

build=${VIC_BUILD_DIR:-build}
[ -f "$build/CMakeCache.txt" ] || cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$(nproc)" --target vic >/dev/null
case "$build" in /*) ;; *) build="$root/$build" ;; esac
command -v gnuplot >/dev/null || { echo "pareto-limits: gnuplot is not installed (scripts/setup.sh)" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
base=data/default_design.yaml
# Each variant changes exactly one field of the default problem; the sed
# must match, so a changed default file stops the script instead of
# silently drawing the default twice.
variant() {
  local name=$1 expr=$2
  sed "$expr" "$base" >"$work/$name.yaml"
  if cmp -s "$base" "$work/$name.yaml"; then
    echo "pareto-limits: the '$name' variant changed nothing in $base" >&2
    exit 1
  fi
}
cp "$base" "$work/default.yaml"
variant torque 's/^  torque_limit_Nm: \[15, 15, 15\]/  torque_limit_Nm: [30, 30, 30]/'
variant rate 's/^      rate_Hz: 500\b/      rate_Hz: 1000/'
variant stiffness 's/^  K_N_per_m: \[10, 20000\]/  K_N_per_m: [10, 80000]/'

for v in default torque rate stiffness; do
  echo "pareto-limits: $v" >&2
  "$build/vic" design "$work/$v.yaml" --pareto 8 --threads 2 --quiet --no-plots \
    --out "$work/out-$v" >/dev/null
  # Per family, the measured points in order of peak force: force
  # limit (N), certified, swing error (mm), peak contact force (N); the
  # designed family's certified ones only.
  csv="$work/out-$v/pareto.csv"
  awk -F, '!/^#/ && $2 == "designed" && $3 == 1 && $4 != "" { printf "%s %s %.6g %.6g\n", $1, $3, 1e3 * $4, $6 }' "$csv" | sort -g -k4 >"$work/$v.designed"
  awk -F, '!/^#/ && $2 == "switched" && $4 != "" { printf "%s %s %.6g %.6g\n", $1, $3, 1e3 * $4, $6 }' "$csv" | sort -g -k4 >"$work/$v.switched"
done

gnuplot <<EOF
set terminal pngcairo size 1000,620 enhanced font 'Sans,11'
set output '$out'
set title "{/:Bold Designed Pareto fronts with one limit lifted at a time}\nthe default problem (seed 1, --pareto 8) and three copies of it; certified points only"
set xlabel 'peak contact force |f|_{max} (N)'
set ylabel 'swing tracking error, RMS (mm)'
set grid
set key inside top right box opaque
set yrange [0:*]
plot '$work/default.designed' using 4:3 with linespoints pt 7 ps 1.3 lw 2 title 'default: 15 N m, 500 Hz, K <= 20000 N/m', \
     '$work/torque.designed' using 4:3 with linespoints pt 5 ps 1.1 title '30 N m actuators', \
     '$work/rate.designed' using 4:3 with linespoints pt 9 ps 1.3 title 'control at 1 kHz', \
     '$work/stiffness.designed' using 4:3 with linespoints pt 11 ps 1.3 title 'K up to 80000 N/m', \
     '$work/default.switched' using 4:3 with points pt 8 ps 1.6 lc rgb 'black' title 'switched, default (not certifiable)'
EOF
for v in default torque rate stiffness; do
  echo "== $v: designed, certified (force limit N, certified, swing error mm, peak force N)"
  cat "$work/$v.designed"
  echo "== $v: switched"
  cat "$work/$v.switched"
done
echo "pareto-limits: wrote $out" >&2

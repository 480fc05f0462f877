#!/usr/bin/env bash
# The main job: set up, build (Release) and run `vic` on the embedded default
# data. Extra arguments go to `vic`; with none it runs the default job.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target vic
if [ $# -eq 0 ]; then
  # The main job: design, certify, validate and export a schedule for the
  # default problem (data/default_design.yaml, built into vic) into
  # out/design/; re-running the demo replaces its own outputs.
  mkdir -p out
  exec build/vic design --out out/design --force
fi
exec build/vic "$@"

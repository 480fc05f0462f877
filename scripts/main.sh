#!/usr/bin/env bash
# The main job: set up, build (Release) and run `vic` on the embedded default
# data. Extra arguments go to `vic`; with none it runs the default job.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target vic
if [ $# -eq 0 ]; then
  # The paper's two simulations (Figs. 4-7 free, Figs. 8-11 with 0.3 N in
  # stance) into out/; re-running the demo replaces its own outputs.
  mkdir -p out
  build/vic simulate --paper free --out out/paper_free --force
  exec build/vic simulate --paper stance-force --out out/paper_stance_force --force
fi
exec build/vic "$@"

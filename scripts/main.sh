#!/usr/bin/env bash
# The main job: set up, build (Release) and run `vic` on the embedded default
# data. Extra arguments go to `vic`; with none it runs the default job.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target vic
if [ $# -eq 0 ]; then
  mkdir -p out
  exec build/vic simulate --out out/paper_free --force
fi
exec build/vic "$@"

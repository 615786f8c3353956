#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: installs what is missing, builds arena (Release) and plans the
# bundled example (examples/powerline.yaml: the authors' query in the real map map_test_3) into out/powerline.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
./build/arena plan examples/powerline.yaml --out out/powerline
echo "open out/powerline/report.html to see the front, the selection and the risks"

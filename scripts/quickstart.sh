#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: installs what is missing, builds arena (Release) and plans the
# bundled example (examples/powerline.yaml: the authors' query in the real map map_test_3) into out/powerline.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
./build/arena plan examples/powerline.yaml --out out/powerline
# `import arena` for Debian's python3: a path file in its site directory naming the build's module (build/python).
if [ -d build/python/arena ]; then
  site="$(/usr/bin/python3 -c 'import site; print(site.getsitepackages()[0])')"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  if $SUDO mkdir -p "$site" && echo "$PWD/build/python" | $SUDO tee "$site/arena-build.pth" >/dev/null; then
    echo "/usr/bin/python3 finds the module arena in $PWD/build/python ($site/arena-build.pth)"
  else
    echo "could not write $site/arena-build.pth: run Python with PYTHONPATH=$PWD/build/python" >&2
  fi
fi
echo "open out/powerline/report.html to see the front, the selection and the risks"

#!/usr/bin/env bash
# The sensitivity study (3 plans per simplex point) against the campaign's benchmarks.
B=/tmp/study9b/build/arena
cd /work/main
for s in "$@"; do
  R=/work/study9/results/$s; S=examples/$s/scenario.yaml; [ $s = powerline ] && S=examples/powerline.yaml
  /usr/bin/time -f "sensitivity %U user %S sys %e wall" -a -o $R/time.txt nice -n 10 $B study sensitivity $S --runs 3 --threads 1 --out $R/sensitivity --benchmarks $R/bench/runs.jsonl -q --resume
  echo "$(date -u +%H:%M:%S) $s sensitivity done" >> /work/study9/results/timeline.txt
done

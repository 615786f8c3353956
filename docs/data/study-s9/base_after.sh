#!/usr/bin/env bash
# For each scenario, once the campaign wrote "<scenario> done", the two sweeps with base (0.25, 0.5, 0.25).
B=/tmp/study9b/build/arena
cd /work/main
for s in "$@"; do
  until grep -q "$s done" /work/study9/results/timeline.txt; do sleep 10; done
  R=/work/study9/results/$s; S=examples/$s/scenario.yaml; [ $s = powerline ] && S=examples/powerline.yaml
  /usr/bin/time -f "risks-base %U user %S sys %e wall" -a -o $R/time.txt nice -n 10 $B study risks $S --runs 3 --threads 1 --base time=0.25,safety=0.5,energy=0.25 --out $R/risks-base --benchmarks $R/bench/runs.jsonl -q --resume
  /usr/bin/time -f "risks-shared-base %U user %S sys %e wall" -a -o $R/time.txt nice -n 10 $B study risks $S --runs 132 --shared-fronts --threads 1 --base time=0.25,safety=0.5,energy=0.25 --out $R/risks-shared-base --benchmarks $R/bench/runs.jsonl -q --resume
  echo "$(date -u +%H:%M:%S) $s base done" >> /work/study9/results/timeline.txt
done

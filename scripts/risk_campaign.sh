#!/usr/bin/env bash
# Benchmarks, both kinds of risk sweep and the sensitivity study for each named scenario: the campaign of
# docs/RESULTS.md ("The paper's studies"). One scenario after the other, one run at a time (--threads 1), each
# study under /usr/bin/time (appended to OUT/<scenario>/time.txt) and resumable (--resume).
#
#   scripts/risk_campaign.sh ARENA OUT SCENARIO...     e.g. scripts/risk_campaign.sh build/arena results powerline env4
#
# SELECTION (optional): --selection of the sweeps and the sensitivity study, arena or paper (RESULTS.md's campaign:
# paper); without it, the scenario's `selection`.
# SCENARIO is powerline or envN (examples/powerline.yaml, examples/envN/scenario.yaml). Per scenario:
#   benchmark/        the paper's benchmark budget (δ_rope 2 m, 2500 x 200), R = RUNS (default 10) per criterion
#   benchmark-d5/     time and energy at δ_rope 5 m (same 2500 x 200), R = D5_RUNS (default 3)
#   bench/            the two merged: the benchmark set every analysis below uses
#   risks/            independent plans, PLANS_PER_LEVEL (default 3) per level of each risk (44 levels)
#   risks-shared/     SHARED_FRONTS (default 44 x PLANS_PER_LEVEL, the same number of plans) fronts, each voted
#                     at all 44 levels (--shared-fronts)
#   risks-base/, risks-shared-base/   the same two sweeps (the same plans) voted with the base coefficients
#                     BASE (default time=0.25,safety=0.5,energy=0.25) instead of the scenario's
#   sensitivity/      the sensitivity study, 3 plans per simplex point (66 points)
set -euo pipefail
[ $# -ge 3 ] || { sed -n 2,19p "$0" >&2; exit 2; }
B=$1; OUT=$2; shift 2
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
RUNS=${RUNS:-10}; D5_RUNS=${D5_RUNS:-3}; PLANS_PER_LEVEL=${PLANS_PER_LEVEL:-3}
SHARED_FRONTS=${SHARED_FRONTS:-$((44 * PLANS_PER_LEVEL))}
BASE=${BASE:-time=0.25,safety=0.5,energy=0.25}
SEL=(); [ -z "${SELECTION:-}" ] || SEL=(--selection "$SELECTION")
timed() { /usr/bin/time -f "$1 %U user %S sys %e wall" -a -o "$R/time.txt" nice -n 10 "${@:2}"; }
for name in "$@"; do
  if [ "$name" = powerline ]; then S=$ROOT/examples/powerline.yaml; else S=$ROOT/examples/$name/scenario.yaml; fi
  R=$OUT/$name
  mkdir -p "$R"
  echo "$(date -u +%H:%M:%S) $name start" >> "$OUT/timeline.txt"
  timed benchmark "$B" study benchmark "$S" --runs "$RUNS" --threads 1 --out "$R/benchmark" --resume -q
  timed benchmark-d5 "$B" study benchmark "$S" --runs "$D5_RUNS" --threads 1 --node-spacing 5 \
    --objectives time,energy --out "$R/benchmark-d5" --resume -q
  cat "$R/benchmark/runs.jsonl" "$R/benchmark-d5/runs.jsonl" > "$R/bench-input.jsonl"
  "$B" study merge "$R/bench-input.jsonl" --out "$R/bench" > /dev/null
  timed risks "$B" study risks "$S" --runs "$PLANS_PER_LEVEL" --threads 1 --out "$R/risks" \
    --benchmarks "$R/bench/runs.jsonl" --resume -q "${SEL[@]}"
  timed risks-shared "$B" study risks "$S" --runs "$SHARED_FRONTS" --shared-fronts --threads 1 \
    --out "$R/risks-shared" --benchmarks "$R/bench/runs.jsonl" --resume -q "${SEL[@]}"
  timed risks-base "$B" study risks "$S" --runs "$PLANS_PER_LEVEL" --threads 1 --base "$BASE" \
    --out "$R/risks-base" --benchmarks "$R/bench/runs.jsonl" --resume -q "${SEL[@]}"
  timed risks-shared-base "$B" study risks "$S" --runs "$SHARED_FRONTS" --shared-fronts --threads 1 --base "$BASE" \
    --out "$R/risks-shared-base" --benchmarks "$R/bench/runs.jsonl" --resume -q "${SEL[@]}"
  timed sensitivity "$B" study sensitivity "$S" --runs 3 --threads 1 --out "$R/sensitivity" \
    --benchmarks "$R/bench/runs.jsonl" --resume -q "${SEL[@]}"
  echo "$(date -u +%H:%M:%S) $name done" >> "$OUT/timeline.txt"
done

#!/bin/bash
# Example: the paper's 1000-run benchmarks (R = 1000 per objective, 3000 runs) and the sensitivity study of one
# scenario spread over a Slurm job array, then merged. Each array task runs shard i of n of the same study;
# run seeds derive from the study seed and each run's key only, so the union of the shards is the same set of
# runs as one unsharded study, whatever n, and `arena study merge` gives the same files in any shard order.
#
#   sbatch --array=0-99 scripts/slurm_study.sh examples/env1/scenario.yaml results/env1
#   # when the array is done (or as a dependent job: sbatch --dependency=afterok:<jobid> ...):
#   arena study merge results/env1/benchmark/runs-shard-*.jsonl --out results/env1/benchmark
#   arena study merge results/env1/sensitivity/runs-shard-*.jsonl --out results/env1/sensitivity \
#       --benchmarks results/env1/benchmark/runs.jsonl
#
# A shard that was cut short can be rerun with --resume: it keeps the runs already in its file.
#SBATCH --job-name=arena-study
#SBATCH --cpus-per-task=8
#SBATCH --time=04:00:00
#SBATCH --output=arena-study-%A_%a.log
set -euo pipefail

SCENARIO=${1:?usage: sbatch --array=0-N scripts/slurm_study.sh SCENARIO.yaml OUT_DIR}
OUT=${2:?usage: sbatch --array=0-N scripts/slurm_study.sh SCENARIO.yaml OUT_DIR}
ARENA=${ARENA:-arena}
SHARD="${SLURM_ARRAY_TASK_ID:-0}/${SLURM_ARRAY_TASK_COUNT:-1}"
THREADS=${SLURM_CPUS_PER_TASK:-1}

# Single-objective benchmarks at the paper's budget (δ_rope 2 m, N_gen 2500, N_pop 200), R = 1000.
"$ARENA" study benchmark "$SCENARIO" --runs 1000 --shard "$SHARD" --threads "$THREADS" --out "$OUT/benchmark" --resume -q
# Sensitivity of the vote: 66 coefficient sets × 3 plans at the paper's default budget.
"$ARENA" study sensitivity "$SCENARIO" --runs 3 --shard "$SHARD" --threads "$THREADS" --out "$OUT/sensitivity" --resume -q
# Risk sweeps: 4 risks × 11 levels.
"$ARENA" study risks "$SCENARIO" --runs 1 --shard "$SHARD" --threads "$THREADS" --out "$OUT/risks" --resume -q

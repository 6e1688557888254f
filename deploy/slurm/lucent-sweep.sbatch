#!/usr/bin/env bash
# A look-dev sweep as a Slurm job array: each task renders its share of the manifest
# (lucent reads SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT: line i
# goes to the task (i mod N), so N tasks cover every line once) and writes
# OUT/lucent-report-<task>-of-<N>.jsonl listing what it wrote and what failed.
#   sbatch --array=0-7 deploy/slurm/lucent-sweep.sbatch SWEEP.jsonl OUT [lucent render flags...]
# The bake cache is shared by every task (LUCENT_CACHE_DIR on a shared filesystem): an entry is
# written to a temporary name and renamed, and checked by its hash when read, so tasks baking
# the same model at once are safe, and a second run of the sweep bakes nothing.
#
# One task is one process with one lavapipe device: it renders on every core it is given
# (LP_NUM_THREADS follows the allocation) and prepares the next scenes beside the current one.
#SBATCH --job-name=lucent-sweep
#SBATCH --cpus-per-task=2
#SBATCH --mem=2G
#SBATCH --time=01:00:00
#SBATCH --output=lucent-sweep-%A_%a.log
set -euo pipefail
manifest=${1:?usage: sbatch --array=0-(N-1) lucent-sweep.sbatch SWEEP.jsonl OUT [flags]}
out=${2:?the output directory}
shift 2
export LUCENT_CACHE_DIR=${LUCENT_CACHE_DIR:-$(dirname "$manifest")/.lucent-cache}
export LP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-2}
# LUCENT is the command that runs lucent, split into words: a path, or
# "apptainer exec lucent.sif lucent" (deploy/container/lucent.def).
read -ra lucent <<<"${LUCENT:-lucent}"
exec "${lucent[@]}" render --manifest "$manifest" --out-dir "$out" -q "$@"

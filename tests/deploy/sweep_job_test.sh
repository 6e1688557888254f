#!/usr/bin/env bash
# The sweep's Kubernetes files run as written (docs/deploy.md):
# - deploy/k8s/sweep-job.yaml is deploy/k8s/sweep-job.sh's output for 8 shards, so the shard
#   count has one source; another count is written in every place and validates against the
#   Kubernetes API's schema;
# - the example manifest of sweep-data.yaml renders from the volume's layout (the manifest at
#   /data/sweep.jsonl, the models below /data), as each task of the Job runs it.
#   tests/deploy/sweep_job_test.sh SOURCE_DIR LUCENT_BINARY ASSETS_DIR NODE   (NODE_PATH: build/tools/node_modules)
set -euo pipefail
source_dir=$1 lucent=$2 assets=$3 node=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "sweep_job_test: $*" >&2; exit 1; }

diff -u "$source_dir/deploy/k8s/sweep-job.yaml" <("$source_dir/deploy/k8s/sweep-job.sh" 8) ||
  fail "sweep-job.yaml is not sweep-job.sh 8's output: regenerate it"

mkdir "$work/k8s"
"$source_dir/deploy/k8s/sweep-job.sh" 3 registry.example.org/lucent:1.0 >"$work/k8s/sweep-job.yaml"
for line in 'completions: 3' 'parallelism: 3' '"$(JOB_COMPLETION_INDEX)/3"' 'image: registry.example.org/lucent:1.0'; do
  grep -qF -- "$line" "$work/k8s/sweep-job.yaml" || fail "3 shards: no '$line'"
done
if grep -nw 8 "$work/k8s/sweep-job.yaml"; then fail "3 shards: an 8 is left"; fi
"$node" "$source_dir/tests/deploy/validate_k8s.mjs" "$work/k8s"
if "$source_dir/deploy/k8s/sweep-job.sh" 0 >/dev/null 2>&1; then fail "0 shards was accepted"; fi

mkdir -p "$work/data/models"
cp "$assets/StanfordBunny-5k/bunny.glb" "$work/data/models/bunny.glb"
"$node" -e '
  const { parseAllDocuments } = require("yaml");
  const docs = parseAllDocuments(require("fs").readFileSync(process.argv[1], "utf8")).map((d) => d.toJS());
  process.stdout.write(docs.find((d) => d.kind === "ConfigMap" && d.metadata.name === "lucent-sweep").data["sweep.jsonl"]);
' "$source_dir/deploy/k8s/sweep-data.yaml" >"$work/data/sweep.jsonl"
(cd "$work" && "$lucent" render --manifest data/sweep.jsonl --out-dir data/images --shard 0/1 --width 64 --height 64 -q)
for image in bunny-skin.png bunny-marble.png; do [[ -s $work/data/images/$image ]] || fail "the example sweep wrote no $image"; done
echo "sweep_job_test: the Job generates and validates, and the example sweep renders"

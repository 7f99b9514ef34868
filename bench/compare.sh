#!/usr/bin/env bash
# The same benchmarks at several commits, one after the other per benchmark (rev A, rev B, ...),
# so that a noisy machine's drift hits every commit alike; a refactor proves it changed no
# figure by running this before landing (issue 11).
#
#     bash bench/compare.sh OUT REV_A REV_B [REV...]
#
# Each commit is exported with `git archive` into OUT/tree-REV and run from there with its own
# sources (PYTHONPATH), its own learned cases and caches. Per commit and benchmark, OUT holds
# NAME.REV.txt (what it printed) and NAME.REV.err; OUT/log says when each ended. The first pass
# of the loop bench per commit is a warm-up (a fresh tree compiles perception's kernels once).
# Set BENCH_ROUNDS (default 5) for the latency bench, LOOP_ROUNDS (default 2) for the loop's.
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: bash bench/compare.sh OUT REV_A REV_B [REV...]" >&2
  exit 2
fi
repo="$(cd "$(dirname "$0")/.." && pwd)"
out="$(mkdir -p "$1" && cd "$1" && pwd)"
shift
PY="$(bash "$repo/scripts/python.sh")"
trees=()
for rev in "$@"; do
  sha="$(git -C "$repo" rev-parse --short "$rev^{commit}")"
  tree="$out/tree-$sha"
  if [ ! -d "$tree" ]; then
    mkdir -p "$tree"
    git -C "$repo" archive "$sha" | tar -x -C "$tree"
  fi
  trees+=("$tree")
done

run() {  # TREE NAME COMMAND...
  local tree=$1 name=$2 sha
  shift 2
  sha="${tree##*/tree-}"
  if (cd "$tree" && PYTHONPATH="$tree/src" SORTBOT_LEARNED_DIR="$out/learned-$sha" \
      SORTBOT_CACHE="$out/cache-$sha" "$@") >"$out/$name.$sha.txt" 2>"$out/$name.$sha.err"; then
    echo "$(date -u +%T) $name $sha ok" >>"$out/log"
  else
    echo "$(date -u +%T) $name $sha failed (see $name.$sha.err)" >>"$out/log"
  fi
}

rounds="${BENCH_ROUNDS:-5}"
loop="${LOOP_ROUNDS:-2}"
for t in "${trees[@]}"; do run "$t" warm "$PY" bench/loop_bench.py --lang en --rounds 1; done
for lang in en zh; do
  for t in "${trees[@]}"; do
    run "$t" "table2-$lang" "$PY" -m sortbot eval "data/eval/$lang.jsonl" --mechanism all --quiet
  done
  for t in "${trees[@]}"; do
    run "$t" "latency-$lang" "$PY" bench/reasoning_latency.py --lang "$lang" --rounds "$rounds"
  done
  for t in "${trees[@]}"; do
    run "$t" "loop-$lang" "$PY" bench/loop_bench.py --lang "$lang" --rounds "$loop"
  done
done
for lang in en zh; do
  first="${trees[0]##*/tree-}"
  for t in "${trees[@]:1}"; do
    sha="${t##*/tree-}"
    if cmp -s "$out/table2-$lang.$first.txt" "$out/table2-$lang.$sha.txt"; then
      echo "Table II ($lang): $sha prints the same table as $first"
    else
      echo "Table II ($lang): $sha differs from $first:"
      diff "$out/table2-$lang.$first.txt" "$out/table2-$lang.$sha.txt" || true
    fi
  done
done
echo "every figure: $out/*.txt"

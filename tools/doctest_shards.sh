#!/usr/bin/env bash
# Runs a doctest binary's cases in N processes at once, from the repo root (as ctest runs them):
#   tools/doctest_shards.sh BINARY N [EXCLUDED_CASES]
# EXCLUDED_CASES is doctest's -tce list (comma-separated wildcards). The cases are shuffled with
# a fixed seed before they are split, so the slow ones spread over the processes and a rerun
# splits them the same way. A shard's output is shown when it fails; the exit code is 1 then.
set -uo pipefail
cd "$(dirname "$0")/.."
binary=$1 shards=$2 excluded=${3:-}
filter=()
[[ -n $excluded ]] && filter=("-tce=$excluded")
total=$("$binary" --count "${filter[@]}" | sed -n 's/.*filters: //p')
[[ $total =~ ^[0-9]+$ ]] || { echo "doctest_shards: cannot count the cases of $binary" >&2; exit 1; }
per=$(((total + shards - 1) / shards))
logs=$(mktemp -d)
trap 'rm -rf "$logs"' EXIT
pids=()
for ((s = 0; s < shards; s++)); do
  "$binary" "${filter[@]}" --order-by=rand --rand-seed=1 --first=$((s * per + 1)) --last=$(((s + 1) * per)) \
    >"$logs/$s" 2>&1 &
  pids+=($!)
done
status=0
for ((s = 0; s < shards; s++)); do
  if ! wait "${pids[$s]}"; then
    status=1
    cat "$logs/$s"
  fi
  grep -h '^\[doctest\] test cases:' "$logs/$s" | sed "s/^/shard $((s + 1)) of $shards: /"
done
exit $status

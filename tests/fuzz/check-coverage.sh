#!/usr/bin/env bash
# Fails when a fuzz target has lost its instrumentation or its stored corpus has lost coverage:
# the binary must hold at least the floor's number of coverage counters (core compiled with
# -fsanitize=fuzzer-no-link), and one pass over the stored corpus (-runs=0) must reach at least the
# floor's edges. Floors live in coverage-floors.txt, set from an instrumented run.
# Usage: check-coverage.sh BINARY CORPUS_DIR FLOORS_FILE NAME
set -euo pipefail
bin=$1 corpus=$2 floors=$3 name=$4
read -r counters_min cov_min < <(awk -v n="$name" '$1 == n { print $2, $3 }' "$floors") || true
if [ -z "${counters_min:-}" ]; then
  echo "check-coverage: $name has no line in $floors (name counters edges)" >&2
  exit 1
fi
out=$("$bin" -runs=0 -rss_limit_mb=4096 -max_len=262144 -timeout=30 "$corpus" 2>&1) || {
  echo "$out" | tail -30 >&2
  echo "check-coverage: $name failed on its stored corpus $corpus" >&2
  exit 1
}
counters=$(sed -n 's/.*Loaded [0-9]* modules *(\([0-9]*\) inline 8-bit counters).*/\1/p' <<<"$out" | head -1)
cov=$(sed -n 's/.*INITED cov: \([0-9]*\).*/\1/p' <<<"$out" | tail -1)
files=$(find "$corpus" -type f | wc -l)
echo "check-coverage: $name: $counters counters (floor $counters_min), $cov edges from $files stored inputs (floor $cov_min)"
if [ -z "$counters" ] || [ -z "$cov" ]; then
  echo "check-coverage: could not read libFuzzer's counters or coverage for $name" >&2
  echo "$out" | tail -20 >&2
  exit 1
fi
[ "$counters" -ge "$counters_min" ] || { echo "check-coverage: $name: $counters counters < $counters_min: is core still built with -fsanitize=fuzzer-no-link?" >&2; exit 1; }
[ "$cov" -ge "$cov_min" ] || { echo "check-coverage: $name: stored corpus reaches $cov edges < $cov_min" >&2; exit 1; }

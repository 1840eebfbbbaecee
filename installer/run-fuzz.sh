#!/usr/bin/env bash
# A fuzz campaign longer than CI's 20 s per target. Builds preset "fuzz" (core instrumented for
# coverage, ASan + UBSan), runs each target (all, or those named) for MINUTES on its stored corpus,
# the real seed files and what earlier campaigns found, then merges everything (-merge=1, inputs
# cut to 16 KiB heads) into a minimised stored corpus, tests/fuzz/corpus/<target>.tar.gz, to commit
# (a reproducible archive: sorted names, no times or owners).
# Crashes, leaks and timeouts stay in build/fuzz/findings/<target>/ and make the script fail;
# each one fixed belongs in tests/fuzz/regressions/<target>/.
# Prints per target: edges and features reached, executions, seconds, stored inputs, archive bytes.
# Usage: installer/run-fuzz.sh MINUTES [TARGET...]      e.g. installer/run-fuzz.sh 10 fuzz_e57
set -euo pipefail
cd "$(dirname "$0")/.."
minutes=${1:?usage: installer/run-fuzz.sh MINUTES [TARGET...]}
shift
seconds=$(awk -v m="$minutes" 'BEGIN { s = int(m * 60); print (s < 1 ? 1 : s) }')
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for src in tests/fuzz/fuzz_*.cpp; do targets+=("$(basename "$src" .cpp)"); done
fi
root=$PWD
failed=()
printf '%-18s %8s %8s %10s %6s %7s %9s %s\n' target edges features execs secs inputs archive findings
for t in "${targets[@]}"; do
  bin=$root/build/fuzz/bin/$t
  [ -x "$bin" ] || { echo "run-fuzz: no binary $bin" >&2; exit 1; }
  archive=$root/tests/fuzz/corpus/$t.tar.gz
  stored=$root/build/fuzz/tests/fuzz/stored/$t
  seeds=$root/build/fuzz/tests/fuzz/corpus/$t
  work=$root/build/fuzz/campaign/$t
  findings=$root/build/fuzz/findings/$t
  log=$root/build/fuzz/campaign/$t.log
  mkdir -p "$stored" "$seeds" "$work" "$findings"
  dict=()
  [ -f "tests/fuzz/dict/$t.dict" ] && dict=(-dict="$root/tests/fuzz/dict/$t.dict")
  start=$(date +%s)
  status=0
  "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -max_len=262144 -print_final_stats=1 \
    -artifact_prefix="$findings/" "${dict[@]}" "$work" "$stored" "$seeds" >"$log" 2>&1 || status=$?
  secs=$(( $(date +%s) - start ))
  merged=$(mktemp -d)
  "$bin" -merge=1 -max_len=16384 -timeout=10 -rss_limit_mb=4096 "$merged" "$stored" "$work" "$seeds" \
    >"$log.merge" 2>&1 || { echo "run-fuzz: $t: merge failed (see $log.merge)" >&2; status=1; }
  if [ -n "$(ls -A "$merged")" ]; then
    rm -rf "$stored" && mkdir -p "$stored" && cp "$merged"/* "$stored"/
    tar --sort=name --mtime=@0 --owner=0 --group=0 --numeric-owner -C "$stored" -cf - . | gzip -n -9 >"$archive.tmp"
    mv "$archive.tmp" "$archive"
  fi
  rm -rf "$merged"
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  cov=$("$bin" -runs=0 -max_len=262144 -rss_limit_mb=4096 "$stored" 2>&1 | sed -n 's/.*INITED cov: \([0-9]*\) ft: \([0-9]*\).*/\1 \2/p' | tail -1)
  found=$(ls -A "$findings" | wc -l)
  printf '%-18s %8s %8s %10s %6s %7s %9s %s\n' "$t" "${cov% *}" "${cov#* }" "${execs:-?}" "$secs" \
    "$(ls -A "$stored" | wc -l)" "$(stat -c %s "$archive" 2>/dev/null || echo 0)" "$found"
  if [ "$status" -ne 0 ] || [ "$found" -ne 0 ]; then failed+=("$t"); fi
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "run-fuzz: findings or failures in: ${failed[*]} (logs in build/fuzz/campaign, inputs in build/fuzz/findings)" >&2
  exit 1
fi

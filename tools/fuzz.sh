#!/usr/bin/env bash
# fuzzes the net layer with libFuzzer: tools/fuzz.sh [SECONDS per fuzzer, default 60]
#
# configures build-fuzz/ with clang and -DKSOBI_BUILD_FUZZ=ON (benchmarks and MPI off),
# builds only the fuzz targets, then runs each one for SECONDS with address + undefined
# sanitizers. The corpus grows in build-fuzz/corpus/<fuzzer>/ (seeded from fuzz/seeds/);
# a crashing input is written to build-fuzz/artifacts/ and the script exits nonzero.
# Reproduce a finding with: build-fuzz/fuzz/<fuzzer> build-fuzz/artifacts/<file>
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

seconds=${1:-60}
[[ $seconds =~ ^[0-9]+$ ]] || { echo "usage: tools/fuzz.sh [SECONDS]" >&2; exit 2; }
build=build-fuzz
fuzzers=(sexp_fuzz messages_fuzz)

command -v clang++ >/dev/null || { echo "fuzz: clang++ not found" >&2; exit 2; }
generator=()
if [[ ! -f $build/CMakeCache.txt ]] && command -v ninja >/dev/null; then generator=(-G Ninja); fi
# (the test suites stay configured, but only the fuzz targets are built)
mkdir -p "$build"
CC=clang CXX=clang++ cmake -S . -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DKSOBI_BUILD_FUZZ=ON -DKSOBI_BUILD_TESTS=ON -DKSOBI_BUILD_BENCH=OFF -DKSOBI_WITH_MPI=OFF \
  >"$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
cmake --build "$build" --target "${fuzzers[@]}" -j"${FUZZ_JOBS:-2}"

mkdir -p "$build/artifacts"
status=0
for f in "${fuzzers[@]}"; do
  corpus="$build/corpus/$f"
  mkdir -p "$corpus"
  cp -n fuzz/seeds/* "$corpus/" 2>/dev/null || true
  echo "== $f: ${seconds}s"
  if ! "$build/fuzz/$f" "$corpus" -dict=fuzz/protocol.dict -max_total_time="$seconds" \
      -max_len=8192 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$build/artifacts/$f-" 2>"$build/$f.log"; then
    echo "fuzz: $f FAILED (log: $build/$f.log, inputs: $build/artifacts/)" >&2
    tail -40 "$build/$f.log" >&2
    status=1
  else
    grep -E "stat::number_of_executed_units|stat::new_units_added|cov: " "$build/$f.log" | tail -3
  fi
done
exit $status

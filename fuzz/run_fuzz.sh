#!/bin/bash
# Builds the libFuzzer harnesses (clang, -fsanitize=fuzzer,address,undefined) and runs each for
# a bounded time: fuzz/run_fuzz.sh SECONDS [HARNESS...] (default 60 s each; harnesses
# inversion, scene). Needs clang-14 and libclang-rt-14-dev (Debian). Corpora grow in
# build-fuzz/corpus-NAME (seeded from fuzz/seeds/NAME); findings go to build-fuzz/artifacts/.
# Exit status 1 when a harness found a crash (the artifact path and its reproduction command
# are printed).
set -euo pipefail
seconds="${1:-60}"
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -eq 0 ] && harnesses=(inversion scene)
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$root/build-fuzz"
mkdir -p "$build/artifacts"
cxx="${CXX_FUZZ:-clang++}"
# -DNDEBUG as in the Release build: toml++ 3.3's debug assertion in parse_key() fires on a
# table header such as "[@x]" that its release build reports as a syntax error (docs/stability.md).
flags=(-std=c++20 -O1 -g -DNDEBUG -fno-omit-frame-pointer -fsanitize=fuzzer,address,undefined
       -fno-sanitize-recover=undefined -I"$root/pbe/include" -isystem /usr/include/eigen3)

build_harness() {
  local name="$1"
  local out="$build/fuzz_$name"
  local sources=("$root/fuzz/fuzz_$name.cpp" "$root"/pbe/src/*.cpp)
  local extra=()
  if [ "$name" = scene ]; then
    sources+=("$root/cases/runner/src/scene.cpp" "$root/cases/runner/src/scene_reader.cpp")
    # toml++ header-only, so that the parser itself is instrumented too.
    extra=(-I"$root/cases/runner/include" -DTOML_HEADER_ONLY=1 -DPOLYSEG_SOURCE_DIR="\"$root\"")
  fi
  local newest
  newest=$(ls -t "${sources[@]}" "$0" | head -1)
  if [ ! -x "$out" ] || [ "$newest" -nt "$out" ]; then
    echo "building $out"
    "$cxx" "${flags[@]}" "${extra[@]}" -I"$root/pbe/src" "${sources[@]}" -o "$out"
  fi
}

status=0
for name in "${harnesses[@]}"; do
  build_harness "$name"
  corpus="$build/corpus-$name"
  mkdir -p "$corpus"
  [ -d "$root/fuzz/seeds/$name" ] && cp -n "$root/fuzz/seeds/$name"/* "$corpus"/ 2>/dev/null || true
  echo "fuzzing $name for $seconds s"
  if ! "$build/fuzz_$name" "$corpus" -max_total_time="$seconds" -print_final_stats=1 \
      -artifact_prefix="$build/artifacts/$name-" -max_len=4096 2> "$build/fuzz_$name.log"; then
    status=1
    echo "FOUND: see $build/fuzz_$name.log; reproduce with $build/fuzz_$name $build/artifacts/$name-*"
  fi
  grep -E "stat::number_of_executed_units|stat::new_units_added|cov:" "$build/fuzz_$name.log" | tail -3
done
exit $status

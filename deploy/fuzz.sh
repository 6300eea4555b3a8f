#!/bin/bash
# Builds the libFuzzer targets (tests/fuzz/fuzz_*.cpp) with clang into build-fuzz/ under
# ASan + UBSan and runs each for SECONDS (default 60) from its seed corpus in tests/fuzz/<name>/.
# New interesting inputs go to build-fuzz/corpus/<name>/ (the seeds stay as they are); a crash
# leaves build-fuzz/crash-<name>-* and makes the script exit non-zero: copy that file into
# tests/fuzz/<name>/ (the fuzz_corpus_<name> test then replays it) and fix the bug.
# Fuzz dependencies are kept out of deploy/bootstrap.sh: clang is installed here when missing.
# With HATCHLIGHT_FUZZ_RUNS=N each target instead runs exactly N inputs from a fixed seed:
# deterministic, for CI (a time limit would make CI's verdict depend on the machine's speed).
# `model` runs only when named: it fuzzes Debian's assimp 5.2 in-process, which crashes, hangs or
# leaks within a few hundred inputs (the kiosk imports in a child process for that reason:
# render/scene/model_import_child.h). What it finds in our own pre-checks goes into
# tests/fuzz/model/, replayed by fuzz_corpus_model; run it by hand: deploy/fuzz.sh 600 model.
# usage: deploy/fuzz.sh [SECONDS] [TARGET ...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-60}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(protocol scene hid_descriptor hid_recording gpio_trace timeline
  mapping room_payload osc_message)

"$root/deploy/bootstrap.sh"
fuzzer_lib=$(ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a 2>/dev/null | head -n1 || true)
if ! command -v clang++ >/dev/null || [ -z "$fuzzer_lib" ]; then
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd=sudo
  $sudo_cmd apt-get update -q
  $sudo_cmd env DEBIAN_FRONTEND=noninteractive apt-get install -y -q clang libclang-rt-dev
fi

build="$root/build-fuzz"
sanitize="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S "$root" -B "$build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHATCHLIGHT_FUZZ=ON \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
  -DCMAKE_C_FLAGS="$sanitize" -DCMAKE_CXX_FLAGS="$sanitize" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
cmake --build "$build" -j"$(nproc)" --target "${targets[@]/#/fuzz_}"

# One target per core at a time: each fuzzer is single-threaded.
fuzz_one() {
  local name=$1 budget
  mkdir -p "$build/corpus/$name"
  if [ -n "${HATCHLIGHT_FUZZ_RUNS:-}" ]; then
    budget=(-runs="$HATCHLIGHT_FUZZ_RUNS" -seed=1)
  else
    budget=(-max_total_time="$seconds")
  fi
  if (cd "$build" && ./tests/fuzz/"fuzz_$name" "${budget[@]}" -max_len=4096 \
        -rss_limit_mb=2048 -artifact_prefix="$build/crash-$name-" -print_final_stats=1 \
        "$build/corpus/$name" "$root/tests/fuzz/$name" 2>"$build/fuzz_$name.log"); then
    echo "== fuzz_$name ${budget[*]}: passed"
  else
    echo "== fuzz_$name ${budget[*]}: FAILED"
    tail -n 40 "$build/fuzz_$name.log"
  fi
  grep -E '^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)' "$build/fuzz_$name.log" \
    | tr "\n" " " || true
  echo
}

jobs_max=$(nproc)
for name in "${targets[@]}"; do
  while (( $(jobs -rp | wc -l) >= jobs_max )); do wait -n || true; done
  fuzz_one "$name" > "$build/fuzz_$name.summary" &
done
wait
status=0
for name in "${targets[@]}"; do
  cat "$build/fuzz_$name.summary"
  grep -q ': passed$' "$build/fuzz_$name.summary" || status=1
done
exit $status

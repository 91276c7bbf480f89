#!/usr/bin/env bash
# Builds cglib's fuzz targets with clang 14 under AddressSanitizer, UndefinedBehaviorSanitizer
# and libFuzzer in a build folder of their own (cglib itself instrumented too), then runs
# each target for SECONDS seconds, starting from the seed corpus made from assets/.
#
#   instructors/fuzz/run.sh [SECONDS] [TARGET...]     TARGET: image, pfm, gltf (default: all three)
#
# Exits non-zero if any target finds a crash, a sanitizer report, a leak or a timeout; the
# input that caused it lands in BUILD/findings/TARGET/. Environment: CGLIB_FUZZ_BUILD_DIR
# (default build/fuzz), CXX (default clang++-14).
set -euo pipefail

seconds=${1:-60}
[ $# -gt 0 ] && shift
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(image pfm gltf)

root=$(cd "$(dirname "$0")/../.." && pwd)
build=${CGLIB_FUZZ_BUILD_DIR:-$root/build/fuzz}
cxx=${CXX:-clang++-14}
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$cxx" \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
      -DCGLIB_BUILD_FUZZERS=ON -DCGLIB_BUILD_VIEWER=OFF -DCGLIB_BUILD_TESTS=OFF \
      -DCGLIB_BUILD_BENCHMARKS=OFF -DCGLIB_INSTALL=OFF > "$build.configure.log" ||
    { cat "$build.configure.log"; exit 1; }
build_targets=(fuzz_seeds)
for t in "${targets[@]}"; do build_targets+=("fuzz_$t"); done
cmake --build "$build" --parallel 2 --target "${build_targets[@]}"

failed=()
summary=()
for t in "${targets[@]}"; do
    corpus="$build/corpus/$t"     # grows from run to run
    findings="$build/findings/$t"
    mkdir -p "$corpus" "$findings"
    log="$findings/fuzz.log"
    echo "== fuzz_$t for $seconds s"
    # Sanitizer reports go to files: the image reader silences stderr while OpenImageIO runs.
    rm -f "$findings"/sanitizer.*
    status=0
    ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:log_path=$findings/sanitizer" \
    UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$findings/sanitizer" \
        "$build/instructors/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=3072 \
        -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" "$build/instructors/fuzz/seeds/$t" > "$log" 2>&1 ||
        status=$?
    done_line=$(grep -E '^#[0-9]+.*(DONE|pulse|NEW|REDUCE)' "$log" | tail -n 1 || true)
    rate=$(grep -E '^stat::average_exec_per_sec' "$log" | awk '{print $2}' || true)
    summary+=("fuzz_$t: ${done_line:-no progress line} | exec/s ${rate:-?} | exit $status")
    if [ "$status" -ne 0 ]; then
        failed+=("$t")
        tail -n 40 "$log"
        for report in "$findings"/sanitizer.*; do [ -e "$report" ] && cat "$report"; done
    fi
done

printf '%s\n' "${summary[@]}"
if [ ${#failed[@]} -gt 0 ]; then
    echo "fuzzing found problems in: ${failed[*]} (inputs in $build/findings/)"
    exit 1
fi
echo "fuzzing found nothing"

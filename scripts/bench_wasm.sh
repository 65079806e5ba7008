#!/usr/bin/env bash
# Passive-stride benchmark in wasm32 (Node, via wasm-bindgen-test-runner) and,
# with the same loop, natively; prints the median µs per stride of each and
# the ratio wasm/native as machine-readable lines:
#   wasm_passive_stride_us=<µs>
#   native_passive_stride_us=<µs>
#   wasm_native_ratio=<ratio>
#   and the same for one PoWER iteration (wasm_power_iteration_ms, ...; the PF
#   policy's as wasm_pf_power_iteration_ms, ...)
# The benchmark is tests/wasm_bench.rs (`#[ignore]`d, so normal test runs skip it).
#
# Usage: scripts/bench_wasm.sh [--wasm-only]
#
# Note: wasm-bindgen-test-runner 0.2.130 accepts `--ignored` but then still
# skips the ignored tests, so both runs use `--include-ignored` plus a filter.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."
export PATH="$HOME/.cargo/bin:$PATH"

native=1
case "${1:-}" in
    --wasm-only) native=0 ;;
    "") ;;
    *) echo "usage: $0 [--wasm-only]" >&2; exit 2 ;;
esac

test_args=(-- --include-ignored --nocapture bench_passive_stride)
power_args=(-- --include-ignored --nocapture bench_power_iteration)
log=$(mktemp)
trap 'rm -f "$log"' EXIT

# Runs a cargo test command, shows its benchmark output, and prints the value of KEY=.
run() {
    local key=$1; shift
    if ! "$@" >"$log" 2>&1; then
        cat "$log" >&2
        echo "bench_wasm.sh: '$*' failed" >&2
        exit 1
    fi
    grep -E '^(wasm|native): ' "$log" >&2 || true
    local value
    value=$(sed -n "s/^${key}=\([0-9.eE+-]*\).*/\1/p" "$log" | tail -n 1)
    if [[ -z "$value" ]]; then
        cat "$log" >&2
        echo "bench_wasm.sh: no ${key}= line in the output" >&2
        exit 1
    fi
    echo "$value"
}

# The value of KEY= in the last run's output.
logged() {
    sed -n "s/^${1}=\([0-9.eE+-]*\).*/\1/p" "$log" | tail -n 1
}

echo "building and running the wasm32 benchmark (release, Node)..." >&2
wasm_us=$(run wasm_passive_stride_us \
    cargo test --release --target wasm32-unknown-unknown --no-default-features --test wasm_bench "${test_args[@]}")
echo "wasm_passive_stride_us=$wasm_us"
wasm_ms=$(run wasm_power_iteration_ms \
    cargo test --release --target wasm32-unknown-unknown --no-default-features --test wasm_bench "${power_args[@]}")
echo "wasm_power_iteration_ms=$wasm_ms"
echo "wasm_pf_power_iteration_ms=$(logged wasm_pf_power_iteration_ms)"

if [[ $native -eq 1 ]]; then
    echo "building and running the native benchmark (release)..." >&2
    native_us=$(run native_passive_stride_us \
        cargo test --release --no-default-features --test wasm_bench "${test_args[@]}")
    echo "native_passive_stride_us=$native_us"
    awk -v w="$wasm_us" -v n="$native_us" 'BEGIN { printf "wasm_native_ratio=%.3f\n", w / n }'
    native_ms=$(run native_power_iteration_ms \
        cargo test --release --no-default-features --test wasm_bench "${power_args[@]}")
    echo "native_power_iteration_ms=$native_ms"
    echo "native_pf_power_iteration_ms=$(logged native_pf_power_iteration_ms)"
    awk -v w="$wasm_ms" -v n="$native_ms" 'BEGIN { printf "wasm_native_power_ratio=%.3f\n", w / n }'
fi

#!/usr/bin/env bash
# The page's own work per frame while a web worker learns, on fresh browsers
# (tests/e2e/bench_page.cjs): builds the app with `trunk build --release` into
# target/bench_page/dist unless --no-build and it is there, serves it, and
# prints a line a run and a JSON summary line (first and later 120-frame
# windows' work_ms_p95: median, max, how many over 4 and 8 ms). --own-core
# gives the page's main thread a core of its own (Linux); --refit reads the
# frames of a fit after a slope change instead of learning. With --import it
# runs tests/e2e/bench_import.cjs instead: the import of a 2000-centre policy
# file (ms to its note, frames spanned, longest frame work, longest status poll).
#
#   scripts/bench_page.sh [--no-build] [--runs N] [--windows W] [--cpu-slowdown R] [--own-core] [--refit]
#   scripts/bench_page.sh [--no-build] --import [--runs N]
#
# Run it on an idle machine: anything else running shows in the figures.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
# shellcheck source=scripts/lib/ensure_tools.sh
source scripts/lib/ensure_tools.sh
# shellcheck source=scripts/lib/serve_dir.sh
source scripts/lib/serve_dir.sh

build=1
if [ "${1:-}" = "--no-build" ]; then
    build=0
    shift
fi
bench=bench_page
case "${1:-}" in
    -h | --help)
        sed -n '2,15p' "${BASH_SOURCE[0]}"
        exit 0
        ;;
    --import)
        bench=bench_import
        shift
        ;;
esac
ensure_web_tools
ensure_chromium

out="$LCL_ROOT/target/bench_page"
mkdir -p "$out"
if [ "$build" = 1 ] || ! ls "$out"/dist/*_bg.wasm >/dev/null 2>&1; then
    lcl_log "trunk build --release (output in target/bench_page/dist)"
    trunk build --release --dist "$out/dist"
fi
lcl_serve_dir "$out/dist" "$out/server.log"
node "tests/e2e/$bench.cjs" "http://127.0.0.1:$LCL_PORT/" "$@"

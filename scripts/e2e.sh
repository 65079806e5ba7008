#!/usr/bin/env bash
# End-to-end browser test: builds the app with `trunk build --release` into
# target/e2e/dist, serves it on 127.0.0.1 (a free port, python3 http.server),
# and runs tests/e2e/app_e2e.cjs (Node + playwright-core + Debian Chromium).
# Screenshots of every panel and the measured figures (e2e.json) go to
# target/e2e/shots. Installs missing tools first (scripts/lib/ensure_tools.sh).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
# shellcheck source=scripts/lib/ensure_tools.sh
source scripts/lib/ensure_tools.sh
# shellcheck source=scripts/lib/serve_dir.sh
source scripts/lib/serve_dir.sh
ensure_web_tools
ensure_chromium

out="$LCL_ROOT/target/e2e"
mkdir -p "$out"
lcl_log "trunk build --release (output in target/e2e/dist)"
# npm's wasm-opt (binaryen compiled for Node) once crashed with SIGSEGV on an
# input it then optimized fine; one retry keeps such a crash from failing CI.
if ! trunk build --release --dist "$out/dist"; then
    lcl_log "trunk build failed; retrying once"
    trunk build --release --dist "$out/dist"
fi

lcl_serve_dir "$out/dist" "$out/server.log"
port=$LCL_PORT

gz=$(gzip -9 -c "$out"/dist/*_bg.wasm | wc -c)
raw=$(cat "$out"/dist/*_bg.wasm | wc -c)
lcl_log "wasm size: $raw bytes raw, $gz bytes gzip -9"
rm -rf "$out/shots"
# Every part runs, and the step fails if any part failed.
status=0
for part in app_e2e lessons_e2e robust_e2e offline_e2e zoom_e2e a11y_e2e a11y_lessons_e2e a11y_theme_e2e; do
    lcl_log "e2e: $part"
    if ! node "tests/e2e/$part.cjs" "http://127.0.0.1:$port/" "$out/shots"; then
        lcl_log "e2e: $part FAILED"
        status=1
    fi
done
exit "$status"

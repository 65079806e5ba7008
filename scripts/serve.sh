#!/usr/bin/env bash
# Sets up the tools (only what is missing) and serves the browser app at
# http://127.0.0.1:8080 .
#
#   scripts/serve.sh            # trunk serve --release (rebuilds on file changes)
#   scripts/serve.sh --static   # trunk build --release, then serve dist/ with python3
#
# First run on a fresh machine: about 15 minutes (cargo install of trunk and
# wasm-bindgen-cli), then 3-4 minutes for a cold release build.
set -euo pipefail

# shellcheck source=lib/ensure_tools.sh
source "$(dirname "${BASH_SOURCE[0]}")/lib/ensure_tools.sh"

mode="${1:-serve}"
case "$mode" in
    serve | --static) ;;
    -h | --help)
        sed -n '2,8p' "${BASH_SOURCE[0]}"
        exit 0
        ;;
    *)
        echo "usage: $0 [--static]" >&2
        exit 2
        ;;
esac

ensure_web_tools
cd "$LCL_ROOT"

if [ "$mode" = "--static" ]; then
    lcl_log "building the app: trunk build --release (output in dist/)"
    trunk build --release
    lcl_log "serving dist/ at http://127.0.0.1:8080 (Ctrl-C stops)"
    exec python3 -m http.server --directory dist --bind 127.0.0.1 8080
else
    lcl_log "building and serving the app at http://127.0.0.1:8080 (Ctrl-C stops)"
    exec trunk serve --release
fi

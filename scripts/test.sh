#!/usr/bin/env bash
# Sets up what the tests need (skipping what is already there) and runs every test:
# formatting, clippy (native and wasm32), the native test suite, the core's
# golden determinism test compiled to wasm32 and run in Node, the headless
# browser tests (wasm32 in Chromium), and the end-to-end test of the built app.
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck source=scripts/lib/ensure_tools.sh
source scripts/lib/ensure_tools.sh

step() { printf '\n==> %s\n' "$*"; }

step "tools"
ensure_test_tools

step "cargo fmt --check"
cargo fmt --all -- --check

step "clippy (native, all targets)"
cargo clippy --all-targets -- -D warnings

step "clippy (wasm32: core and app)"
cargo clippy --target wasm32-unknown-unknown --lib -- -D warnings

step "core builds and tests without the app (cargo test --no-default-features)"
cargo test --no-default-features

step "golden determinism on wasm32 (Node)"
cargo test --target wasm32-unknown-unknown --no-default-features --test golden

step "browser tools (trunk, wasm-opt, playwright-core, chromium)"
ensure_web_tools
ensure_chromium

step "headless browser tests (wasm32 in Chromium): golden hashes, app start and learning"
CHROMEDRIVER=/usr/bin/chromedriver WASM_BINDGEN_TEST_TIMEOUT=600 \
    cargo test --release --target wasm32-unknown-unknown --test browser

step "end-to-end test (trunk build --release, Playwright + Chromium; screenshots in target/e2e/shots)"
bash scripts/e2e.sh

step "all tests passed"

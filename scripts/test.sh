#!/usr/bin/env bash
# Sets up what the tests need (skipping what is already there) and runs every test:
# formatting, clippy (native and wasm32), the native test suite, and the core's
# golden determinism test compiled to wasm32 and run in Node.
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

step "all tests passed"

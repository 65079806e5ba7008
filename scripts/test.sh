#!/usr/bin/env bash
# Sets up what the tests need (skipping what is already there) and runs every test:
# formatting, clippy (native and wasm32), the native test suite, the examples,
# the headless browser tests (wasm-pack: wasm32 in Chromium, with the core's
# golden determinism hashes), and the end-to-end
# test of the built app. Each step's time is printed after it.
set -euo pipefail
cd "$(dirname "$0")/.."
# shellcheck source=scripts/lib/ensure_tools.sh
source scripts/lib/ensure_tools.sh

step_name=""
step_start=$SECONDS
# Ends the current step (printing its time) and starts the next.
step() {
    if [ -n "$step_name" ]; then
        printf '    (%s: %d s)\n' "$step_name" $((SECONDS - step_start))
    fi
    step_name="$*"
    step_start=$SECONDS
    printf '\n==> %s\n' "$*"
}

# The examples of the core's API (examples/NAME.rs), run in the test profile:
# `cargo test` has just built them and the library there.
EXAMPLES=(passive_gait fit_and_walk learn)

step "tools"
ensure_test_tools

step "cargo fmt --check"
cargo fmt --all -- --check

step "clippy (native, all targets)"
cargo clippy --all-targets -- -D warnings

step "clippy (wasm32, all targets: core, app and the browser tests)"
cargo clippy --target wasm32-unknown-unknown --all-targets -- -D warnings

step "core builds and tests without the app (cargo test --no-default-features)"
cargo test --no-default-features

step "the app natively: its logic and its UI through egui_kittest (tests/app/, one harness), and its unit tests"
cargo test --test app
cargo test --lib app::

step "examples (${EXAMPLES[*]})"
for example in "${EXAMPLES[@]}"; do
    if [ -f "examples/$example.rs" ]; then
        lcl_log "cargo run --profile test --no-default-features --example $example"
        cargo run --quiet --profile test --no-default-features --example "$example"
    else
        lcl_log "note: examples/$example.rs is not in this tree; skipped"
    fi
done

step "browser tools (wasm-pack, trunk, wasm-opt, playwright-core, chromium)"
ensure_wasm_pack
ensure_web_tools
ensure_chromium

# wasm-pack builds every tests/*.rs for wasm32 before it runs one (the
# native-only files are empty there, see their #![cfg]). The profile
# "wasm-test" (defined here: release without LTO, 16 codegen units) keeps that
# build short, and its optimised code keeps the app's learning test quick; as
# its own profile it has its own target directory, so it and trunk's release
# build (the next step) do not rebuild each other's crate. The golden hashes
# do not depend on the profile. The browser binary includes tests/golden.rs,
# so the golden hashes are checked on wasm32 here, against the native pins.
step "headless browser tests (wasm-pack, wasm32 in Chromium): golden hashes, app start and learning"
CARGO_PROFILE_WASM_TEST_INHERITS=release CARGO_PROFILE_WASM_TEST_LTO=false \
    CARGO_PROFILE_WASM_TEST_CODEGEN_UNITS=16 WASM_BINDGEN_TEST_TIMEOUT=600 \
    wasm-pack test --headless --chrome --chromedriver /usr/bin/chromedriver --mode no-install \
    -- --profile wasm-test --test browser

step "end-to-end test (trunk build --release, Playwright + Chromium; screenshots in target/e2e/shots)"
bash scripts/e2e.sh

step "all tests passed"
printf '    (total: %d s)\n' "$SECONDS"

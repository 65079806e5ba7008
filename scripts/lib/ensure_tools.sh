# shellcheck shell=bash
# Installs the tools the tests and the browser app need, each only when it is
# missing or at the wrong version. Shared by scripts/test.sh and scripts/serve.sh.
# Source it, then call the functions:
#
#   source scripts/lib/ensure_tools.sh
#   ensure_test_tools       # rustfmt, clippy, wasm32 target, wasm-bindgen(-test-runner), node
#   ensure_web_tools        # wasm32 target, trunk, wasm-bindgen, wasm-opt; sets PATH
#   ensure_chromium         # Debian chromium + chromium-driver (browser tests)
#   ensure_wasm_pack        # wasm-pack (runs the headless browser tests)
#
# Versions are pinned to what works together offline; see shared TOOLCHAIN notes.
# Works on a fresh Debian 12 with rustup, cargo, node and npm installed.

LCL_TRUNK_VERSION="0.21.14"
LCL_WASM_BINDGEN_VERSION="0.2.130"   # must equal wasm-bindgen in Cargo.lock
LCL_BINARYEN_VERSION="132"           # npm binaryen@132.0.0; never Debian's binaryen 108
LCL_WASM_PACK_VERSION="0.15.1"

# The project root (two levels above this file).
LCL_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"

lcl_log() {
    printf '==> %s\n' "$*" >&2
}

# Runs a command as root: directly when we are root, else with sudo.
lcl_as_root() {
    if [ "$(id -u)" -eq 0 ]; then
        "$@"
    else
        sudo "$@"
    fi
}

# Puts the project's npm tools first (so the npm wasm-opt wins over any other)
# and cargo's bin directory on PATH. Idempotent.
lcl_web_path() {
    local cargo_bin="${CARGO_HOME:-$HOME/.cargo}/bin"
    case ":$PATH:" in
        *":$cargo_bin:"*) ;;
        *) PATH="$cargo_bin:$PATH" ;;
    esac
    case ":$PATH:" in
        ":$LCL_ROOT/node_modules/.bin:"*) ;;
        *) PATH="$LCL_ROOT/node_modules/.bin:$PATH" ;;
    esac
    export PATH
    # Trunk's update check needs the network; skip it.
    export TRUNK_SKIP_VERSION_CHECK=true
}

ensure_wasm_target() {
    if rustup target list --installed 2>/dev/null | grep -qx 'wasm32-unknown-unknown'; then
        lcl_log "wasm32-unknown-unknown target: present"
    else
        lcl_log "adding the wasm32-unknown-unknown target"
        (cd "$LCL_ROOT" && rustup target add wasm32-unknown-unknown)
    fi
}

ensure_trunk() {
    lcl_web_path
    if trunk --version 2>/dev/null | grep -qx "trunk $LCL_TRUNK_VERSION"; then
        lcl_log "trunk $LCL_TRUNK_VERSION: present"
    else
        # 0.22.x needs a newer rustc than the pinned 1.95.
        lcl_log "installing trunk $LCL_TRUNK_VERSION (cargo install, about 9 minutes on 2 cores)"
        cargo install trunk --locked --version "$LCL_TRUNK_VERSION"
    fi
}

ensure_wasm_bindgen() {
    lcl_web_path
    if wasm-bindgen --version 2>/dev/null | grep -qx "wasm-bindgen $LCL_WASM_BINDGEN_VERSION" \
        && command -v wasm-bindgen-test-runner >/dev/null 2>&1; then
        lcl_log "wasm-bindgen $LCL_WASM_BINDGEN_VERSION: present"
    else
        # No --locked: its lockfile pins a crate version the registry lacks.
        lcl_log "installing wasm-bindgen-cli $LCL_WASM_BINDGEN_VERSION (cargo install, about 4 minutes)"
        cargo install wasm-bindgen-cli --version "$LCL_WASM_BINDGEN_VERSION"
    fi
}

# wasm-pack runs the headless browser tests with the wasm-bindgen-test-runner
# on PATH (`--mode no-install`), so it needs wasm-bindgen too.
ensure_wasm_pack() {
    lcl_web_path
    ensure_wasm_bindgen
    if wasm-pack --version 2>/dev/null | grep -qx "wasm-pack $LCL_WASM_PACK_VERSION"; then
        lcl_log "wasm-pack $LCL_WASM_PACK_VERSION: present"
    else
        lcl_log "installing wasm-pack $LCL_WASM_PACK_VERSION (cargo install, about 4 minutes)"
        cargo install wasm-pack --locked --version "$LCL_WASM_PACK_VERSION"
    fi
}

# wasm-opt from npm binaryen, into the project's node_modules (see package.json,
# which also brings playwright-core for browser tests and axe-core for the
# accessibility checks).
ensure_binaryen() {
    lcl_web_path
    local wasm_opt="$LCL_ROOT/node_modules/.bin/wasm-opt"
    if [ -x "$wasm_opt" ] && "$wasm_opt" --version 2>/dev/null | grep -q "version $LCL_BINARYEN_VERSION\b" \
        && [ -f "$LCL_ROOT/node_modules/playwright-core/package.json" ] \
        && [ -f "$LCL_ROOT/node_modules/@axe-core/playwright/package.json" ]; then
        lcl_log "wasm-opt $LCL_BINARYEN_VERSION (npm binaryen), playwright-core and axe-core: present"
    else
        lcl_log "installing npm binaryen, playwright-core and axe-core into node_modules"
        (cd "$LCL_ROOT" && npm install --no-package-lock --no-audit --no-fund)
    fi
}

# Debian's Chromium and its driver, for screenshots and browser tests.
ensure_chromium() {
    if [ -x /usr/bin/chromium ] && [ -x /usr/bin/chromedriver ]; then
        lcl_log "chromium and chromium-driver: present"
    else
        lcl_log "installing chromium and chromium-driver (apt, about 30 s)"
        lcl_as_root apt-get update
        lcl_as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y chromium chromium-driver
    fi
}

# Everything `trunk build` needs, and PATH set for it.
ensure_web_tools() {
    lcl_web_path
    ensure_wasm_target
    ensure_wasm_bindgen
    ensure_binaryen
    ensure_trunk
}

# rustfmt and clippy for the pinned toolchain (rust-toolchain.toml).
ensure_rust_components() {
    local c
    for c in rustfmt clippy; do
        if (cd "$LCL_ROOT" && rustup component list --installed 2>/dev/null | grep -q "^$c"); then
            lcl_log "rust component $c: present"
        else
            lcl_log "adding rust component $c"
            (cd "$LCL_ROOT" && rustup component add "$c")
        fi
    done
}

# Node.js runs the wasm32 tests (wasm-bindgen-test-runner).
ensure_node() {
    if command -v node >/dev/null 2>&1; then
        lcl_log "node $(node --version): present"
    else
        lcl_log "installing Node.js (apt)"
        lcl_as_root apt-get update
        lcl_as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y nodejs npm
    fi
}

# Everything scripts/test.sh needs.
ensure_test_tools() {
    lcl_web_path
    ensure_rust_components
    ensure_wasm_target
    ensure_wasm_bindgen
    ensure_node
}

# Idempotent installers shared by scripts/test.sh and scripts/serve.sh.
# Each function checks first and installs only what is missing or at the wrong version.
# Versions: ../shared/TOOLCHAIN.md (wasm-bindgen must equal Cargo.lock).

WASM_BINDGEN_VERSION=0.2.130

ensure_rust_components() {
  # rust-toolchain.toml pins 1.95.0 with rustfmt and clippy; rustup installs them on demand.
  rustup show active-toolchain >/dev/null
  for c in rustfmt clippy; do
    if ! rustup component list --installed 2>/dev/null | grep -q "^$c"; then
      echo "installing rust component $c"; rustup component add "$c"
    fi
  done
}

ensure_wasm_target() {
  if rustup target list --installed | grep -qx wasm32-unknown-unknown; then
    echo "wasm32-unknown-unknown: present"
  else
    echo "installing the wasm32-unknown-unknown target"; rustup target add wasm32-unknown-unknown
  fi
}

ensure_wasm_bindgen() {
  if command -v wasm-bindgen-test-runner >/dev/null 2>&1 \
     && wasm-bindgen --version 2>/dev/null | grep -q " ${WASM_BINDGEN_VERSION}"; then
    echo "wasm-bindgen-cli ${WASM_BINDGEN_VERSION}: present"
  else
    echo "installing wasm-bindgen-cli ${WASM_BINDGEN_VERSION} (about 4 minutes)"
    # Not --locked: its lockfile pins a crate version the registry lacks (TOOLCHAIN.md).
    cargo install wasm-bindgen-cli --version "${WASM_BINDGEN_VERSION}"
  fi
  export PATH="$HOME/.cargo/bin:$PATH"
}

ensure_node() {
  if command -v node >/dev/null 2>&1; then
    echo "node $(node --version): present"
  else
    echo "installing Node.js from Debian"; apt-get update -qq && apt-get install -y -qq nodejs npm
  fi
}

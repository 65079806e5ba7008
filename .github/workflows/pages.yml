# Publishes the browser app on GitHub Pages, in the manner of eframe_template:
# check out, the Rust toolchain with the wasm32 target, Trunk, a release
# build, then the Pages artifact and its deployment. The tools are the pinned
# ones of scripts/lib/ensure_tools.sh (Trunk 0.21.14, wasm-bindgen-cli equal
# to Cargo.lock's, npm binaryen 132), installed only when missing; rust-cache
# keeps them between runs. Turn on once: Settings -> Pages -> Source:
# "GitHub Actions".
name: GitHub Pages

on:
  push:
    branches:
      - main
  workflow_dispatch:

permissions:
  contents: read
  pages: write
  id-token: write

# One deployment at a time; a newer push waits for the one in progress.
concurrency:
  group: pages
  cancel-in-progress: false

jobs:
  build:
    runs-on: ubuntu-latest
    env:
      TRUNK_SKIP_VERSION_CHECK: "true"
    steps:
      - uses: actions/checkout@v4
      - uses: dtolnay/rust-toolchain@master
        with:
          toolchain: "1.95.0" # rust-toolchain.toml
          targets: wasm32-unknown-unknown
      - uses: Swatinem/rust-cache@v2
      - uses: actions/setup-node@v4
        with:
          node-version: 20
      - name: Install trunk, wasm-bindgen-cli and wasm-opt (skipped when cached)
        run: |
          source scripts/lib/ensure_tools.sh
          ensure_web_tools
          echo "$PWD/node_modules/.bin" >> "$GITHUB_PATH"
      - name: Build
        # The project page lives at https://USER.github.io/REPO/, so the site
        # is built for that path (dist/ is also fine under any path as built
        # by default, with relative URLs). For a user or organisation page,
        # use --public-url "/".
        run: trunk build --release --public-url "/${{ github.event.repository.name }}/"
      - uses: actions/upload-pages-artifact@v3
        with:
          path: dist

  deploy:
    needs: build
    runs-on: ubuntu-latest
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - id: deployment
        uses: actions/deploy-pages@v4

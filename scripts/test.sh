#!/usr/bin/env bash
# The whole test suite, from a fresh machine: installs what the tests need
# (scripts/setup.sh: Debian's Blender, a venv with bpy 5.0.1, the Khronos
# glTF-Validator), checks formatting and lints, then runs the Rust tests
# (unit + the single integration binary) and the Blender-script tests in both
# Blenders, and the web viewer in Debian's chromium (tests/browser).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

scripts/setup.sh

echo "[test] cargo fmt --check"
cargo fmt --all -- --check
echo "[test] cargo clippy"
cargo clippy --all-targets --locked -- -D warnings
echo "[test] cargo doc (warnings are errors)"
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --locked
echo "[test] cargo test"
cargo test --locked --all-targets
echo "[test] cargo build --release (for the Blender tests)"
cargo build --release --locked --bin kindred
echo "[test] Blender scripts (Debian Blender and PyPI bpy), Ray shards (local cluster)"
.venv/bin/python -m pytest -q tests/blender tests/ray
echo "[test] web viewer in headless chromium (tests/browser)"
node --test --test-concurrency=1 tests/browser/

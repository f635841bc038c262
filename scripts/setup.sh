#!/usr/bin/env bash
# Installs everything kindred's test suite needs (idempotent; fast when done):
#   - Debian packages: blender (3.4, for the Blender-script tests) and
#     python3-numpy (needed by Debian Blender's glTF importer);
#   - a Python venv at .venv/ with requirements-dev.txt (bpy 5.0.1, numpy, pytest, ray);
#   - the Khronos glTF-Validator (npm gltf-validator) and three.js (npm three, for
#     the crowd-pack test) in tests/validator/node_modules;
#   - Debian's chromium and, from the committed package-lock.json files, the
#     viewer's build tools (three, esbuild: viewer/node_modules) and
#     playwright-core (tests/browser/node_modules) for the browser tests.
# Run as root on Debian (or with sudo available). Usage: scripts/setup.sh
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

say() { printf '[setup] %s\n' "$*"; }
die() { printf '[setup] ERROR: %s\n' "$*" >&2; exit 1; }
trap 'printf "[setup] FAILED at line %s: %s\n" "$LINENO" "$BASH_COMMAND" >&2' ERR

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else die "run as root (or install sudo)"; fi
fi

# ---------------------------------------------------------------- apt packages
APT_PKGS=(blender python3-numpy chromium)
missing=()
for p in "${APT_PKGS[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
        missing+=("$p")
    fi
done
if [ "${#missing[@]}" -gt 0 ]; then
    command -v apt-get >/dev/null 2>&1 || die "apt-get not found (Debian required) to install: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    APT=($SUDO apt-get -o DPkg::Lock::Timeout=900)   # wait if another apt/dpkg holds the lock
    # apt-get update only if the package lists are absent or can't provide the packages
    if ! apt-cache show "${missing[@]}" >/dev/null 2>&1; then
        say "apt-get update"
        "${APT[@]}" update
    fi
    say "apt-get install -y ${missing[*]}"
    if ! "${APT[@]}" install -y "${missing[@]}"; then
        say "install failed; retrying after apt-get update"
        "${APT[@]}" update
        "${APT[@]}" install -y "${missing[@]}"
    fi
else
    say "apt packages already installed: ${APT_PKGS[*]}"
fi
command -v blender >/dev/null 2>&1 || die "blender not on PATH after install"

# ---------------------------------------------------------------- Python venv
PY="${PYTHON:-python3}"
command -v "$PY" >/dev/null 2>&1 || die "$PY not found"
pyver="$("$PY" -c 'import sys; print("%d.%d" % sys.version_info[:2])')"
[ "$pyver" = "3.11" ] || die "$PY is Python $pyver; bpy 5.0.1 needs CPython 3.11 (set PYTHON=python3.11)"

VENV="$ROOT/.venv"
if [ -x "$VENV/bin/python" ] && ! "$VENV/bin/python" -c 'import sys; assert sys.version_info[:2] == (3, 11)' 2>/dev/null; then
    say "existing .venv is not a working Python 3.11 venv; recreating"
    rm -rf "$VENV"
fi
if [ ! -x "$VENV/bin/python" ]; then
    say "creating venv $VENV with $PY ($pyver)"
    "$PY" -m venv "$VENV"
fi
REQ="$ROOT/requirements-dev.txt"
STAMP="$VENV/.requirements-dev.sha256"
want="$(sha256sum "$REQ" | cut -d' ' -f1)"
if [ -f "$STAMP" ] && [ "$(cat "$STAMP")" = "$want" ] \
   && "$VENV/bin/python" -c 'import bpy, numpy, pytest, ray' >/dev/null 2>&1; then
    say "venv packages up to date ($REQ)"
else
    say "pip install -r requirements-dev.txt (bpy is a ~370 MB wheel, ray ~80 MB: about 3 minutes)"
    "$VENV/bin/python" -m pip install --disable-pip-version-check -q -r "$REQ"
    "$VENV/bin/python" -c 'import bpy, numpy, pytest; print("[setup] bpy", bpy.app.version_string, "numpy", numpy.__version__, "pytest", pytest.__version__)'
    echo "$want" > "$STAMP"
fi

# ---------------------------------------------------------------- glTF validator
VAL="$ROOT/tests/validator"
command -v node >/dev/null 2>&1 || die "node not found (install nodejs and npm)"
command -v npm >/dev/null 2>&1 || die "npm not found"
if [ -f "$VAL/node_modules/gltf-validator/package.json" ] \
   && [ "$(node -p 'require(process.argv[1]).version' "$VAL/node_modules/gltf-validator/package.json")" = "2.0.0-dev.3.10" ] \
   && [ -f "$VAL/node_modules/three/package.json" ] \
   && [ "$(node -p 'require(process.argv[1]).version' "$VAL/node_modules/three/package.json")" = "0.187.0" ]; then
    say "gltf-validator 2.0.0-dev.3.10 and three 0.187.0 already installed in tests/validator/node_modules"
else
    say "npm ci in tests/validator"
    (cd "$VAL" && npm ci --no-audit --no-fund)
fi

# ---------------------------------------------------------------- viewer and browser tests
# npm ci from the committed lock files, again only when a lock file changed.
for dir in viewer tests/browser; do
    lock="$ROOT/$dir/package-lock.json"
    stamp="$ROOT/$dir/node_modules/.kindred-lock.sha256"
    want="$(sha256sum "$lock" | cut -d' ' -f1)"
    if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ]; then
        say "npm packages of $dir up to date"
    else
        say "npm ci in $dir"
        (cd "$ROOT/$dir" && npm ci --no-audit --no-fund)
        echo "$want" > "$stamp"
    fi
done
command -v chromium >/dev/null 2>&1 || die "chromium not on PATH after install"

# ---------------------------------------------------------------- .gitignore
touch "$ROOT/.gitignore"
for line in "/.venv" "/tests/validator/node_modules/" "/viewer/node_modules/" "/tests/browser/node_modules/"; do  # /.venv: a folder or a link
    if ! grep -qxF "$line" "$ROOT/.gitignore"; then
        say "adding $line to .gitignore"
        # keep a final newline before appending
        [ -s "$ROOT/.gitignore" ] && [ "$(tail -c1 "$ROOT/.gitignore")" != "" ] && echo >> "$ROOT/.gitignore"
        echo "$line" >> "$ROOT/.gitignore"
    fi
done

say "done: blender $(blender --version 2>/dev/null | head -n1 | awk '{print $2}'), venv $VENV, validator $VAL"

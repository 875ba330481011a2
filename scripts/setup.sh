#!/usr/bin/env bash
# Brings a fresh Debian 12 clone to the point where `npm start`, `npm test` and
# `npm run build` can run, and does nothing that is already done, so a second run
# takes seconds. Steps: system packages, npm packages, models, WebAssembly module.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

log="$(mktemp -t easel-setup.XXXXXX)"
trap 'rm -f "$log"' EXIT

say() { printf 'setup: %s\n' "$*"; }
fail() {
  printf 'setup: %s\n' "$*" >&2
  exit 1
}
# Runs a command with its output kept aside; shows the end of it only on failure.
quiet() {
  if ! "$@" >"$log" 2>&1; then
    tail -n 40 "$log" >&2
    return 1
  fi
}

# ---- 1. system packages ---------------------------------------------------------
# em++ may come from Debian's emscripten or from an emsdk already on PATH.
missing=()
command -v em++ >/dev/null 2>&1 || missing+=(emscripten)
[ -f /usr/include/glm/glm.hpp ] || missing+=(libglm-dev)
[ -x /usr/bin/chromium ] || missing+=(chromium)
command -v make >/dev/null 2>&1 || missing+=(make)
command -v g++ >/dev/null 2>&1 || missing+=(g++)
command -v flock >/dev/null 2>&1 || missing+=(util-linux)
command -v clang-format >/dev/null 2>&1 || missing+=(clang-format)
# The fuzz targets (npm run fuzz): Debian's clang ships libFuzzer; zlib is their reference inflate.
command -v clang++ >/dev/null 2>&1 || missing+=(clang)
[ -f /usr/include/zlib.h ] || missing+=(zlib1g-dev)
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    fail "missing system packages: ${missing[*]}. Install them with:
  sudo apt-get update && sudo apt-get install -y ${missing[*]}
then run this again."
  fi
  export DEBIAN_FRONTEND=noninteractive
  say "installing ${missing[*]} (apt-get)"
  quiet apt-get update || fail "apt-get update failed"
  quiet apt-get install -y "${missing[@]}" || fail "apt-get install ${missing[*]} failed"
fi
say "system packages ok"

# ---- 2. npm packages ------------------------------------------------------------
# `npm ci` only when node_modules is missing or older than package-lock.json.
# Under a lock, and checked again inside it: others may be running setup now.
npm_stale() {
  [ ! -f node_modules/.package-lock.json ] || [ package-lock.json -nt node_modules/.package-lock.json ]
}
if npm_stale; then
  (
    flock -n 9 || { say "npm packages: waiting for another npm ci"; flock 9; }
    if npm_stale; then
      PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 quiet npm ci --no-audit --no-fund --loglevel=error ||
        fail "npm ci failed"
      touch node_modules/.package-lock.json
      say "npm packages ok (installed)"
    else
      say "npm packages ok"
    fi
  ) 9>/tmp/easel-npm.lock
else
  say "npm packages ok"
fi

# ---- 3. models ------------------------------------------------------------------
(
  flock 9
  EASEL_SETUP=1 node models/fetch.mjs
) 9>/tmp/easel-models.lock

# The demo's Benchmarks view shows the results measured for the repository
# (bench/results/), refreshed when those are newer than its copy.
node bench/place-results.mjs

# ---- 4. the WebAssembly module --------------------------------------------------
# The Makefile is incremental; the lock keeps concurrent builds of this tree apart.
lock=/tmp/easel-make.lock
flock -n "$lock" true 2>/dev/null || say "wasm: waiting for another build to finish"
if ! flock "$lock" make --no-print-directory -C wasm -j2 >"$log" 2>&1; then
  grep -v '^NODE_PATH=\|em++ \|^ar rcs' "$log" | tail -n 60 >&2 || true
  fail "wasm build failed (make -C wasm)"
fi
if grep -q 'em++\|emcc\|ar rcs' "$log"; then
  say "wasm ok (built)"
else
  say "wasm ok (up to date)"
fi

#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds the sanitizer and the release trees, runs
# ctest in both (sanitizers first, so that the release summary is the last thing printed).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
./scripts/setup.sh

echo "== sanitizer build (address + undefined behaviour): build/asan"
cmake --preset asan >/dev/null
cmake --build --preset asan
ctest --preset asan

echo "== release build: build/host"
cmake --preset host >/dev/null
cmake --build --preset host
ctest --preset host

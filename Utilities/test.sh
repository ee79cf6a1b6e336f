#!/usr/bin/env bash
# Sets AnimSeg up (Utilities/setup.sh) and runs the whole test suite with ctest.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ANIMSEG_BUILD_DIR:-$here/build}"
bash "$here/Utilities/setup.sh"
cd "$build"
ctest --output-on-failure -j "$(nproc)" --timeout 1200

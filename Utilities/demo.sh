#!/usr/bin/env bash
# Sets AnimSeg up (Utilities/setup.sh) and runs the main job on the built-in synthetic animation.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ANIMSEG_BUILD_DIR:-$here/build}"
bash "$here/Utilities/setup.sh"
"$build/bin/animseg" demo --output "${1:-$here/demo-output}"

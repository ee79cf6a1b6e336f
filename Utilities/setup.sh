#!/usr/bin/env bash
# Installs everything AnimSeg needs on Debian 12 (run as root, or with sudo available),
# then configures and builds it in ./build. Idempotent: a second run only rebuilds.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ANIMSEG_BUILD_DIR:-$here/build}"

packages=(
  cmake ninja-build g++ pkg-config
  libvtk9-dev python3-vtk9 libeigen3-dev libgtest-dev
  libtinygltf-dev
  python3 python3-numpy python3-pytest python3-venv python3-pip
  xvfb xauth
)
as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  as_root apt-get update -q
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# The wheel build test (pip install . into a venv) needs scikit-build-core; fetch it once here so
# that the tests themselves make no network call.
wheels="$build/wheels"
if [ ! -d "$wheels" ] || [ -z "$(ls -A "$wheels" 2>/dev/null)" ]; then
  mkdir -p "$wheels"
  /usr/bin/python3 -m pip download --quiet --dest "$wheels" "scikit-build-core>=0.8" \
    || echo "setup: could not download scikit-build-core; the pip-install test will skip"
fi

cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DPython3_EXECUTABLE=/usr/bin/python3 -DANIMSEG_WHEEL_DIR="$wheels"
cmake --build "$build" -j "$(nproc)"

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
  openmpi-bin libopenmpi-dev python3-mpi4py
  python3 python3-numpy python3-pytest python3-venv python3-pip
  xvfb xauth
)
# The ParaView plugin (Plugins/ParaView, README "ParaView"): ParaView 5.11 and its development
# files. NOT python3-paraview: it conflicts with python3-vtk9 (see Utilities/paraview-sdk.sh).
# ANIMSEG_PARAVIEW=0 leaves ParaView out (the plugin test then skips).
if [ "${ANIMSEG_PARAVIEW:-1}" != 0 ]; then
  packages+=(paraview paraview-dev)
fi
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

# The plugin is built when ParaView's CMake package is there, against a private prefix that
# supplies the python3-paraview files Debian's paraview-dev needs (Utilities/paraview-sdk.sh).
paraview_args=(-DANIMSEG_PARAVIEW_PLUGIN=OFF)
if [ "${ANIMSEG_PARAVIEW:-1}" != 0 ] && ls /usr/lib/*/cmake/paraview-5.*/paraview-config.cmake >/dev/null 2>&1; then
  if paraview_dir="$(bash "$here/Utilities/paraview-sdk.sh" "$build/paraview-sdk" | tail -n 1)"; then
    paraview_args=(-DANIMSEG_PARAVIEW_PLUGIN=ON -DANIMSEG_PARAVIEW_DIR="$paraview_dir"
      -DANIMSEG_PARAVIEW_PYTHONPATH="$build/paraview-sdk/usr/lib/python3/dist-packages")
  else
    echo "setup: could not prepare the ParaView SDK prefix; the ParaView plugin is not built"
  fi
fi

cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DPython3_EXECUTABLE=/usr/bin/python3 -DANIMSEG_WHEEL_DIR="$wheels" "${paraview_args[@]}"
cmake --build "$build" -j "$(nproc)"

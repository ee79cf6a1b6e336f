#!/usr/bin/env bash
# Makes a private "ParaView SDK" prefix for building and testing the AnimSeg ParaView plugin on
# Debian 12 next to the system VTK 9.1, and prints the ParaView_DIR to pass to CMake.
#
#   Utilities/paraview-sdk.sh DIR      (needs the packages paraview and paraview-dev installed)
#
# Why: Debian 12's paraview-dev CMake package (paraview-config.cmake) imports targets whose files
# are in python3-paraview (/usr/lib/python3/dist-packages/vtkmodules/*.so, the client-server
# wrapping hierarchy /usr/lib/x86_64-linux-gnu/vtk/hierarchy/ParaView/*.txt, /usr/bin/pvpython),
# and python3-paraview "Conflicts: python3-vtk9", which libvtk9-dev (AnimSeg's main build)
# depends on. Installing python3-paraview would remove libvtk9-dev and python3-vtk9.
# So python3-paraview is not installed: its .deb is fetched with `apt-get download` and unpacked
# into DIR, and DIR/usr is a prefix that looks like an installed ParaView: ParaView's CMake
# package files are copied (a CMake package locates everything relative to itself, and a
# symlinked one would resolve back to /usr), every other file is a symlink to the installed
# paraview / paraview-dev files. Nothing of ParaView is built or copied from sources; the
# libraries at run time are the system's (/usr/lib/x86_64-linux-gnu/lib*-pv5.11.so.1).
# On a system where python3-paraview IS installed this is unnecessary: find_package(ParaView)
# works directly (Plugins/ParaView/CMakeLists.txt does not need DIR).
#
# Idempotent: a second run reuses DIR. Output: the last line is DIR/usr/lib/<arch>/cmake/paraview-5.11.
set -euo pipefail
dir="$(mkdir -p "$1" && cd "$1" && pwd)"
arch="$(dpkg-architecture -qDEB_HOST_MULTIARCH 2>/dev/null || echo x86_64-linux-gnu)"
version="$(dpkg-query -W -f='${Version}' paraview-dev)"
pvcmake="/usr/lib/$arch/cmake/paraview-5.11"
[ -f "$pvcmake/paraview-config.cmake" ] || { echo "paraview-sdk: $pvcmake/paraview-config.cmake not found (install paraview-dev)" >&2; exit 1; }
prefix="$dir/usr"
stamp="$dir/.complete-$version"
if [ ! -f "$stamp" ]; then
  rm -rf "$dir/usr" "$dir/deb"
  mkdir -p "$dir/deb"
  (cd "$dir/deb" && apt-get download "python3-paraview=$version" >/dev/null 2>&1) \
    || { echo "paraview-sdk: apt-get download python3-paraview=$version failed" >&2; exit 1; }
  dpkg-deb -x "$dir"/deb/python3-paraview_*.deb "$dir"
  # Everything the installed paraview and paraview-dev packages put under /usr/{bin,lib/<arch>},
  # as symlinks one level deep (python3-paraview's files, unpacked above, take precedence).
  mkdir -p "$prefix/bin" "$prefix/lib/$arch/cmake"
  dpkg -L paraview paraview-dev | grep -E "^/usr/(bin|lib/$arch)/[^/]+$" | while read -r f; do
    rel="${f#/usr/}"
    [ "$rel" = "lib/$arch/cmake" ] && continue
    [ -e "$prefix/$rel" ] || [ -L "$prefix/$rel" ] || ln -s "$f" "$prefix/$rel"
  done
  for d in include share; do [ -e "$prefix/$d" ] || ln -s "/usr/$d" "$prefix/$d"; done
  cp -r "$pvcmake" "$prefix/lib/$arch/cmake/"
  touch "$stamp"
fi
echo "$prefix/lib/$arch/cmake/paraview-5.11"

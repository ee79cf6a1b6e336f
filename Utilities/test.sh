#!/usr/bin/env bash
# Sets AnimSeg up (Utilities/setup.sh) and runs the whole test suite with ctest, then builds it
# once more with AddressSanitizer and UndefinedBehaviorSanitizer (-DANIMSEG_SANITIZE=ON, in
# build-sanitize) and runs there the C++ tests (label cxx: kernels, filters, readers, writers)
# and the fuzz and data-safety tests. ANIMSEG_SANITIZE_TESTS=0 skips the sanitizer build.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${ANIMSEG_BUILD_DIR:-$here/build}"
bash "$here/Utilities/setup.sh"
cd "$build"
ctest --output-on-failure -j "$(nproc)" --timeout 1200

if [ "${ANIMSEG_SANITIZE_TESTS:-1}" != 0 ]; then
  sanitize="${build}-sanitize"
  cmake -S "$here" -B "$sanitize" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DPython3_EXECUTABLE=/usr/bin/python3 -DANIMSEG_SANITIZE=ON -DANIMSEG_PARAVIEW_PLUGIN=OFF
  cmake --build "$sanitize" -j "$(nproc)"
  cd "$sanitize"
  # Python and VTK are not instrumented: their allocations are not this project's leaks.
  export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1
  ctest --output-on-failure -j "$(nproc)" --timeout 2400 \
    -R '^(Python\.test_fuzz|Python\.test_data_safety)$'
  ctest --output-on-failure -j "$(nproc)" --timeout 2400 -L cxx
fi

#!/usr/bin/env bash
# Configures (once) and builds catamaran_sim in ./_build (Release). Extra args go to `cmake --build`.
set -euo pipefail
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/_build"
# A configure that failed (missing packages) leaves a cache but no Makefile: configure again.
if [ ! -f "$build/CMakeCache.txt" ] || [ ! -f "$build/Makefile" ]; then
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release \
    -DPYTHON_EXECUTABLE=/usr/bin/python3 -DPython3_EXECUTABLE=/usr/bin/python3
fi
cmake --build "$build" -j"$(nproc)" "$@"

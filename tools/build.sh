#!/usr/bin/env bash
# installs what is missing, configures the release preset (build/) and builds; the CLI is build/ksobi.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

tools/setup.sh

# a new build tree uses ninja when present; an existing one keeps its generator
if [[ ! -f build/CMakeCache.txt && -z "${CMAKE_GENERATOR:-}" ]] && command -v ninja >/dev/null 2>&1; then
  export CMAKE_GENERATOR=Ninja
fi

cmake --preset release
cmake --build build -j"$(nproc)"

#!/usr/bin/env bash
# builds, runs the test suites, then the layer lint.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

tools/build.sh
ctest --test-dir build --output-on-failure -j2 --timeout 900
tools/check_layers.sh

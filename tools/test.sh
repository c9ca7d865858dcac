#!/usr/bin/env bash
# builds, installs the league's real server if it can (tools/rcss.sh; its tests skip without
# it, with the reason), runs the test suites, then the layer lint.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

tools/build.sh
tools/rcss.sh install || echo "test: rcssserver3d not installed; the real_server test will be skipped" >&2
ctest --test-dir build --output-on-failure -j2 --timeout 900
tools/check_layers.sh
tools/check_format.sh

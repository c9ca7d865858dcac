#!/usr/bin/env bash
# installs what is missing, builds, and runs the main job.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

tools/build.sh
# the main job for now; later: build/ksobi demo
build/ksobi bench sim

#!/usr/bin/env bash
# installs what is missing, builds, and runs the main job.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

tools/build.sh
# the main job: the thesis's KS + O pipeline, Table 1 and report.html in runs/demo-<timestamp>/
build/ksobi demo "$@"

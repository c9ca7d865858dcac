#!/bin/sh
# Build the ODE ball reference (needs: apt-get install -y libode-dev).
# Usage: ./build.sh && ./ball_ref > ball_ref.json
set -e
cd "$(dirname "$0")"
g++ -O2 -Wall -Wextra -std=c++14 -o ball_ref ball_ref.cc $(pkg-config --cflags --libs ode)

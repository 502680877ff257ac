#!/usr/bin/env bash
# Set up and build, then run the whole test suite (CPU and GPU tests; GPU tests run on whatever Vulkan device
# is present, lavapipe on a machine without a GPU, with validation layers on).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
BUILD_DIR="${BUILD_DIR:-build}"
"$BUILD_DIR"/bin/ghost-info | grep -E "^chosen:" | sed 's/^chosen:/tests run on:/'
ctest --test-dir "$BUILD_DIR" --output-on-failure -j"$(nproc)" --timeout 600

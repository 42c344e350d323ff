#!/usr/bin/env bash
# All tests: unit tests of the force laws and deck tests through build/liggghts (CTest).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
cd "$root/build"
ctest --output-on-failure -j2 "$@"

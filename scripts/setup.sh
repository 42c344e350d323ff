#!/usr/bin/env bash
# Installs what the package needs from Debian (when missing) and builds it into build/.
# Idempotent: a second call only rebuilds what changed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

packages=(liggghts libliggghts-dev liggghts-doc openmpi-bin libopenmpi-dev cmake g++ make binutils
          libgtest-dev python3-numpy python3-pandas python3-scipy python3-matplotlib python3-pytest
          python3-dev pybind11-dev python3-vtk9)
missing=()
for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
    echo "setup: installing ${missing[*]}"
    sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON > "$root/build.log" 2>&1 \
    || { cat "$root/build.log"; exit 1; }
cmake --build "$root/build" -j"$(nproc)" >> "$root/build.log" 2>&1 || { tail -50 "$root/build.log"; exit 1; }
echo "setup: built $root/build/liggghts"

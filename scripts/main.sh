#!/usr/bin/env bash
# The main job: builds the package if needed, then runs the verification scene of the cohesion
# styles through LIGGGHTS and leaves plots and a summary in runs/verify/.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
python=/usr/bin/python3  # Debian's: it sees python3-numpy & co. (a pyenv python3 may not)
"$python" "$root/inputs/verify/run_cases.py" --liggghts "$root/build/liggghts" --out "$root/runs/verify"

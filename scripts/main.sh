#!/usr/bin/env bash
# The main job: builds the package if needed, then
#  1. the verification scene of the cohesion styles (force curves and collisions through
#     LIGGGHTS against the closed forms)  -> runs/verify/ (force_curves.png, summary.md)
#  2. the demo split-bottom scene (inputs/in.splitbottom, model dry, 2 MPI ranks; the settled
#     packing is kept in runs/packings/ and reused next time) -> runs/demo_dry/
#  3. its coarse-graining (fields, shear band, yield locus) -> runs/post/demo_dry/
# Environment: MODEL (default dry), NP (MPI ranks, default 2), SCENE (default demo), SECTOR
# (degrees; default: the scene's, 360 = the full ring).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/setup.sh"
python=/usr/bin/python3  # Debian's: it sees python3-numpy & co. (a pyenv python3 may not)
model="${MODEL:-dry}" np="${NP:-2}" scene="${SCENE:-demo}"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

"$python" "$root/inputs/verify/run_cases.py" --liggghts "$root/build/liggghts" --out "$root/runs/verify"

out="$root/runs/${scene}_${model}"
sector_var=()
[ -n "${SECTOR:-}" ] && sector_var=(-var sector "$SECTOR")
echo "main: split-bottom scene $scene, model $model, $np ranks (the packing in runs/packings/ is reused when there) -> $out"
start=$(date +%s)
(cd "$root/inputs" && mpirun -np "$np" --oversubscribe "$root/build/liggghts" -in in.splitbottom \
    -var scene "$scene" -var model "$model" -var fill 2 "${sector_var[@]}" -var out "$out" \
    -var packing_dir "$root/runs/packings" -log "$out.log") | grep --line-buffered -E "^in.splitbottom|ERROR|^ +[0-9]+ +[0-9.e+-]+ +[0-9.e+-]+ " \
    | awk 'NR % 10 == 1 || /in.splitbottom|ERROR/ { print; fflush() }'
echo "main: split-bottom run took $(( $(date +%s) - start )) s"
(cd "$root" && "$python" -m postproc "$out" --out "$root/runs/post")

cat > "$root/runs/summary.md" <<SUMMARY
# Main job summary ($(date -u +%Y-%m-%dT%H:%MZ))

- Verification of the cohesion styles: runs/verify/summary.md, runs/verify/force_curves.png,
  runs/verify/collision_energy.png
- Split-bottom ${scene} scene, model ${model}, ${np} MPI ranks: ${out#$root/}/ (dumps, run_info.json),
  coarse-grained: runs/post/${scene}_${model}/ (fields.csv, fields.vtr for ParaView, summary.json,
  fields.png, shear_band.png, yield_locus.png, force_overlap.png)

## Split-bottom ${scene} scene, model ${model}: headline results

$(sed '1s/^# /### /' "$root/runs/post/${scene}_${model}/summary.md")

$(sed -n '1,20p' "$root/runs/verify/summary.md")
SUMMARY
echo "main: wrote $root/runs/summary.md"

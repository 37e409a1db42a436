#!/usr/bin/env bash
# Runs PySPH's 3D dam break (dam_break_3d: SPHERIC Test 2, WCSPH, Wendland quintic,
# h = 1.3 dx, EPEC: two force evaluations per step) on this machine and prints its
# throughput, the 3D counterpart of ../shared/peers/pysph_dam_break.sh.
# Usage: pysph_dam_break_3d.sh [DX] [T_FINAL] [THREADS]   (defaults 0.02 0.01 2)
# PySPH is installed from PyPI into $PYSPH_VENV (default /tmp/pysph-venv) on first use, as
# the 2D script does. The last line printed is:
# pysph3d particles=N fluid=F steps=S evaluations=E seconds=T
set -euo pipefail
dx=${1:-0.02}; tf=${2:-0.01}; threads=${3:-2}
venv=${PYSPH_VENV:-/tmp/pysph-venv}
if [ ! -x "$venv/bin/pysph" ]; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install -q -U pip setuptools wheel
  "$venv/bin/pip" install -q "cython<3.1" numpy mako cyarray compyle pytools beaker scipy
  "$venv/bin/pip" install -q --no-build-isolation pysph   # about 3 minutes to build
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
src=$("$venv/bin/python" -c 'import pysph.examples.dam_break_3d as m; print(m.__file__)')
cp "$src" "$work/dam_break_3d.py"
opts=(--dx "$dx" --tf "$tf" --disable-output -d "$work/out")
[ "$threads" -gt 1 ] && opts+=(--openmp)
( cd "$work" && OMP_NUM_THREADS=$threads "$venv/bin/python" dam_break_3d.py "${opts[@]}" ) > "$work/log" 2>&1
seconds=$(grep -oP 'Run took: \K[0-9.]+' "$work/log")
steps=$(awk -F, '$3=="Integrator.stage2"{print $4}' "$work/out/profile_info.csv")
evaluations=$(awk -F, '$3=="acceleration_eval_0"{print $4}' "$work/out/profile_info.csv")
particles=$(grep -oP 'Total: \K[0-9]+' "$work/log" | head -1)
fluid=$(grep -oP 'with \K[0-9]+(?= fluid)' "$work/log" | head -1)
echo "pysph3d particles=$particles fluid=$fluid steps=$steps evaluations=$evaluations seconds=$seconds"

#!/bin/bash
# whole process, in turn: PySPH's example with OpenMP, the working tree, an earlier revision's tree
# usage: [PY=python] pysph_ab.sh [ROUNDS] [OTHER_TREE]   (2 and /tmp/wt0 = ebb7982 on the 18th)
# PY: the interpreter that runs taichi_slosh, an absolute path (a venv's, where `python` on the PATH has none)
R=${1:-2}
PY=${PY:-python}
OTHER=${2:-/tmp/wt0}
mkdir -p /tmp/sp/pysph_out
for r in $(seq $R); do
  cd /tmp/sp/pysph_out && /usr/bin/time -f "pysph r$r wall %e cpu %U+%S" /tmp/pysph_venv/bin/python -m pysph.examples.sloshing_tank_horizontal --openmp --dx 0.02 --tf 3 -d /tmp/sp/pysph_out/run > /dev/null 2>/tmp/sp/pysph_err.txt; tail -1 /tmp/sp/pysph_err.txt
  for tree in /work/main $OTHER; do
    cd $tree && /usr/bin/time -f "$tree r$r wall %e cpu %U+%S" env PYTHONPATH=$tree $PY -m taichi_slosh surge_t13 --t-end 3 --quiet --overwrite --out /tmp/sp/about_$(basename $tree) 2>&1 | grep wall
  done
done

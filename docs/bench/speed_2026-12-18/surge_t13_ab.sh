#!/bin/bash
# A B A B whole-process wall time: surge_t13 (dx 0.02) for $1 s, trees /tmp/wt0 (A) and /work/main (B)
T=${1:-2}; R=${2:-2}
for r in $(seq $R); do
  for tree in /tmp/wt0 /work/main; do
    cd $tree
    /usr/bin/time -f "$tree r$r wall %e cpu %U+%S" env PYTHONPATH=$tree python -m taichi_slosh surge_t13 --t-end $T --quiet --overwrite --out /tmp/sp/about_$(basename $tree) 2>&1 | grep wall
  done
done

#!/bin/bash
# whole process, surge_t13 to 3 s, trees in turn: wp_ab.sh ROUNDS TREE...
R=$1; shift
for tree in "$@"; do cd $tree && env PYTHONPATH=$tree /work/main/.venv/bin/python -m taichi_slosh surge_t13 --t-end 3 --quiet --overwrite --out /tmp/sp/about_$(basename $tree) > /dev/null 2>&1; done
for r in $(seq $R); do for tree in "$@"; do
  cd $tree && /usr/bin/time -f "$tree r$r wall %e cpu %U+%S" env PYTHONPATH=$tree /work/main/.venv/bin/python -m taichi_slosh surge_t13 --t-end 3 --quiet --overwrite --out /tmp/sp/about_$(basename $tree) 2>&1 | grep wall
done; done

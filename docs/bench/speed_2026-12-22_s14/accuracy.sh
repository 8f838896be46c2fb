#!/bin/bash
# The default after this session's changes, on the thirteenth session's accuracy problems and
# resolutions (its cfl/run.sh; its "CFL 0.5" column ran 2a631e9's scheme): bash accuracy.sh OUT
OUT=${1:-docs/bench/speed_2026-12-22_s14/accuracy}
for run in "free_mode 16 24 40" "still_water 20" "surge_t13 15 20 30" "surge_offres 20 30" "pitch_4deg 20 31" "pitch_8deg 20"; do
  set -- $run
  problem=$1; shift
  python tools/accuracy_bench.py --presets --label consistent=consistent --problems $problem --resolutions "$@" --out $OUT
done

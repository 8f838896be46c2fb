#!/bin/bash
# CFL 0.4 (the default) against 0.5, in one sitting, with the bulk step factor at 0.75 for both
# (it binds at neither): bash run.sh OUT
OUT=${1:-docs/bench/speed_2026-12-20_s13/cfl}
L="--presets --label cfl04=consistent --label cfl05=consistent,cfl=0.5"
python tools/accuracy_bench.py $L --problems free_mode --resolutions 16 24 40 --out $OUT
python tools/accuracy_bench.py $L --problems still_water --resolutions 20 --out $OUT
python tools/accuracy_bench.py $L --problems surge_t13 --resolutions 15 20 30 --out $OUT
python tools/accuracy_bench.py $L --problems surge_offres --resolutions 20 30 --out $OUT
python tools/accuracy_bench.py $L --problems pitch_4deg --resolutions 20 31 --out $OUT
python tools/accuracy_bench.py $L --problems pitch_8deg --resolutions 20 --out $OUT

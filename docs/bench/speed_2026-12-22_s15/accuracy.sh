#!/bin/bash
# The fourteenth session's accuracy problems and resolutions, rerun on this session's revision:
# bash accuracy.sh OUT
bash docs/bench/speed_2026-12-22_s14/accuracy.sh "${1:-docs/bench/speed_2026-12-22_s15/accuracy}"

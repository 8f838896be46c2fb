# bash skin_ab.sh CASE T ROUNDS SKINS...: run time of CASE to T for each skin, in turn (from the checkout, or ROOT=checkout)
case=$1; t=$2; rounds=$3; shift 3
for r in $(seq $rounds); do for s in "$@"; do
  ROOT=${ROOT:-$PWD} python $(dirname $0)/skin_case.py $case $t $s 2>&1 | tail -2 | tr '\n' ' ' | sed 's/probe.*//'; echo " round $r"
done; done

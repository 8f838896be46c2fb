import sys, time
sys.path.insert(0, sys.argv[1]); sys.path.insert(0, sys.argv[1] + "/tools")
import speed_bench as sb
n = int(sys.argv[2]); probes = sys.argv[3] == "1"; moving = len(sys.argv) > 4 and sys.argv[4] == "1"
case = sb.tank(n, moving, probes=probes)
r, sim, busy = sb.rate(case, 400 if n > 10000 else 1500, "cpu")
print(f"{sys.argv[1]} n={n} probes={probes} moving={moving}: {r:.3e} busy {busy:.2f}")

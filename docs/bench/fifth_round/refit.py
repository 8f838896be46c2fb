import sys, glob, math, os
sys.path.insert(0, "/work/main")
import numpy as np
from taichi_slosh.theory import natural_frequency, fitted_wave
L, h = 0.3, 0.12
w0 = natural_frequency(L, h); T0 = 2*math.pi/w0
def fit(t, eta, trend=False, mode3=False):
    best=None
    for g in np.linspace(-0.5, 1.5, 41):
        for w in np.linspace(0.97, 1.01, 201)*w0:
            d=np.exp(-g*t); cols=[d*np.cos(w*t), d*np.sin(w*t), np.ones_like(t)]
            if trend: cols.append(t)
            if mode3:
                w3 = natural_frequency(L,h,3); cols += [np.cos(w3*t), np.sin(w3*t)]
            A=np.column_stack(cols); r=np.linalg.lstsq(A,eta,rcond=None)[1]
            r=float(r[0]) if len(r) else np.inf
            if best is None or r<best[0]: best=(r,g,w)
    return 2*math.pi/best[2]/T0-1, best[1]
def crossings(t, eta):
    e = eta - np.mean(eta)
    s = np.where((e[:-1] > 0) & (e[1:] <= 0))[0]
    tc = t[s] + (t[s+1]-t[s]) * e[s]/(e[s]-e[s+1])
    return np.diff(tc)/T0 - 1
for f in sys.argv[1:]:
    d=np.load(f); t=d["gauge_t"]; eta=d["gauge_value"]
    p0,_=fitted_wave(t,eta,T0)
    a=fit(t,eta); b=fit(t,eta,trend=True); c=fit(t,eta,mode3=True); m=t>T0
    late=fit(t[m],eta[m])
    print(os.path.basename(f), f"bench {p0/T0-1:+.4f} | fit {a[0]:+.4f} trend {b[0]:+.4f} mode3 {c[0]:+.4f} after 1 T {late[0]:+.4f} | per-cycle", np.round(crossings(t,eta)*100,2))

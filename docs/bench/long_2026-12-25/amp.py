import numpy as np, sys, math
# amplitude of the first mode per 5-period window (0.3 m tank? period from data via zero crossings)
for f in sys.argv[1:]:
    d = np.load(f); t = d['gauge_t']; e = d['gauge_value']
    T = 33.6/50
    w = 2*math.pi/T
    out = []
    for k in range(0, 50, 5):
        m = (t >= t[0]+k*T) & (t < t[0]+(k+5)*T)
        A = np.column_stack([np.cos(w*t[m]), np.sin(w*t[m]), np.ones(m.sum())])
        a, b, c = np.linalg.lstsq(A, e[m], rcond=None)[0]
        out.append(math.hypot(a, b)*1e3)
    rates = [-math.log(out[i+1]/out[i])/(5*T) for i in range(len(out)-1)]
    print(f.split('/')[-1], ' '.join('%.2f' % a for a in out), '| decay/s', ' '.join('%.3f' % r for r in rates))

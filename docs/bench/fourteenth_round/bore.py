import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
t, y = f["probes/gauge_right/t"][:], f["probes/gauge_right/value"][:]
y0 = y[0]
k = np.argmax(y - y0 > 0.01)
m = (t > 1) & (t < 2)
i = np.argmax(np.where(m, y, -1e9))
print("first above +1 cm at %.2f s, peak %.3f m at %.2f s in 1-2 s (start %.4f m)" % (t[k], y[i], t[i], y0))

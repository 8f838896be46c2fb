import numpy as np, sys
a, b = np.load(sys.argv[1]), np.load(sys.argv[2])
for k in a: print(k, 'max |diff|', np.abs(a[k]-b[k]).max(), 'identical' if np.array_equal(a[k], b[k]) else '')

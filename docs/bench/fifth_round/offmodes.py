import sys, math
sys.path.insert(0, "/work/main")
import numpy as np
import taichi_slosh.theory as th
L,h=1.73,0.6; w1=th.natural_frequency(L,h); T=2*math.pi/(0.7*w1)
t=np.linspace(0,2*T,1000)
full=th.surge_elevation(L,h,0.02,T,math.pi/2,0.05,t)
for M in (1,3,5,9,19):
    th.MODES=M
    r=th.surge_elevation(L,h,0.02,T,math.pi/2,0.05,t)
    print(M, "rms diff from 99 modes / peak", np.sqrt(np.mean((r-full)**2))/abs(full).max(), "min", r.min()*1000, "max", r.max()*1000)
th.MODES=99
# free-mode 1 frequency error effect: shift w1 by 0.9%
orig=th._modes
def slow(length, depth, g, f=0.991):
    k,w,c=orig(length,depth,g); return k,w*f,c
th._modes=slow
r=th.surge_elevation(L,h,0.02,T,math.pi/2,0.05,t)
print("all modes 0.9% slow: rms/peak", np.sqrt(np.mean((r-full)**2))/abs(full).max())

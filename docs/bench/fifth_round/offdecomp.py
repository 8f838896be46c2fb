import sys, math
sys.path.insert(0, "/work/main")
import numpy as np
from taichi_slosh.theory import natural_frequency, _modes
L,h,g=1.73,0.6,9.81; w1=natural_frequency(L,h); T=2*math.pi/(0.7*w1); W=2*math.pi/T; ph=math.pi/2
def parts(A, x, t, wscale=1.0, decay=0.0):
    t=np.asarray(t)[...,None]; xc=x-L/2
    k,w,c=_modes(L,h,g); den=w**2-W**2
    B=-c*A*W**3*math.cos(ph)/den; C=c*A*W**2*w*math.sin(ph)/den
    forced=-c*A*W**4*np.sin(W*t+ph)/den
    s_dd=-A*W**2*np.sin(W*t[...,0]+ph)
    f = -(s_dd*xc + (forced*np.sin(k*xc)).sum(-1))/g
    ww = w.copy(); ww[0]*=wscale
    env = np.exp(-decay*t); env[..., 1:] = 1
    free1 = -((-B[0]*w[0]*np.sin(ww[0]*t[...,0]) + C[0]*w[0]*np.cos(ww[0]*t[...,0]))*env[...,0]*np.sin(k[0]*xc))/g
    freeh = -((-B[1:]*w[1:]*np.sin(w[1:]*t) + C[1:]*w[1:]*np.cos(w[1:]*t))*np.sin(k[1:]*xc)).sum(-1)/g
    return f, free1, freeh
for fn, A in [(a, float(b)) for a, b in zip(sys.argv[1::2], sys.argv[2::2])]:
    d=np.load(fn); t=d["t0"]; e=d["e0"]
    f, f1, fh = parts(A, 0.05, t)
    M=np.column_stack([f,f1,fh,np.ones_like(t)]); coef,*_=np.linalg.lstsq(M,e,rcond=None)
    res=e-M@coef; peak=abs(f+f1+fh).max()
    best=None
    for ws in np.linspace(0.97,1.01,81):
        for dec in np.linspace(0,0.3,31):
            f,f1,fh=parts(A,0.05,t,ws,dec)
            M2=np.column_stack([f,f1,fh,np.ones_like(t)]); c2,*_=np.linalg.lstsq(M2,e,rcond=None)
            r=np.sqrt(np.mean((e-M2@c2)**2))
            if best is None or r<best[0]: best=(r,ws,dec,c2)
    print(fn, "gains forced/free1/higher/offset", np.round(coef/[1,1,1,peak],3), "resid/peak", round(np.sqrt(np.mean(res**2))/peak,4),
          "| with free1 freq x", round(best[1],4), "decay", round(best[2],3), "/s gains", np.round(best[3][:3],3), "resid", round(best[0]/peak,4))

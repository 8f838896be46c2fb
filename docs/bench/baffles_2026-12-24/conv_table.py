"""The table on benchmarks.md ("Sixteenth round") from baffle_conv.py's .npz files: python conv_table.py DIR (old = HEAD 55e0124, new = the fluid behind a plate hidden, relax = new with the edge summation at 0.1)."""
import numpy as np
import sys
D = sys.argv[1] if len(sys.argv) > 1 else "."
print("| case | dx | revision | particles | wall (s) | centre of mass, last period (mm / dx) | consistency mean / p99 at 10 s | worst p99 (1 s samples) | gauge RMS from dx = 0.01 / range | left wall RMS from dx = 0.01 / range |")
print("|---|---|---|---|---|---|---|---|---|---|")
for c in ("baffle_d30", "baffle_d40"):
    for dx in ("0.04", "0.02", "0.01"):
        for r in ("old", "new", "relax"):
            z = np.load(f"{D}/{c}_{dx}_{r}.npz"); f = np.load(f"{D}/{c}_0.01_{r}.npz")
            T = z["t"][-1]; last = z["t"] > T - 1.5 - 1e-9
            com = z["com"][last].mean()
            def rms(key_t, key):
                t = np.linspace(0.5, T, 2000)
                a = np.interp(t, z[key_t], z[key]); b = np.interp(t, f[key_t], f[key])
                return np.sqrt(np.mean((a - b) ** 2)) / (b.max() - b.min())
            g = "-" if dx == "0.01" else f"{rms('gt','g'):.3f}"
            p = "-" if dx == "0.01" else f"{rms('pt','p'):.3f}"
            print(f"| {c} | {dx} | {dict(old='HEAD 55e0124', new='plate hides', relax='and edge summation 0.1')[r]} | {int(z['n'])} | {float(z['wall']):.0f} | {1000*com:+.2f} / {com/float(dx):+.3f} | "
                  f"{100*z['cmean'][-1]:.2f}% / {100*z['cp99'][-1]:.1f}% | {100*max(z['cp99']):.1f}% | {g} | {p} |")

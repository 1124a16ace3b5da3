"""L1 errors of the CSPH shock tube against the exact solution, and a figure.
Run after in.csph_shock_tube:  build/venv/bin/python plot_shock_tube.py [dump] [png]
The figure goes to out/ (ignored by git; the tracked shock_tube.png is the one the README shows)."""
import sys
from pathlib import Path

import numpy as np

from csph_vd3.exact.riemann import State, sample

dump = sys.argv[1] if len(sys.argv) > 1 else "dump.shock_tube"
png = Path(sys.argv[2] if len(sys.argv) > 2 else "out/shock_tube.png")
t = 0.2
d = np.loadtxt(dump, skiprows=9)
x, u, rho, p = d[:, 1], d[:, 3], d[:, 4], d[:, 5]
left, right = State(1.0, 0.0, 1.0), State(0.125, 0.0, 0.1)
win = (x > 0.0) & (x < 1.0)
ex = sample(x[win], t, left, right)
l1 = [np.mean(np.abs(q[win] - e)) for q, e in zip((rho, u, p), ex)]
print("L1 on [0,1] at t = 0.2: rho %.4g  u %.4g  p %.4g" % tuple(l1))

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

xs = np.linspace(0.0, 1.0, 2001)
es = sample(xs, t, left, right)
fig, ax = plt.subplots(1, 3, figsize=(13, 3.6))
for k, (q, name) in enumerate(zip((rho, u, p), ("density", "velocity", "pressure"))):
    ax[k].plot(x[win], q[win], ".", ms=2, label="CSPH")
    ax[k].plot(xs, es[k], "k-", lw=1, label="exact")
    ax[k].set_xlabel("x")
    ax[k].set_title(name)
ax[0].legend()
fig.tight_layout()
png.parent.mkdir(parents=True, exist_ok=True)
fig.savefig(png, dpi=90)

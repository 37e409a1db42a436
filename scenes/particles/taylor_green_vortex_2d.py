"""Writes taylor_green_vortex_2d.csv: the Taylor-Green vortex at t = 0 on the unit square,
50 particles a side (the example's default), each at a cell's centre with the exact
velocity and pressure there (U = 1, rho0 = 1):

    u = -cos(2 pi x) sin(2 pi y),  v = sin(2 pi x) cos(2 pi y),
    p = -(cos(4 pi x) + cos(4 pi y)) / 4.

The numbers are Python's shortest round-trip ones, as the example computes them in f64
(tests/suite/scene_files.rs checks the file's scene against the example's, bit for bit).

    python3 scenes/particles/taylor_green_vortex_2d.py [PARTICLES_PER_SIDE]
"""

import math
import pathlib
import sys

n = int(sys.argv[1]) if len(sys.argv) > 1 else 50
dp = 1.0 / n
k, k2 = 2.0 * math.pi, 4.0 * math.pi
rows = ["x,y,v:0,v:1,p"]
for i in range(n * n):
    x, y = (i % n + 0.5) * dp, (i // n + 0.5) * dp
    u = -1.0 * math.cos(k * x) * math.sin(k * y)
    v = 1.0 * math.sin(k * x) * math.cos(k * y)
    p = -1.0 * 1.0 * 1.0 * 1.0 * (math.cos(k2 * x) + math.cos(k2 * y)) / 4.0
    rows.append(",".join(repr(c) for c in (x, y, u, v, p)))
out = pathlib.Path(__file__).with_suffix(".csv")
out.write_text("\n".join(rows) + "\n")
print(f"{out}: {n * n} particles")

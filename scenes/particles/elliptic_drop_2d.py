"""Writes elliptic_drop_2d.csv: Monaghan's (1994) elliptic drop at t = 0 as
`elliptic_drop_2d` builds it at its defaults: a disc of radius R = 1 m, 40 particles
across the radius (the lattice points i dp within R, dp = R / 40), in the straining flow
u = -A0 x, v = A0 y (A0 = 100 /s) with its pressure p = rho0 A0^2 (R^2 - x^2 - y^2) / 2
(rho0 = 1000 kg/m^3). The numbers are computed as the example does, in f64, and written
as Python's shortest round-trip ones (tests/suite/scene_files.rs checks the file's scene
against the example's, bit for bit).

    python3 scenes/particles/elliptic_drop_2d.py [PARTICLES_PER_RADIUS]
"""

import math
import pathlib
import sys

per_radius = int(sys.argv[1]) if len(sys.argv) > 1 else 40
radius, a0, rho0 = 1.0, 100.0, 1000.0
dp = radius / per_radius
n = math.floor(radius / dp)
side = 2 * n + 1
tol = 1e-9 * dp
rows = ["x,y,v:0,v:1,p"]
for i in range(side * side):
    d = ((-n + i % side) * dp, (-n + i // side) * dp)
    r2 = d[0] * d[0] + d[1] * d[1]
    if math.sqrt(r2) <= radius + tol:
        p = 0.5 * rho0 * a0 * a0 * max(radius * radius - r2, 0.0)
        rows.append(",".join(repr(c) for c in (d[0], d[1], -a0 * d[0], a0 * d[1], p)))
out = pathlib.Path(__file__).with_suffix(".csv")
out.write_text("\n".join(rows) + "\n")
print(f"{out}: {len(rows) - 1} particles")

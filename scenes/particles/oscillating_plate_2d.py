"""Writes oscillating_plate_2d.csv: the plate of Gray, Monaghan & Swift (2001) as
`oscillating_plate_2d` builds it at its defaults: 0.2 m long, 0.02 m thick with 7
particles across (on its surfaces: spacing H / 6), a clamp 0.06 m long left of x = 0,
the free part started with the first bending mode's shape as a transverse velocity of
tip speed V_f c (V_f = 0.05, c the bulk sound speed; E = 2 MPa, nu = 0.3975,
rho = 1000 kg/m^3). The numbers are computed as the example does, in f64, and written as
Python's shortest round-trip ones (tests/suite/scene_files.rs checks the file's scene
against the example's).

    python3 scenes/particles/oscillating_plate_2d.py [VELOCITY_FACTOR]
"""

import math
import pathlib
import sys

vf = float(sys.argv[1]) if len(sys.argv) > 1 else 0.05
length, thickness, clamp, across = 0.2, 0.02, 0.06, 7
young, poisson, density = 2e6, 0.3975, 1000.0
dp = thickness / (across - 1)
clamp_cells = round(clamp / dp)
along = round(length / dp) + clamp_cells + 1
origin = (-(clamp_cells * dp), 0.0)
c = math.sqrt(young / (3.0 * (1.0 - 2.0 * poisson) * density))
kl = 1.875
k = kl / length


def f(x):
    kx = k * x
    return (math.sin(kl) + math.sinh(kl)) * (math.cos(kx) - math.cosh(kx)) - (
        math.cos(kl) + math.cosh(kl)
    ) * (math.sin(kx) - math.sinh(kx))


tip_speed = vf * c
rows = ["x,y,v:0,v:1"]
for i in range(along * across):
    x = origin[0] + (i % along) * dp
    y = origin[1] + (i // along) * dp
    vy = 0.0 if x <= 1e-9 * dp else tip_speed * (f(x) / f(length))
    rows.append(",".join(repr(v) for v in (x, y, 0.0, vy)))
out = pathlib.Path(__file__).with_suffix(".csv")
out.write_text("\n".join(rows) + "\n")
print(f"{out}: {along * across} particles, spacing {dp!r}")

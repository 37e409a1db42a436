"""Writes poiseuille_flow_2d.csv and pipe_flow_2d.csv: the fluid of the two open channels
at t = 0 (the examples' defaults: 20 particles across a channel of width W = 1, two
widths long, Re = U W / nu = 10 with U = 1), each particle at a cell's centre with the
examples' starting velocity and pressure:

    Poiseuille:  u = 4 U y (W - y) / W^2,  p = G (L - x),  G = 8 nu U / W^2;
    pipe:        u = U,                    p = G (L - x),  G = 8 nu (1.5 U) / W^2

(the pressure drop of the developed flow, whose peak is 1.5 U in the pipe). The numbers
are Python's shortest round-trip ones, computed as the examples compute them in f64
(tests/suite/scene_files.rs checks the files' scenes against the examples', bit for bit).

    python3 scenes/particles/open_channel_2d.py [PARTICLES_ACROSS]
"""

import pathlib
import sys

across = int(sys.argv[1]) if len(sys.argv) > 1 else 20
width, speed, reynolds, rho0 = 1.0, 1.0, 10.0, 1.0
dp = width / across
nx = round(2.0 * width / dp)
length = nx * dp
nu = speed * width / reynolds
here = pathlib.Path(__file__).parent
for name, peak, parabolic in [("poiseuille_flow_2d", speed, True), ("pipe_flow_2d", 1.5 * speed, False)]:
    g = 8.0 * nu * peak / (width * width) * rho0
    rows = ["x,y,v:0,v:1,p"]
    for j in range(across):
        for i in range(nx):
            x, y = (i + 0.5) * dp, (j + 0.5) * dp
            u = 4.0 * peak * y * (width - y) / (width * width) if parabolic else speed
            p = g * (length - min(max(x, 0.0), length))
            rows.append(",".join(repr(c) for c in (x, y, u, 0.0, p)))
    out = here / f"{name}.csv"
    out.write_text("\n".join(rows) + "\n")
    print(f"{out}: {across * nx} particles; inflow pressure G L = {g * (length - 0.0)!r}")

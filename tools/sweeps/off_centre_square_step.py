#!/usr/bin/env python3
"""Model sweep of the square step at a tooth crawl's end (docs/ENGINE-LOG.md,
session 30; src/regions/ring_band.cpp, square_step_off_centres).

The fine staircase (cells of 1) runs at height d above the ring to C = (0, d),
climbs the wall C M W of one coarse side a = 2 (M its midpoint, a vertex) and
runs on along the coarse cells' sides W F G G2 at height d + a. The half square
C W F is fanned from a centre X on the wall's midline (X = (t a, d + a/2);
t = 1/2 is the centred square step O) and the band between the lower chain
(-2, d) (-1, d) C X F G G2 and the ring is the best non-obtuse one, by the same
max-min program over lower and upper chains as the engine's, on ring points
either every 0.02 ("free") or only below the staircase vertices (the engine's
projections). The ring is the line through (0, 0) at the given slope. Printed:
the best smallest angle, -1 if the fan is obtuse, -2 if there is no band.
A model only: the engine has more candidates and a longer band around it.
Runs with the standard library alone: python3 tools/sweeps/off_centre_square_step.py
"""
import math


def angles(p, q, r):
    pts = [p, q, r]
    out = []
    for k in range(3):
        a, b, c = pts[k], pts[(k + 1) % 3], pts[(k + 2) % 3]
        ux, uy = b[0] - a[0], b[1] - a[1]
        vx, vy = c[0] - a[0], c[1] - a[1]
        out.append(math.degrees(math.atan2(abs(ux * vy - uy * vx), ux * vx + uy * vy)))
    return out


def score(t):
    a = angles(*t)
    return -1.0 if max(a) > 90 + 1e-9 else min(a)


def best_band(lower, upper):
    """Max-min triangulation of the strip between two chains (left to right),
    from (lower[0], upper[0]) to (lower[-1], upper[-1]); upper points may be
    skipped."""
    n_l, n_u = len(lower), len(upper)
    best = [[-2.0] * n_u for _ in range(n_l)]
    best[0][0] = 90.0
    for i in range(n_l):
        for j in range(n_u):
            v = best[i][j]
            if v < 0:
                continue
            if i + 1 < n_l:
                best[i + 1][j] = max(best[i + 1][j], min(v, score((lower[i], lower[i + 1], upper[j]))))
            for jj in range(j + 1, n_u):
                best[i][jj] = max(best[i][jj], min(v, score((upper[j], upper[jj], lower[i]))))
    return best[-1][-1]


def corner(d, slope_deg, t, free):
    a = 2.0
    s = math.tan(math.radians(slope_deg))
    C, M, W, F = (0, d), (0, d + 1), (0, d + 2), (2, d + 2)
    X = (t * a, d + a / 2)
    fan = min(score(tr) for tr in [(C, M, X), (M, W, X), (W, F, X)])
    if fan < 0:
        return -1.0
    lower = [(-2, d), (-1, d), C, X, F, (4, d + 2), (6, d + 2)]
    xs = [-2 + 0.02 * k for k in range(401)] if free else [-2, -1, 0, 2, 4, 6]
    return min(fan, best_band(lower, [(x, s * x) for x in xs]))


if __name__ == "__main__":
    print("| d / a | ring slope | centred, free | centred, projections | off-centre, free | off-centre, projections |")
    print("|---|---|---|---|---|---|")
    for slope in (-3, 0, 3, 6):
        for da in (0.3, 0.35, 0.4, 0.45, 0.5, 0.55, 0.6, 0.7, 0.8):
            d = da * 2.0
            row = [corner(d, slope, 0.5, True), corner(d, slope, 0.5, False)]
            row += [max(corner(d, slope, t, free) for t in (0.25, 0.3125, 0.375)) for free in (True, False)]
            print(f"| {da:.2f} | {slope} | " + " | ".join(f"{v:.2f}" for v in row) + " |")

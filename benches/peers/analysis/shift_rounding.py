#!/usr/bin/env python3
"""Rounding of the outboard pass's parallel-axis shift, two forms against exact rationals.

The shift moves a set of moments (mass m, first moment h, inertia I about a point, six
entries) by d: I += (2 d·h + m|d|²)E − d hᵀ − h dᵀ − m d dᵀ. faultline up to a51afbb
formed it as written ("old"); from 58530c6 as 2(d·g)E − d gᵀ − g dᵀ with g = h + (m/2) d
("new", 46 flops instead of 61). Both are evaluated in binary64 with the same operation
order as `Sym::shift` in crates/composite/src/outboard.rs and compared with the exact
result (fractions.Fraction of the same binary64 inputs); the error is the largest of the
six entries' errors relative to the largest exact entry, the worst of 3000 random sets
per case. Run: python3 benches/peers/analysis/shift_rounding.py (stdlib only, ~10 s).

Output at 58530c6 (seed 1):
  random          old 9.92e-15  new 5.54e-15
  centroid far    old 8.05e-15  new 4.26e-15
  near cancel     old 1.84e-15  new 4.29e-16
"""
import random
from fractions import Fraction as F


def old(m, h, d, i):
    s = 2 * (d[0] * h[0] + d[1] * h[1] + d[2] * h[2]) + m * (d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
    md = [d[k] * m for k in range(3)]
    off = lambda a, b: (d[a] * h[b] + h[a] * d[b]) + md[a] * d[b]
    return [i[0] + (s - off(0, 0)), i[1] + (s - off(1, 1)), i[2] + (s - off(2, 2)),
            i[3] - off(0, 1), i[4] - off(0, 2), i[5] - off(1, 2)]


def new(m, h, d, i):
    g = [h[k] + d[k] * (0.5 * m) for k in range(3)]
    s = 2 * (d[0] * g[0] + d[1] * g[1] + d[2] * g[2])
    off = lambda a, b: d[a] * g[b] + g[a] * d[b]
    diagonal = lambda a: 2 * (d[a] * g[a])
    return [i[0] + (s - diagonal(0)), i[1] + (s - diagonal(1)), i[2] + (s - diagonal(2)),
            i[3] - off(0, 1), i[4] - off(0, 2), i[5] - off(1, 2)]


def exact(m, h, d, i):
    m, h, d, i = F(m), [F(x) for x in h], [F(x) for x in d], [F(x) for x in i]
    s = 2 * sum(d[k] * h[k] for k in range(3)) + m * sum(d[k] * d[k] for k in range(3))
    off = lambda a, b: d[a] * h[b] + h[a] * d[b] + m * d[a] * d[b]
    return [i[0] + s - off(0, 0), i[1] + s - off(1, 1), i[2] + s - off(2, 2),
            i[3] - off(0, 1), i[4] - off(0, 2), i[5] - off(1, 2)]


def main():
    random.seed(1)
    for case in ["random", "centroid far", "near cancel"]:
        worst_old = worst_new = 0.0
        for _ in range(3000):
            m = random.uniform(0.1, 5)
            d = [random.uniform(-1, 1) for _ in range(3)]
            if case == "random":
                c = [random.uniform(-1, 1) for _ in range(3)]
            elif case == "centroid far":
                c = [random.uniform(-1, 1) + 1.0 for _ in range(3)]
            else:  # h ≈ −(m/2) d: g nearly cancels
                c = [-0.5 * x + random.uniform(-1e-3, 1e-3) for x in d]
            h = [m * x for x in c]
            i = [m * (c[(k + 1) % 3] ** 2 + c[(k + 2) % 3] ** 2) + 0.1 for k in range(3)]
            i += [-m * c[0] * c[1], -m * c[0] * c[2], -m * c[1] * c[2]]
            e = exact(m, h, d, i)
            scale = max(abs(float(x)) for x in e)
            err = lambda got: max(abs(float(F(got[k]) - e[k])) for k in range(6)) / scale
            worst_old = max(worst_old, err(old(m, h, d, i)))
            worst_new = max(worst_new, err(new(m, h, d, i)))
        print(f"  {case:15} old {worst_old:.2e}  new {worst_new:.2e}")


if __name__ == "__main__":
    main()

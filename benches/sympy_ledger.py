#!/usr/bin/env python3
"""The accuracy derivations of redimu's ledger, done with SymPy, for a timing comparison.

For the five skewed systems of NAL TM-296 and every number of failures m:
H from Table 2 with s = sin(alpha), c = cos(alpha); E_R(n,m)^2 = mean over the failure
sets of trace((H_S^T H_S)^-1), simplified to a rational function of u = sin^2(alpha);
its critical points in (0, 1) and the global minimisers. This is the part of
`redimu verify` that SymPy users would script; redimu also decides reliability, parity
and the other claims in the same run.

Run:  python3 benches/sympy_ledger.py        (needs sympy; not used by CI)
"""
import itertools
import time

import sympy as sp

s, c, u = sp.symbols("s c u", positive=True)
r2, r3, r5 = sp.sqrt(2), sp.sqrt(3), sp.sqrt(5)
cb, sb = (r5 - 1) / 4, sp.sqrt((5 + r5) / 8)
ch, sh = (1 + r5) / 4, sp.sqrt((5 - r5) / 8)

SYSTEMS = {
    "4S-1": [[1, 0, 0], [0, 1, 0], [0, 0, 1], [r2 / 2 * s, r2 / 2 * s, c]],
    "4S-2": [[-s, 0, c], [s / 2, -r3 / 2 * s, c], [s / 2, r3 / 2 * s, c], [0, 0, -1]],
    "4S-3": [[r2 / 2 * s, r2 / 2 * s, c], [-r2 / 2 * s, r2 / 2 * s, c],
             [-r2 / 2 * s, -r2 / 2 * s, c], [r2 / 2 * s, -r2 / 2 * s, c]],
    "5S": [[s, 0, c], [s * cb, s * sb, c], [-s * ch, s * sh, c],
           [-s * ch, -s * sh, c], [s * cb, -s * sb, c]],
    "6S": [[s, 0, c], [-s, 0, c], [c, s, 0], [c, -s, 0], [0, c, s], [0, c, -s]],
}


def to_u(expr):
    """An expression in s, c (even in both) as a reduced rational function of u."""
    e = sp.expand(expr)
    e = e.subs(c, sp.sqrt(1 - u)).subs(s, sp.sqrt(u))
    return sp.cancel(sp.together(sp.radsimp(sp.simplify(e))))


def main():
    start = time.perf_counter()
    for name, rows in SYSTEMS.items():
        H = sp.Matrix(rows)
        n = H.rows
        for m in range(0, n - 2):
            total = 0
            sets = list(itertools.combinations(range(n), m))
            for failed in sets:
                keep = [i for i in range(n) if i not in failed]
                G = (H.extract(keep, [0, 1, 2]).T * H.extract(keep, [0, 1, 2]))
                G = G.applyfunc(lambda x: sp.expand(x).subs(c**2, 1 - s**2))
                total += (G.adjugate().trace() / G.det())
            er2 = to_u(total / len(sets))
            num, _ = sp.fraction(sp.cancel(sp.diff(er2, u)))
            crit = [r for r in sp.Poly(num, u).real_roots() if 0 < r < 1] if num.has(u) else []
            vals = [(sp.nsimplify(r), sp.N(er2.subs(u, r))) for r in crit]
            best = min(vals, key=lambda v: v[1]) if vals else None
            print(f"{name} m={m}: E_R^2 = {er2}; minimiser u = {best[0] if best else '-'}")
    elapsed = time.perf_counter() - start
    print(f"elapsed: {elapsed:.2f} s")


if __name__ == "__main__":
    main()

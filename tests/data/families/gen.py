#!/usr/bin/env python3
"""Families like the floattol repro: N rational unit axes (2pr, 2qr, p²+q²−r²)/(p²+q²+r²),
p, q, r random of B/2 bits (seeded), turned about z by 2^J·α.

usage: gen.py N J [B=16] [SEED=1]  > FILE.toml
The turn is written by doubling: C1 = c²−s², S1 = 2sc, C_{k+1} = 2C_k²−1, S_{k+1} = 2S_kC_k
(J = 0: c, s themselves).
"""
import random
import sys
from fractions import Fraction


def turn(j):
    if j == 0:
        return "c", "s"
    cc, ss = "(c^2-s^2)", "(2*s*c)"
    for _ in range(j - 1):
        cc, ss = f"(2*{cc}^2-1)", f"(2*{ss}*{cc})"
    return cc, ss


def frac(x):
    return str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"


def main():
    n, j = int(sys.argv[1]), int(sys.argv[2])
    bits = int(sys.argv[3]) if len(sys.argv) > 3 else 16
    seed = int(sys.argv[4]) if len(sys.argv) > 4 else 1
    rng = random.Random(seed)
    cc, ss = turn(j)
    half = max(1, bits // 2)
    print(f"# {n} rational unit axes ({bits}-bit parameters) turned about z by 2^{j}·α")
    print(f"# (tests/data/families/gen.py {n} {j} {bits} {seed})")
    print(f'name = "turned {n} by 2^{j} alpha"')
    for i in range(n):
        while True:
            p, q, r = (rng.randrange(1, 1 << half) for _ in range(3))
            if rng.random() < 0.5:
                p = -p
            d = p * p + q * q + r * r
            a, b, z = (Fraction(2 * p * r, d), Fraction(2 * q * r, d),
                       Fraction(p * p + q * q - r * r, d))
            if a or b:
                break
        x = f"({frac(a)})*{cc} - ({frac(b)})*{ss}"
        y = f"({frac(a)})*{ss} + ({frac(b)})*{cc}"
        print("[[sensor]]")
        print(f'name = "s{i}"')
        print(f'axis = ["{x}", "{y}", "{frac(z)}"]')


main()

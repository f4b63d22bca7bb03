"""Rational unit axes turning about z by 2^J·α (docs/input.md syntax). Usage: gen.py N J"""
import random, sys
from fractions import Fraction as F

def circ(t):
    return (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)

MODE = int(sys.argv[3]) if len(sys.argv) > 3 else 0

def main():
    n, j = int(sys.argv[1]), int(sys.argv[2])
    random.seed(1)
    # cos/sin of 2^J·α by doubling from (c, s)
    cs, sn = "c", "s"
    for k in range(j):
        if k == 0:
            cs, sn = "(c^2-s^2)", "(2*s*c)"
        else:
            cs, sn = f"(2*{cs}^2-1)", f"(2*{sn}*{cs})"
    print(f"# {n} rational unit axes (16-bit parameters) turning with 2^{j}·α about z (scratch/gen.py {n} {j}, seed 1)")
    print(f'name = "rotating {n} by 2^{j} alpha"')
    for i in range(n):
        t = F(random.randint(1, 65535), 65536) if MODE else F(random.randint(1, 65535), random.randint(1, 65535))
        w = F(random.randint(1, 65535), 65536) if MODE == 1 else (F(1, 2) if MODE == 2 else F(random.randint(1, 65535), random.randint(1, 65535)))
        a, b = circ(t)
        ct, st = circ(w)  # tilt: (ct·a, ct·b, st) is unit
        a, b, z = ct * a, ct * b, st
        x = f"({a})*{cs} - ({b})*{sn}"
        y = f"({a})*{sn} + ({b})*{cs}"
        print("[[sensor]]")
        print(f'name = "s{i}"')
        print(f'axis = ["{x}", "{y}", "{z}"]')

main()

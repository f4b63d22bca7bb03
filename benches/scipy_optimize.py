#!/usr/bin/env python3
"""The search of `redimu optimize --objective er(m)`, written as a NumPy/SciPy user would,
for a timing comparison.

n unit axes a_j = x_j/|x_j|; E_R(n,m) = sqrt(mean over the m-failure sets F of
trace(G_F^-1)), G_F = sum over survivors of a a^T; the analytic gradient
d trace(G_F^-1)/d a_j = -2 G_F^-2 a_j, vectorised over the failure sets with NumPy
(batched inverse); scipy.optimize.minimize(method="L-BFGS-B") from 32 seeded random
starts, minimising ln E_R as redimu does.

Run:  python3 benches/scipy_optimize.py      (needs numpy and scipy; not used by CI)
"""
import itertools
import time

import numpy as np
from scipy.optimize import minimize


def make(n, m):
    sets = np.array(list(itertools.combinations(range(n), m)), dtype=int).reshape(-1, m)
    keep = np.ones((len(sets), n))
    for k, f in enumerate(sets):
        keep[k, f] = 0.0

    def f_and_grad(x):
        X = x.reshape(n, 3)
        r = np.linalg.norm(X, axis=1)
        A = X / r[:, None]
        outer = A[:, :, None] * A[:, None, :]            # n x 3 x 3
        G = np.einsum("kj,jab->kab", keep, outer)        # sets x 3 x 3
        K = np.linalg.inv(G)
        t = np.trace(K, axis1=1, axis2=2)
        er2 = t.mean()
        K2 = K @ K
        # d er2 / d a_j = -(2/N) sum_{F not containing j} K_F^2 a_j
        M = np.einsum("kj,kab->jab", keep, K2)
        ga = -2.0 / len(sets) * np.einsum("jab,jb->ja", M, A)
        gx = (ga - np.sum(ga * A, axis=1)[:, None] * A) / r[:, None]
        # minimise ln E_R = ln(er2)/2
        return 0.5 * np.log(er2), (0.5 / er2 * gx).ravel()

    return f_and_grad


def search(n, m, starts=32, seed=1):
    fg = make(n, m)
    rng = np.random.default_rng(seed)
    best = np.inf
    for _ in range(starts):
        x0 = rng.normal(size=3 * n)
        res = minimize(fg, x0, jac=True, method="L-BFGS-B", options={"maxiter": 300})
        best = min(best, np.exp(res.fun))
    return best


for n, m in [(6, 1), (10, 2)]:
    t = time.perf_counter()
    v = search(n, m)
    dt = time.perf_counter() - t
    print(f"n = {n}, er({m}), 32 starts: best {v:.9f} in {dt * 1e3:.1f} ms")

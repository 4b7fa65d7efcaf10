"""Peer benchmark: the 8-state roll + filter SDE of p2 eq 20 (Euler-Maruyama, dt = 0.001 s),
compiled with numba, one path at a time in a plain loop (the way a numba user would write it).
Prints `RESULT <path-steps per second>`. Run by `cargo xtask bench --peers` when numba
imports; the same model and sizes as sde_ensemble.py."""
import math
import sys
import time

import numba
import numpy as np

ALPHA = np.array([0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140])
K = 0.0459
BETA1, BETA3, OMEGA0, GM = 3.64e-3, 4.25, 2 * math.pi / 25.1, 1.965
GAMMA = np.array([1.0, -0.35, 0.05, -0.003, 0.0001])
RHO = np.array([0.35, 0.02, -0.01, 1e-3, -1e-4, 1e-5, -1e-6, 1e-7, -1e-8, 1e-9, -1e-10, 1e-11])


@numba.njit(cache=False)
def run(paths, steps, dt, seed, alpha, gamma, rho):
    np.random.seed(seed)
    w2 = OMEGA0 * OMEGA0
    kick = K * math.sqrt(math.pi) * math.sqrt(dt)
    out = np.zeros(paths)
    x = np.zeros(8)
    new = np.zeros(8)
    for p in range(paths):
        x[:] = 0.0
        x[0] = math.radians(5.0)
        for _ in range(steps):
            phi, phid, y = x[0], x[1], x[2]
            p2 = phi * phi
            gz = phi * (gamma[0] + p2 * (gamma[1] + p2 * (gamma[2] + p2 * (gamma[3] + p2 * gamma[4]))))
            dgm = 0.0
            for c in rho[::-1]:
                dgm = dgm * y + c
            dgm *= y
            acc = -(BETA1 * phid + BETA3 * phid ** 3 + w2 * gz) - w2 / GM * dgm * phi
            new[0] = x[0] + phid * dt
            new[1] = x[1] + acc * dt
            for i in range(6):
                nxt = x[3 + i] if i < 5 else 0.0
                new[2 + i] = x[2 + i] + (nxt - alpha[i] * y) * dt
            new[4] += kick * np.random.standard_normal()
            x[:] = new
        out[p] = x[0]
    return out


def main():
    paths, steps = 1000, 2000
    run(2, 10, 0.001, 1, ALPHA, GAMMA, RHO)  # compile
    t = time.perf_counter()
    run(paths, steps, 0.001, 1, ALPHA, GAMMA, RHO)
    elapsed = time.perf_counter() - t
    print(f"RESULT {paths * steps / elapsed:.6e}")


if __name__ == "__main__":
    sys.exit(main())

"""Peer benchmark: the 8-state roll + filter SDE of p2 eq 20 (Euler-Maruyama, dt = 0.001 s),
compiled with numba as a careful numba user writes it: fastmath, the state in scalar locals,
Horner's rule unrolled by numba over a tuple, the normals drawn in blocks per path (no
allocation per step), and roll observed every 20 steps (sums of phi^k, k = 0..6), as the
product's ensemble does. One thread, one path at a time.
Prints `RESULT <path-steps per second>`. Run by `cargo xtask bench --peers` when numba imports;
the same model as benches/peers/sde_ensemble.py and xtask's bench system."""
import math
import sys
import time

import numba
import numpy as np

ALPHA = (0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140)
K = 0.0459
BETA1, BETA3, OMEGA0, GM = 3.64e-3, 4.25, 2 * math.pi / 25.1, 1.965
GAMMA = (1.0, -0.35, 0.05, -0.003, 0.0001)
RHO = (0.35, 0.02, -0.01, 1e-3, -1e-4, 1e-5, -1e-6, 1e-7, -1e-8, 1e-9, -1e-10, 1e-11)
RHO_REVERSED = tuple(reversed(RHO))
BLOCK = 4000  # normals drawn at once per path
EVERY = 20  # steps between observations


@numba.njit(fastmath=True, cache=False)
def run(paths, steps, dt, seed):
    np.random.seed(seed)
    a0, a1, a2, a3, a4, a5 = ALPHA
    g0, g1, g2, g3, g4 = GAMMA
    w2 = OMEGA0 * OMEGA0
    k_gm = w2 / GM
    kick = K * math.sqrt(math.pi) * math.sqrt(dt)
    sums = np.zeros(7)
    z = np.empty(BLOCK)
    for _ in range(paths):
        x0, x1, x2, x3, x4, x5, x6, x7 = math.radians(5.0), 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
        done = 0
        while done < steps:
            n = min(BLOCK, steps - done)
            z[:n] = np.random.standard_normal(n)
            for j in range(n):
                p2 = x0 * x0
                gz = x0 * (g0 + p2 * (g1 + p2 * (g2 + p2 * (g3 + p2 * g4))))
                dgm = 0.0
                for c in RHO_REVERSED:
                    dgm = dgm * x2 + c
                dgm *= x2
                acc = -(BETA1 * x1 + BETA3 * x1 * x1 * x1 + w2 * gz) - k_gm * dgm * x0
                n0 = x0 + x1 * dt
                n1 = x1 + acc * dt
                n2 = x2 + (x3 - a0 * x2) * dt
                n3 = x3 + (x4 - a1 * x2) * dt
                n4 = x4 + (x5 - a2 * x2) * dt + kick * z[j]
                n5 = x5 + (x6 - a3 * x2) * dt
                n6 = x6 + (x7 - a4 * x2) * dt
                n7 = x7 - a5 * x2 * dt
                x0, x1, x2, x3, x4, x5, x6, x7 = n0, n1, n2, n3, n4, n5, n6, n7
                if (done + j + 1) % EVERY == 0:
                    v = 1.0
                    for k in range(7):
                        sums[k] += v
                        v *= x0
            done += n
    return sums


def main():
    paths, steps = 200, 120_000
    run(2, 100, 0.001, 1)  # compile
    best = math.inf
    for _ in range(3):
        t = time.perf_counter()
        run(paths, steps, 0.001, 1)
        best = min(best, time.perf_counter() - t)
    print(f"RESULT {paths * steps / best:.6e}")


if __name__ == "__main__":
    sys.exit(main())

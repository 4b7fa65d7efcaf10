"""Peer benchmark: the 8-state roll + filter SDE of p2 eq 20 (Euler-Maruyama, dt = 0.001 s),
written plainly with numpy, vectorised over paths. Prints `RESULT <path-steps per second>`.
Run by `cargo xtask bench --peers`; the same model as benches/benches/ship.rs."""
import math
import sys
import time

import numpy as np

ALPHA = np.array([0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140])
K = 0.0459
BETA1, BETA3, OMEGA0, GM = 3.64e-3, 4.25, 2 * math.pi / 25.1, 1.965
GAMMA = [1.0, -0.35, 0.05, -0.003, 0.0001]
RHO = [0.35, 0.02, -0.01, 1e-3, -1e-4, 1e-5, -1e-6, 1e-7, -1e-8, 1e-9, -1e-10, 1e-11]


def run(paths, steps, dt=0.001, seed=1):
    rng = np.random.default_rng(seed)
    x = np.zeros((8, paths))
    x[0] = math.radians(5.0)
    w2 = OMEGA0 * OMEGA0
    kick = K * math.sqrt(math.pi) * math.sqrt(dt)
    for _ in range(steps):
        phi, phid, y = x[0], x[1], x[2]
        p2 = phi * phi
        gz = phi * (GAMMA[0] + p2 * (GAMMA[1] + p2 * (GAMMA[2] + p2 * (GAMMA[3] + p2 * GAMMA[4]))))
        dgm = np.zeros(paths)
        for c in reversed(RHO):
            dgm = dgm * y + c
        dgm *= y
        acc = -(BETA1 * phid + BETA3 * phid ** 3 + w2 * gz) - w2 / GM * dgm * phi
        new = x.copy()
        new[0] += phid * dt
        new[1] += acc * dt
        for i in range(6):
            nxt = x[3 + i] if i < 5 else 0.0
            new[2 + i] += (nxt - ALPHA[i] * y) * dt
        new[4] += kick * rng.standard_normal(paths)
        x = new
    return x


def main():
    paths, steps = 1000, 2000
    run(paths, 10)
    t = time.perf_counter()
    run(paths, steps)
    elapsed = time.perf_counter() - t
    print(f"RESULT {paths * steps / elapsed:.6e}")


if __name__ == "__main__":
    sys.exit(main())

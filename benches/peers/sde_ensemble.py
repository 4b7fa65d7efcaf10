"""Peer benchmark: the 8-state roll + filter SDE of p2 eq 20 (Euler-Maruyama, dt = 0.001 s),
in numpy as a careful numpy user writes it: vectorised over 10 000 paths, the state in one
preallocated (8, paths) array updated in place, normals drawn in blocks of steps, and roll
observed every 20 steps (sums of phi^k, k = 0..6), as the product's ensemble does. One thread.
Prints `RESULT <path-steps per second>`. Run by `cargo xtask bench --peers`; the same model as
benches/peers/sde_ensemble_numba.py and xtask's bench system."""
import math
import sys
import time

import numpy as np

ALPHA = [0.828, 0.935, 0.424, 0.227, 0.0490, 0.0140]
K = 0.0459
BETA1, BETA3, OMEGA0, GM = 3.64e-3, 4.25, 2 * math.pi / 25.1, 1.965
GAMMA = [1.0, -0.35, 0.05, -0.003, 0.0001]
RHO = [0.35, 0.02, -0.01, 1e-3, -1e-4, 1e-5, -1e-6, 1e-7, -1e-8, 1e-9, -1e-10, 1e-11]
BLOCK = 100  # steps of normals drawn at once
EVERY = 20  # steps between observations


def run(paths, steps, dt=0.001, seed=1):
    rng = np.random.default_rng(seed)
    x = np.zeros((8, paths))
    x[0] = math.radians(5.0)
    w2 = OMEGA0 * OMEGA0
    kick = K * math.sqrt(math.pi) * math.sqrt(dt)
    p2, gz, dgm, acc, tmp, tmp2, y = (np.empty(paths) for _ in range(7))
    sums = np.zeros(7)
    z = np.empty((BLOCK, paths))
    phi, phid = x[0], x[1]  # views
    for step in range(steps):
        if step % BLOCK == 0:
            rng.standard_normal(out=z)
            z *= kick
        y[:] = x[2]
        np.multiply(phi, phi, out=p2)
        # gz = phi (g0 + p2 (g1 + p2 (g2 + p2 (g3 + p2 g4)))), Horner in place
        np.multiply(p2, GAMMA[4], out=gz)
        for c in (GAMMA[3], GAMMA[2], GAMMA[1]):
            gz += c
            gz *= p2
        gz += GAMMA[0]
        gz *= phi
        # dgm = y * sum rho_i y^i, Horner in place
        dgm.fill(RHO[-1])
        for c in reversed(RHO[:-1]):
            dgm *= y
            dgm += c
        dgm *= y
        # acc dt = -(b1 phid + b3 phid^3 + w2 gz + w2/GM dgm phi) dt
        np.multiply(phid, phid, out=acc)
        acc *= BETA3
        acc += BETA1
        acc *= phid
        np.multiply(gz, w2, out=tmp)
        acc += tmp
        np.multiply(dgm, w2 / GM, out=tmp)
        tmp *= phi
        acc += tmp
        acc *= -dt
        # the filter rows in increasing order read the next row before it moves
        for i in range(6):
            np.multiply(y, -ALPHA[i] * dt, out=tmp)
            if i < 5:
                np.multiply(x[3 + i], dt, out=tmp2)
                tmp += tmp2
            x[2 + i] += tmp
        x[4] += z[step % BLOCK]
        np.multiply(phid, dt, out=tmp)
        phi += tmp
        phid += acc
        if (step + 1) % EVERY == 0:
            np.multiply(phi, phi, out=p2)
            sums[0] += paths
            sums[1] += phi.sum()
            sums[2] += p2.sum()
            np.multiply(p2, phi, out=tmp)
            sums[3] += tmp.sum()
            tmp *= phi
            sums[4] += tmp.sum()
            tmp *= phi
            sums[5] += tmp.sum()
            tmp *= phi
            sums[6] += tmp.sum()
    return sums


def main():
    paths, steps = 10_000, 600
    run(paths, 10)
    best = math.inf
    for _ in range(3):
        t = time.perf_counter()
        run(paths, steps)
        best = min(best, time.perf_counter() - t)
    print(f"RESULT {paths * steps / best:.6e}")


if __name__ == "__main__":
    sys.exit(main())

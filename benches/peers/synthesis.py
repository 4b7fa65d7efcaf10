"""Peer benchmark: a 3-hour record at 20 Hz (216 000 samples) from 1000 components on the FFT
grid, by numpy's inverse real FFT. Prints `RESULT <seconds>`. Run by `cargo xtask bench
--peers`; the same work as benches/benches/synth.rs (superposition_fft)."""
import math
import sys
import time

import numpy as np


def synthesise(n_samples, dt, components, seed=1):
    rng = np.random.default_rng(seed)
    n = 1 << (n_samples - 1).bit_length()
    lines = rng.integers(1, n // 2, size=components)
    amp = rng.random(components) * 0.1
    phase = rng.uniform(-math.pi, math.pi, size=components)
    spec = np.zeros(n // 2 + 1, dtype=complex)
    np.add.at(spec, lines, amp * np.exp(1j * phase))
    # irfft(c) = (1/n) Σ (c_k e^{2πikj/n} + conj): scale to Σ A cos(ω t + ε).
    return np.fft.irfft(spec, n)[:n_samples] * n / 2.0


def main():
    samples, dt = 216_000, 0.05
    synthesise(samples, dt, 1000)
    best = float("inf")
    for _ in range(5):
        t = time.perf_counter()
        synthesise(samples, dt, 1000)
        best = min(best, time.perf_counter() - t)
    print(f"RESULT {best:.6e}")


if __name__ == "__main__":
    sys.exit(main())

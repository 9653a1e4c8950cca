#!/usr/bin/env python3
"""The steady (permanent-form) water wave of height H and period T in depth d, to all orders:
the stream-function method of Rienecker & Fenton (1981, J. Fluid Mech. 104), with zero mean
mass flux (Stokes' second definition of the celerity: the wave in a closed flume).

    scripts/stream_function_wave.py DEPTH PERIOD HEIGHT     (metres, seconds)

prints the wavenumber (and the linear one), the crest and trough about the still level, and
the Fourier amplitudes a_n of the surface, eta = d + sum a_n cos(n k x). Used for the
reference values of tests/validation/test_wavemaker_validation.cpp (docs/waves.md).

In the frame moving with the wave, psi = B0 z + sum_j B_j sinh(j k z) / cosh(j k d) cos(j k x),
z from the bed; at N + 1 points over half a wavelength the surface is a streamline
(psi = -Q) with constant Bernoulli sum R; the mean depth is d, crest minus trough is H, and
Q = c d (no mean mass flux in the laboratory frame), c = 2 pi / (k T). Newton's method, the
height raised in steps from a small linear wave.
"""
import sys

import numpy as np

G = 9.81


def solve(d, period, height, n=24, steps=30):
    w = 2 * np.pi / period
    k0 = max(w * w / G, w / np.sqrt(G * d))   # Newton on w^2 = g k tanh(k d), from above
    for _ in range(100):
        f = G * k0 * np.tanh(k0 * d) - w * w
        k0 -= f / (G * np.tanh(k0 * d) + G * k0 * d / np.cosh(k0 * d) ** 2)
    m = np.arange(n + 1)
    j = np.arange(1, n + 1)

    def unpack(v):
        return v[0], v[1:n + 2], v[n + 2:2 * n + 2], v[2 * n + 2], v[2 * n + 3], v[2 * n + 4]

    def residual(v, h):
        k, eta, b, b0, q, r = unpack(v)
        x = m * np.pi / (k * n)
        kz, kx = np.outer(eta, j) * k, np.outer(x, j) * k
        ch = np.cosh(j * k * d)
        s, c = np.sinh(kz) / ch, np.cosh(kz) / ch
        psi = b0 * eta + (s * np.cos(kx)) @ b
        u = b0 + (c * np.cos(kx)) @ (b * j * k)
        vv = (s * np.sin(kx)) @ (b * j * k)
        mean = (0.5 * eta[0] + eta[1:-1].sum() + 0.5 * eta[-1]) / n - d
        return np.concatenate([psi + q, 0.5 * (u * u + vv * vv) + G * eta - r,
                               [mean, eta[0] - eta[-1] - h, q - 2 * np.pi / (k * period) * d]])

    c0 = w / k0
    v = np.concatenate([[k0], np.full(n + 1, d), np.zeros(n), [-c0, c0 * d, 0.5 * c0 * c0 + G * d]])
    for h in np.linspace(height / steps, height, steps):
        for _ in range(40):
            r = residual(v, h)
            jac = np.empty((len(r), len(v)))
            for i in range(len(v)):
                dv = np.zeros_like(v)
                dv[i] = 1e-7 * max(1.0, abs(v[i]))
                jac[:, i] = (residual(v + dv, h) - r) / dv[i]
            step = np.linalg.lstsq(jac, -r, rcond=None)[0]
            v += step
            if np.abs(step).max() < 1e-12:
                break
    k, eta, *_ = unpack(v)
    wgt = np.ones(n + 1)
    wgt[0] = wgt[-1] = 0.5
    amps = [2 / n * np.sum(wgt * (eta - d) * np.cos(p * np.pi * m / n)) for p in range(1, 5)]
    return k, k0, eta[0] - d, eta[-1] - d, amps, np.abs(residual(v, height)).max()


def main():
    if len(sys.argv) != 4:
        sys.exit("usage: stream_function_wave.py DEPTH PERIOD HEIGHT (m, s, m)")
    try:
        d, period, height = (float(a) for a in sys.argv[1:])
    except ValueError:
        sys.exit("stream_function_wave.py: DEPTH, PERIOD and HEIGHT must be numbers (got " + " ".join(sys.argv[1:]) + ")")
    if not (d > 0 and period > 0 and height > 0):
        sys.exit("stream_function_wave.py: DEPTH, PERIOD and HEIGHT must be positive")
    k, k0, crest, trough, amps, res = solve(d, period, height)
    if not np.isfinite(res) or res > 1e-9:
        sys.exit(f"stream_function_wave.py: Newton did not converge (residual {res:.1e}): the wave may be "
                 "beyond the highest one, or need smaller height steps")
    print(f"k = {k:.4f} rad/m (linear {k0:.4f}, {100 * (k / k0 - 1):+.2f} %), wavelength {2 * np.pi / k:.4f} m")
    print(f"crest {crest:.5f} m, trough {trough:.5f} m about the still level; residual {res:.1e}")
    for p, a in enumerate(amps, 1):
        extra = f"   2 a_1 / H = {2 * a / height:.4f}" if p == 1 else ""
        print(f"a_{p} = {a:.4e} m{extra}")


if __name__ == "__main__":
    main()

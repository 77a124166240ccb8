"""Derivatives over arrays against the evaluation: ``model.derivatives(..., wrt="inputs")``
and ``wrt="all"`` against ``model.evaluate`` on the same 1e5 random points (``sx`` in
-0.5..1, ``alpha`` in -0.3..0.3 rad, the report's tyre at 1000 lb and 25 ft/s), one thread,
best of 5. The evaluation runs the detected SIMD kernel; the derivatives run the scalar
dual-number kernel point by point.

    python benches/python/derivatives.py
"""

from __future__ import annotations

import time

import numpy as np

import tiretrac as tt


def best(f, repeat: int = 5) -> float:
    b = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        b = min(b, time.perf_counter() - t)
    return b


def main() -> None:
    n = 100_000
    rng = np.random.default_rng(0)
    sx = rng.uniform(-0.5, 1.0, n)
    alpha = rng.uniform(-0.3, 0.3, n)
    print(f"{n} points, one thread, ns per point (ratio to evaluate)")
    for name in tt.MODEL_NAMES:
        m = tt.model(name, tt.TireParams.fr70_14())
        e = best(lambda: m.evaluate(sx=sx, alpha=alpha, fz=1000.0, v=25.0, threads=1))
        di = best(lambda: m.derivatives(sx, alpha, 1000.0, 25.0, wrt="inputs", threads=1))
        da = best(lambda: m.derivatives(sx, alpha, 1000.0, 25.0, wrt="all", threads=1))
        print(f"{name:<11} evaluate {e / n * 1e9:6.1f}  inputs {di / n * 1e9:7.1f} "
              f"({di / e:4.1f}x)  all {da / n * 1e9:7.1f} ({da / e:4.1f}x)")


if __name__ == "__main__":
    main()

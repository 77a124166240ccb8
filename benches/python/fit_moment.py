"""Moment fits against forces fits on the same combined-slip data.

Synthetic rig data (``crates/tiretrac-py/tests/synthetic_rig.py``, ``programme``: a Magic
Formula tyre, combined slip, 1 % noise): 4 loads x 6 slip angles x 40-point slip sweeps.
Each model with an aligning moment is fitted to ``fx, fy`` and to ``mz`` with the
defaults; prints the best of three CPU times (this process; ``RAYON_NUM_THREADS=1`` for
one thread), Jacobians and evaluations of the best run, and the ratio.

    python benches/python/fit_moment.py
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "crates/tiretrac-py/tests"))
from synthetic_rig import programme  # noqa: E402

import tiretrac as tt  # noqa: E402
from tiretrac import fitting  # noqa: E402


def best_cpu(data: fitting.FitData, model: str, channels: list[str]):
    best, result = float("inf"), None
    for _ in range(3):
        t = time.process_time()
        result = tt.fit(data, model, channels=channels)
        best = min(best, time.process_time() - t)
    return best, result


def main() -> None:
    c = programme(loads=(1000.0, 2500.0, 4000.0, 5500.0), alphas_deg=(0, 1, 2, 4, 6, 8),
                  sweep_points=40, transition_points=0)
    keys = ("sx", "alpha", "fz", "v", "fx", "fy", "mz")
    data = fitting.from_arrays(**{k: c[k] for k in keys})
    models = [m for m, cls in tt.MODELS.items() if cls(data.units.tire()).has_aligning_moment]
    print(f"{len(data)} rows; best of 3 CPU seconds")
    print(f"{'model':<11} {'fx,fy s':>8} {'J':>3} {'mz s':>6} {'J':>3} {'ratio':>6}")
    totals = [0.0, 0.0]
    for m in models:
        tf, rf = best_cpu(data, m, ["fx", "fy"])
        tm, rm = best_cpu(data, m, ["mz"])
        totals[0] += tf
        totals[1] += tm
        print(f"{m:<11} {tf:>8.2f} {rf.iterations:>3} {tm:>6.2f} {rm.iterations:>3} "
              f"{tm / tf:>6.1f}")
    print(f"{'all':<11} {totals[0]:>8.2f} {'':>3} {totals[1]:>6.2f} {'':>3} "
          f"{totals[1] / totals[0]:>6.1f}")


if __name__ == "__main__":
    main()

"""Operating-range fits of a whole test programme: ``tt.fit(data, model,
operating_range=True)`` on every row and on the default subsample.

Synthetic rig data (``crates/tiretrac-py/tests/synthetic_rig.py``, ``steady_programme``:
a Magic Formula tyre with load, pressure and camber sensitivities, 0.5 % noise): 5 loads
x 3 pressures x 3 cambers, a 1201-point cornering sweep and three 601-point drive/brake
sweeps each (135 180 rows). Prints wall and CPU seconds, the rows the optimiser used,
Jacobians, and the mean per-group nRMSE of ``fx``, ``fy``.

    python benches/python/fit_range.py [max_rows] [model ...]
"""

from __future__ import annotations

import math
import os
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "crates/tiretrac-py/tests"))
from synthetic_rig import steady_programme  # noqa: E402

import tiretrac as tt  # noqa: E402
from tiretrac import fitting  # noqa: E402


def main(max_rows: int, models: list[str]) -> None:
    c = steady_programme(
        loads=(1000.0, 2000.0, 3000.0, 4000.0, 5500.0),
        pressures=(180e3, 220e3, 260e3),
        cambers=tuple(math.radians(g) for g in (0.0, 2.0, 4.0)),
        alpha_points=1201,
        slip_points=601,
    )
    keys = ("sx", "alpha", "fz", "v", "fx", "fy", "camber", "pressure")
    data = fitting.from_arrays(**{k: c[k] for k in keys})
    print(f"{len(data)} rows; max_rows={max_rows}")
    print(f"{'model':<11} {'wall s':>7} {'CPU s':>7} {'rows':>7} {'J':>3} "
          f"{'free':>4} {'fx':>7} {'fy':>7}")
    for m in models:
        t, c0 = time.perf_counter(), os.times()
        f = tt.fit(data, m, operating_range=True, max_rows=max_rows)
        c1 = os.times()
        cpu = c1.user - c0.user + c1.system - c0.system
        e = f.mean_group_nrmse
        print(f"{m:<11} {time.perf_counter() - t:>7.1f} {cpu:>7.1f} {f.rows_fitted:>7} "
              f"{f.iterations:>3} {len(f.free):>4} {e['fx']:>7.4f} {e['fy']:>7.4f}")


if __name__ == "__main__":
    rows = int(sys.argv[1]) if len(sys.argv) > 1 else 50_000
    main(rows, sys.argv[2:] or list(tt.MODEL_NAMES))

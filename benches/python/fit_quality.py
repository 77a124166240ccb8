"""Quality of the operating-range fit on a published Magic Formula 6.1 tyre, in the
figures a fit to a whole test programme is judged by: per load x pressure x camber
group, the nRMSE (RMSE over the group's measured range) of ``Fy`` on the cornering sweep
and of ``Fx`` and ``Fy`` on the drive/brake sweeps, averaged over the groups; then fitted
without one level (the middle pressure, the middle or the largest camber) and evaluated
on it.

Data: ``crates/tiretrac-py/tests/mf61.py``, the MFeval sample MF 6.1 tyre (255/55 R20
size, 6752 N, 260 kPa) swept at 4 loads x 3 pressures x 3 cambers (0, 2, 4 deg): a
cornering sweep of ``alpha_points`` and drive/brake sweeps of ``slip_points`` at 0, -3,
-6 deg, 0.5 % noise, ISO frame read with ``convention="iso8855"``. The noise alone gives
an nRMSE of about 0.005.

    python benches/python/fit_quality.py [alpha_points slip_points] [model ...]
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "crates/tiretrac-py/tests"))
import mf61  # noqa: E402
from mf61 import figures, rig_data  # noqa: E402

import tiretrac as tt  # noqa: E402


def row(label: str, d: dict[str, float]) -> str:
    return f"{label:<22}" + "".join(f"{v:>13.4f}" for v in d.values())


def main(alpha_points: int, slip_points: int, models: list[str]) -> None:
    c = mf61.programme(alpha_points=alpha_points, slip_points=slip_points)
    everything = np.arange(len(c["fx"]))
    print(f"{len(everything)} rows; targets 0.020, 0.029, 0.053; held-out within 1.25x")
    print(f"{'':<22}{'corner fy':>13}{'combined fx':>13}{'combined fy':>13}")
    for m in models:
        t = time.perf_counter()
        f = tt.fit(rig_data(c, everything), m, operating_range=True)
        wall = time.perf_counter() - t
        print(f"{m} ({len(f.free)} free, {wall:.1f} s)")
        print(row("  in sample", figures(f, c, everything)))
        for level, held_id, name in (("pressure_level", 1, "260 kPa"),
                                     ("camber_level", 1, "2 deg"),
                                     ("camber_level", 2, "4 deg")):
            held = c[level] == held_id
            train, test = np.flatnonzero(~held), np.flatnonzero(held)
            g = tt.fit(rig_data(c, train), m, operating_range=True)
            inside, outside = figures(g, c, train), figures(g, c, test)
            print(row(f"  {name}: fitted", inside))
            print(row(f"  {name}: held out", outside)
                  + "   ratio " + " ".join(f"{outside[k] / inside[k]:.2f}" for k in inside))


if __name__ == "__main__":
    args = sys.argv[1:]
    points = [int(a) for a in args if a.isdigit()]
    names = [a for a in args if not a.isdigit()]
    main(*(points or [241, 121])[:2], names or list(tt.MODEL_NAMES))

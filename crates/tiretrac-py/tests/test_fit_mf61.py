"""The operating-range fit on the programme of a published Magic Formula 6.1 tyre
(``mf61``: the MFeval sample property file, with load, pressure and camber terms and a
longitudinal force offset ``p_Vx1``), read in the ISO frame as a user's rig file would be;
and the Magic Formula implementation itself, against the meaning of its coefficients."""

from __future__ import annotations

import math

import mf61
import numpy as np
import pytest

import tiretrac as tt


def test_mf61_slopes_and_offsets_are_those_its_coefficients_define() -> None:
    """At the nominal load and pressure, zero camber: ``dFx/dkappa`` at the shifted zero
    is ``K_x = p_Kx1 Fz0`` (the longitudinal slip stiffness), ``dFy/dalpha`` is
    ``K_y = p_Ky1 Fz0 sin(p_Ky4 atan(1 / p_Ky2))``, and ``Fx`` at that zero is
    ``S_Vx = p_Vx1 Fz0``; central differences of the implementation, to 1e-6."""
    p, f0 = mf61.P, mf61.FNOMIN
    h = 1e-7
    k0 = -p["PHX1"]
    dfx = (mf61.forces(k0 + h, 0.0, f0)[0] - mf61.forces(k0 - h, 0.0, f0)[0]) / (2 * h)
    assert dfx == pytest.approx(p["PKX1"] * f0, rel=1e-6)
    assert mf61.forces(k0, 0.0, f0)[0] == pytest.approx(p["PVX1"] * f0, rel=1e-9)
    a0 = -p["PHY1"]
    dfy = (mf61.forces(0.0, a0 + h, f0)[1] - mf61.forces(0.0, a0 - h, f0)[1]) / (2 * h)
    ky = p["PKY1"] * f0 * math.sin(p["PKY4"] * math.atan(1.0 / p["PKY2"]))
    # d tan(alpha) / d alpha at a0 = 1 + tan^2 a0
    assert dfy == pytest.approx(ky * (1.0 + math.tan(a0) ** 2), rel=1e-6)


@pytest.fixture(scope="module")
def columns() -> dict[str, np.ndarray]:
    return mf61.programme(alpha_points=61, slip_points=41, seed=5)


def mean_group_nrmse(fit, c, rows) -> dict[str, float]:
    """Mean over the programme's load x pressure x camber groups among ``rows`` of the
    prediction's RMSE over the group's measured range, per force."""
    data = mf61.rig_data(c, rows)
    pred = fit.predict(data)
    keys = np.stack([c[k][rows] for k in mf61.LEVELS], axis=1)
    out = {}
    for ch in ("fx", "fy"):
        y, e = data.channel(ch), []
        for key in np.unique(keys, axis=0):
            g = np.all(keys == key, axis=1)
            e.append(np.sqrt(np.mean((pred[ch][g] - y[g]) ** 2)) / np.ptp(y[g]))
        out[ch] = float(np.mean(e))
    return out


def test_rolling_resistance_takes_up_the_longitudinal_offset(columns) -> None:
    """The MF 6.1 tyre's ``Fx`` at zero slip is ``+0.068 Fz`` in the driving direction:
    the fit returns a negative rolling resistance, and freeing it lowers the mean
    per-group ``fx`` nRMSE by more than a tenth (measured 0.023 against 0.028 for
    HSRI-NBS-II) and leaves ``fy`` within 2 %."""
    data = mf61.rig_data(columns, np.arange(len(columns["fx"])))
    free = tt.fit(data, "hsri_nbs_2", operating_range=True)
    held = tt.fit(data, "hsri_nbs_2", operating_range=True, fix={"rolling_resistance": 0.0})
    assert "rolling_resistance" in free.free
    assert "rolling_resistance" not in held.free
    assert -0.1 < free.laws["rolling_resistance"] < -0.01
    e, e0 = free.mean_group_nrmse, held.mean_group_nrmse
    assert e["fx"] < 0.9 * e0["fx"], (e, e0)
    assert e["fy"] < 1.02 * e0["fy"], (e, e0)
    assert len(free.free) <= 15


def test_prediction_of_the_third_pressure(columns) -> None:
    """Fitted at 200 and 320 kPa, the tyre predicts 260 kPa within 1.25x of the in-sample
    mean per-group nRMSE of both forces (measured 1.14x for fx, 0.94x for fy)."""
    mid = columns["pressure_level"] == 1
    train, held = np.flatnonzero(~mid), np.flatnonzero(mid)
    f = tt.fit(mf61.rig_data(columns, train), "hsri_nbs_2", operating_range=True)
    inside = mean_group_nrmse(f, columns, train)
    outside = mean_group_nrmse(f, columns, held)
    for ch in ("fx", "fy"):
        assert outside[ch] <= 1.25 * inside[ch], (ch, inside, outside)


def test_the_best_model_meets_the_magic_formula_file_s_figures(columns) -> None:
    """Sakai fitted to the whole programme (one parameter set, at most 15 free) meets
    the figures of a published MF 6.1 file on its own data: mean per-group nRMSE of
    cornering ``Fy`` at most 0.020, drive/brake ``Fx`` 0.029 and ``Fy`` 0.053 (measured
    0.0167, 0.0245, 0.0498 on this programme)."""
    rows = np.arange(len(columns["fx"]))
    f = tt.fit(mf61.rig_data(columns, rows), "sakai", operating_range=True)
    got = mf61.figures(f, columns, rows)
    assert len(f.free) <= 15
    assert got["corner fy"] <= 0.020, got
    assert got["combined fx"] <= 0.029, got
    assert got["combined fy"] <= 0.053, got

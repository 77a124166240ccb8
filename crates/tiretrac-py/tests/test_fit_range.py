"""One tyre over its operating range (``tt.fit(..., operating_range=True)``): the fit of
the tyre and the core's operating-range laws on every row of a test programme, its
report, prediction and file, on synthetic rig data (``synthetic_rig``: a Magic Formula
tyre with load, pressure and camber sensitivities and noise)."""

from __future__ import annotations

import json
import math
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
import synthetic_rig
from cli_run import run

import tiretrac as tt
from tiretrac import fitting

CAMBERS = tuple(math.radians(g) for g in (0.0, 2.0, 4.0))
PRESSURES = (180e3, 220e3, 260e3)


@pytest.fixture(scope="module")
def rig() -> fitting.FitData:
    cols = synthetic_rig.steady_programme(pressures=PRESSURES, cambers=CAMBERS, seed=3)
    keep = {k: cols[k] for k in ("sx", "alpha", "fz", "v", "fx", "fy", "camber", "pressure")}
    return fitting.from_arrays(**keep)


@pytest.fixture(scope="module")
def fitted(rig: fitting.FitData) -> fitting.RangeFit:
    return tt.fit(rig, "sakai", operating_range=True)


def test_one_parameter_set_fits_every_load_pressure_and_camber(fitted, rig) -> None:
    assert isinstance(fitted, fitting.RangeFit)
    assert 0 < len(fitted.free) <= 15
    assert set(fitted.free) <= set(tt.TireParams.FIELDS) | set(fitting.LAW_PARAMETERS)
    # 4 loads x 3 pressures x 3 cambers
    assert len(fitted.groups) == 36
    assert fitted.rows == len(rig) and fitted.rows_fitted == len(rig)
    # Measured on this programme: fx 0.024, fy 0.050 (mean of the per-group nRMSE), where
    # Sakai fitted at the one load of 2500 N alone reaches fx 0.021, fy 0.060: the one
    # parameter set is about as good over 36 groups as a fit per group. The model's form
    # against the Magic Formula's curves, not the noise (0.5 %), sets the figure.
    assert fitted.mean_group_nrmse["fx"] < 0.035
    assert fitted.mean_group_nrmse["fy"] < 0.06
    # The camber thrust is found (the rig's leans toward the lean: k_g > 0).
    assert "camber_thrust_factor" in fitted.free
    assert fitted.laws["camber_thrust_factor"] > 0.1
    # The reference is the middle load and pressure level.
    assert fitted.laws["nominal_pressure"] == pytest.approx(220e3, rel=0.01)
    assert fitted.laws["reference_load"] == pytest.approx(2500.0, rel=0.02)
    text = fitted.report()
    assert "mean over the groups" in text and "camber_thrust_factor" in text
    for g in fitted.groups:
        assert g["rows"] > 0 and set(g["channels"]) == {"fx", "fy"}


def test_predict_gives_every_row_in_the_report_frame_or_the_data_frame(fitted, rig) -> None:
    pred = fitted.predict(rig)
    assert set(pred) >= {"fx", "fy"} and all(len(v) == len(rig) for v in pred.values())
    # In-sample prediction is what the metrics were computed from.
    fy = rig.channel("fy")
    assert np.sqrt(np.mean((pred["fy"] - fy) ** 2)) == pytest.approx(
        fitted.pooled["fy"]["rmse"], rel=1e-9
    )
    sae = fitted.predict(rig, convention="sae-j670")
    signs = tt.conventions.convention_signs("sae_j670")
    assert np.array_equal(sae["fy"], signs["fy"] * pred["fy"])
    assert np.array_equal(sae["fx"], signs["fx"] * pred["fx"])
    with pytest.raises(TypeError):
        fitted.predict({"sx": 1.0})  # type: ignore[arg-type]


def test_a_held_out_camber_is_predicted_as_well_as_the_fitted_ones(rig) -> None:
    middle = np.isclose(rig.camber, CAMBERS[1], atol=math.radians(0.3))
    fit = tt.fit(rig.subset(~middle), "sakai", operating_range=True)
    held = rig.subset(middle)
    scores = []
    for _, g in held.groups(("load", "pressure")):
        p, m = fit.predict(g)["fy"], g.channel("fy")
        scores.append(np.sqrt(np.mean((p - m) ** 2)) / np.ptp(m))
    # Measured: 1.00x the in-sample figure for every model.
    assert np.mean(scores) < 1.25 * fit.mean_group_nrmse["fy"]


def test_the_model_itself_is_fitted_back_exactly() -> None:
    """Data of HSRI-NBS-III through known laws: the fit recovers them."""
    base = tt.TireParams.fr70_14_si()
    truth = fitting.default_laws(3000.0, 2.0e5, base.contact_length)
    truth.update(cornering_compliance_share=0.5, camber_thrust_factor=2.0, ply_steer=0.003)
    rows = []
    for fz in (1500.0, 3000.0, 4500.0):
        for p in (1.7e5, 2.0e5, 2.3e5):
            for g in (0.0, 0.03, 0.06):
                a = np.deg2rad(np.linspace(-10, 10, 21))
                s = np.linspace(-0.2, 0.3, 21)
                sx = np.concatenate([np.zeros_like(a), s])
                al = np.concatenate([a, np.zeros_like(s)])
                full = [np.full(sx.shape, x) for x in (fz, p, g)]
                rows.append((sx, al, *full))
    sx, al, fz, p, g = (np.concatenate([r[k] for r in rows]) for k in range(5))
    cols = {"sx": sx, "alpha": al, "fz": fz, "v": np.full(sx.shape, 15.0)}
    cols.update(camber=g, pressure=p)
    out = tt._tiretrac.fit_range_evaluate("hsri_nbs_3", base, truth, cols)
    data = fitting.from_arrays(**cols, fx=out["fx"], fy=out["fy"])
    fit = tt.fit(data, "hsri_nbs_3", operating_range=True, laws={"reference_load": 3000.0})
    # To the optimiser's tolerances (relative cost and step changes of sqrt(eps)).
    assert fit.mean_group_nrmse["fx"] < 1e-4 and fit.mean_group_nrmse["fy"] < 1e-4
    assert fit.laws["camber_thrust_factor"] == pytest.approx(2.0, rel=1e-3)
    assert fit.laws["ply_steer"] == pytest.approx(0.003, rel=1e-3)
    assert fit.params.cornering_stiffness == pytest.approx(base.cornering_stiffness, rel=1e-3)


def test_save_and_load_round_trip_exactly(fitted, rig, tmp_path: Path) -> None:
    path = fitted.save(tmp_path / "tyre.json")
    back = fitting.RangeFit.load(path)
    assert back.params == fitted.params and back.laws == fitted.laws
    assert back.free == fitted.free
    for k in ("fx", "fy"):
        assert np.array_equal(back.predict(rig)[k], fitted.predict(rig)[k])
    json.loads(path.read_text())  # plain JSON
    (tmp_path / "bad.json").write_text("{}")
    with pytest.raises(tt.FitError):
        fitting.RangeFit.load(tmp_path / "bad.json")


def test_bad_requests_raise_clear_errors(rig) -> None:
    with pytest.raises(tt.FitError, match="group_by"):
        tt.fit(rig, "goodyear", operating_range=True, group_by="load")
    with pytest.raises(tt.FitError, match="unknown parameter"):
        tt.fit(rig, "goodyear", operating_range=True, fix=["nope"])
    with pytest.raises(tt.FitError, match="unknown law parameter"):
        tt.fit(rig, "goodyear", operating_range=True, laws={"nope": 1.0})
    too_many = list(tt.TireParams.FIELDS) + list(fitting.LAW_PARAMETERS)[4:]
    with pytest.raises(tt.FitError, match="at most 15"):
        tt.fit(rig, "goodyear", operating_range=True, free=too_many)
    with pytest.raises(tt.FitError, match="one model"):
        tt.fit(rig, "all", operating_range=True)
    with pytest.raises(TypeError):
        tt.fit({"sx": [0.1]}, "goodyear", operating_range=True)  # type: ignore[arg-type]


def test_the_acceptance_interface_in_a_plain_script(tmp_path: Path) -> None:
    """The interface as a user script calls it, without a ``__main__`` guard: SAE J670
    columns in degrees, km/h and kPa, read by ``load_csv``, fitted and predicted."""
    cols = synthetic_rig.steady_programme(
        loads=(1500.0, 3000.0, 4500.0), pressures=(200e3, 240e3), cambers=CAMBERS[:2], seed=5
    )
    signs = tt.conventions.convention_signs("sae_j670")
    lines = ["SL,SA,FZ,V,FX,FY,MZ,IA,P"]
    for i in range(len(cols["sx"])):
        lines.append(",".join(f"{x:.17g}" for x in (
            signs["longitudinal_slip"] * cols["sx"][i],
            math.degrees(signs["slip_angle"] * cols["alpha"][i]),
            signs["normal_force"] * cols["fz"][i],
            cols["v"][i] * 3.6,
            signs["fx"] * cols["fx"][i],
            signs["fy"] * cols["fy"][i],
            signs["mz"] * cols["mz"][i],
            math.degrees(cols["camber"][i]),
            cols["pressure"][i] / 1e3,
        )))
    csv = tmp_path / "rig.csv"
    csv.write_text("\n".join(lines) + "\n")
    script = tmp_path / "user.py"
    script.write_text(textwrap.dedent(f"""
        import tiretrac as tt
        from tiretrac import fitting
        data = fitting.load_csv({str(csv)!r},
            "sx=SL,alpha=SA,fz=FZ,v=V,fx=FX,fy=FY,mz=MZ,camber=IA,pressure=P",
            convention="sae-j670", angle_unit="deg", speed_unit="km/h", pressure_unit="kPa")
        fit = tt.fit(data, "goodyear", operating_range=True, channels=("fx", "fy"))
        pred = fit.predict(data)
        assert set(pred) >= {{"fx", "fy"}} and len(pred["fy"]) == len(data)
        assert len(fit.free) <= 15
        print(len(fit.free), round(fit.mean_group_nrmse["fy"], 4), len(data.channel("fy")))
    """))
    done = subprocess.run(
        [sys.executable, str(script)], capture_output=True, text=True, timeout=300
    )
    assert done.returncode == 0, done.stderr
    n_free, nrmse, rows = done.stdout.split()
    # Measured: Goodyear's mean per-group fy nRMSE 0.050 on this small programme.
    assert int(n_free) <= 15 and float(nrmse) < 0.06 and int(rows) > 0


def test_the_command_line_fits_the_operating_range(tmp_path: Path) -> None:
    cols = synthetic_rig.steady_programme(
        loads=(1500.0, 3000.0), pressures=(200e3, 240e3), cambers=CAMBERS[:2], seed=7
    )
    keys = ("sx", "alpha", "fz", "v", "fx", "fy", "camber", "pressure")
    lines = [",".join(keys)] + [
        ",".join(f"{cols[k][i]:.17g}" for k in keys) for i in range(len(cols["sx"]))
    ]
    csv = tmp_path / "rig.csv"
    csv.write_text("\n".join(lines) + "\n")
    saved = tmp_path / "tyre.json"
    args = ("fit", "--model", "hsri_nbs_3", "--data", str(csv), "--operating-range")
    done = run(*args, "--format", "json", "--save", str(saved), "--fix", "ply_steer=0.001")
    obj = json.loads(done.stdout)
    assert obj["model"] == "hsri_nbs_3" and len(obj["groups"]) == 8
    assert obj["laws"]["ply_steer"] == 0.001 and "ply_steer" not in obj["free"]
    assert set(obj["levels"]) == {"load", "pressure", "camber"}
    assert fitting.RangeFit.load(saved).laws == obj["laws"]
    text = run(*args).stdout
    assert "mean over the groups" in text and "levels of the data" in text
    for extra in (("--group-by", "load"), ("--kfold", "5"), ("--starts", "2")):
        bad = run(*args, *extra, check=False)
        assert bad.returncode != 0 and f"{extra[0]} does not apply" in bad.stderr
    bad = run("fit", "--model", "hsri_nbs_3", "--data", str(csv), "--save", str(saved), check=False)
    assert bad.returncode != 0 and "--save" in bad.stderr


def test_evaluate_broadcasts_camber_and_pressure_like_the_other_inputs(fitted, rig) -> None:
    row = 123
    one = fitted.evaluate(
        sx=rig.sx[row], alpha=rig.alpha[row], fz=rig.fz[row], v=rig.v[row],
        camber=rig.camber[row], pressure=rig.pressure[row],
    )
    assert one["fy"].shape == () and one["fy"] == fitted.predict(rig)["fy"][row]
    grid = fitted.evaluate(
        sx=0.0, alpha_deg=np.array([[1.0], [2.0]]), fz=3000.0, v=10.0,
        camber_deg=[0.0, 2.0, 4.0], pressure=2.2e5,
    )
    assert grid["fy"].shape == (2, 3)
    # Camber leans the force toward the lean: report +y for a positive camber.
    assert np.all(np.diff(grid["fy"], axis=1) > 0)
    nominal = fitted.evaluate(sx=0.05, alpha=0.02, fz=3000.0, v=10.0)
    at_p0 = fitted.evaluate(
        sx=0.05, alpha=0.02, fz=3000.0, v=10.0, pressure=fitted.laws["nominal_pressure"]
    )
    assert nominal["fx"] == at_p0["fx"] and nominal["fy"] == at_p0["fy"]
    with pytest.raises(TypeError):
        fitted.evaluate(sx=0.1 + 0.5j, alpha=0.0, fz=3000.0, v=10.0)
    with pytest.raises(TypeError):
        fitted.evaluate(sx=0.1, alpha=0.0, fz=3000.0, v=10.0, camber=True)
    with pytest.raises(tt.FitError, match="not both"):
        fitted.evaluate(sx=0.1, alpha=0.0, alpha_deg=1.0, fz=3000.0, v=10.0)
    with pytest.raises(ValueError, match="sakai"):
        fitted.evaluate(sx=0.1, alpha=0.0, fz=3000.0, v=10.0, camber=2.0)
    with pytest.raises(ValueError, match="sakai"):
        fitted.evaluate(sx=1.5, alpha=0.0, fz=3000.0, v=10.0)


def test_the_simulator_wheel_steps_the_fitted_tyre_with_its_laws_and_camber(fitted) -> None:
    """``sim.Wheel(model, laws=fit.laws)``: load, pressure and camber act as in the fit;
    a free-rolling wheel settles on the force ``RangeFit.evaluate`` gives there."""
    model = tt.model(fitted.model, fitted.params)
    p = 2.0e5
    wheel = tt.sim.Wheel(model, laws=fitted.laws, pressure=p)
    r, v, fz, gamma = 0.3, 12.0, 3500.0, math.radians(3.0)
    for _ in range(3000):
        s = wheel.step(1e-3, vx=v, vy=0.0, omega=v / r, rolling_radius=r, fz=fz, camber=gamma)
    want = fitted.evaluate(sx=s.sx, alpha=0.0, fz=fz, v=v, camber=gamma, pressure=p)
    assert s.fy > 0.0  # toward the lean
    assert s.fy == pytest.approx(float(want["fy"]), rel=1e-6)
    with pytest.raises(ValueError, match="undefined|laws"):
        tt.sim.Wheel(model).step(1e-3, vx=v, vy=0.0, omega=v / r, rolling_radius=r, fz=fz,
                                 camber=gamma)
    with pytest.raises(ValueError, match="not more than one"):
        tt.sim.Wheel(model, laws=fitted.laws, load_scaling=(3000.0, 0.5, 0.3, 0.3))


def test_derivatives_through_the_laws_are_central_differences(fitted) -> None:
    from dataclasses import replace

    f = replace(fitted, laws=dict(fitted.laws, conicity=0.01))
    x = {"sx": 0.04, "alpha": 0.03, "fz": 3200.0, "v": 10.0, "camber": 0.05, "pressure": 2.1e5}
    d = f.derivatives(**x)
    steps = {"sx": 1e-6, "alpha": 1e-6, "fz": 1e-2, "v": 1e-5, "camber": 1e-6, "pressure": 1.0}
    for name, h in steps.items():
        hi = f.evaluate(**{**x, name: x[name] + h})
        lo = f.evaluate(**{**x, name: x[name] - h})
        for out in ("fx", "fy"):
            fd = (hi[out] - lo[out]) / (2 * h)
            assert d[out][name] == pytest.approx(fd, rel=1e-5, abs=1e-6 * abs(fd) + 1e-9), (
                name, out)
    grid = f.derivatives(sx=[0.0, 0.05], alpha_deg=2.0, fz=3000.0, v=10.0, camber_deg=1.0)
    assert grid["fy"]["camber"].shape == (2,)
    assert np.all(grid["fy"]["camber"] > 0)  # more lean, more thrust toward it


@pytest.mark.parametrize("suffix", [".toml", ".json"])
def test_a_tyre_file_carries_the_laws_exactly(fitted, tmp_path: Path, suffix: str) -> None:
    from tiretrac.units import load_laws

    path = fitted.save_tire(tmp_path / f"tyre{suffix}")
    assert tt.load_tire(path) == fitted.params  # the tyre at the reference condition
    assert load_laws(path) == fitted.laws
    assert tt.TireParams.from_file(path) == fitted.params
    # The command line's --tire reads it.
    done = run("table", "--tire", str(path), "--model", "sakai")
    assert done.returncode == 0
    plain = tt.save_tire(fitted.params, tmp_path / f"plain{suffix}")
    assert load_laws(plain) is None
    # A laws table out of range is refused with the file and key named.
    text = path.read_text()
    bad = tmp_path / f"bad{suffix}"
    key = '"camber_thrust_factor": ' if suffix == ".json" else "camber_thrust_factor = "
    i = text.index(key) + len(key)
    j = min(k for k in (text.find(",", i), text.find("\n", i)) if k >= 0)
    bad.write_text(text[:i] + "99.0" + text[j:])
    with pytest.raises(ValueError, match="laws"):
        tt.load_tire(bad)
    with pytest.raises(ValueError, match="camber_thrust_factor"):
        load_laws(bad)


def test_range_model_from_a_tyre_file_evaluates_like_the_fit(fitted, tmp_path) -> None:
    """A tyre file written by ``RangeFit.save_tire`` read as a ``RangeModel`` gives the
    fit's own forces and derivatives at any load, pressure and camber (bit for bit:
    the file round-trips exactly), and at the reference condition the plain model's."""
    path = fitted.save_tire(tmp_path / "tyre.toml")
    tyre = fitting.RangeModel.from_file(path)
    assert tyre == fitted.tire
    assert (tyre.model, tyre.units) == (fitted.model, fitted.units)
    grid = dict(sx=np.linspace(-0.2, 0.3, 7)[:, None], alpha_deg=np.linspace(-8, 8, 5),
                fz=2900.0, v=10.0, camber_deg=2.5, pressure=240e3)
    a, b = tyre.evaluate(**grid), fitted.evaluate(**grid)
    assert a["fy"].shape == (7, 5)
    for k in a:
        np.testing.assert_array_equal(a[k], b[k])
    da, db = tyre.derivatives(**grid), fitted.derivatives(**grid)
    np.testing.assert_array_equal(da["fy"]["camber"], db["fy"]["camber"])
    ref = dict(sx=np.linspace(-0.2, 0.3, 7), alpha_deg=3.0, fz=tyre.laws["reference_load"],
               v=10.0)
    plain = tt.MODELS[tyre.model](tyre.params).evaluate(**ref)
    laws = dict(tyre.laws, ply_steer=0.0, conicity=0.0, rolling_resistance=0.0)
    at_ref = fitting.RangeModel(tyre.model, tyre.params, laws, tyre.units).evaluate(**ref)
    np.testing.assert_array_equal(at_ref["fx"], plain.fx)
    np.testing.assert_array_equal(at_ref["fy"], plain.fy)


def test_range_model_refuses_what_it_cannot_evaluate(fitted, tmp_path) -> None:
    with pytest.raises(tt.FitError, match="unknown model 'dugoff'"):
        fitting.RangeModel("dugoff", fitted.params, fitted.laws)
    with pytest.raises(tt.FitError, match="no 'rolling_resistance'"):
        laws = {k: v for k, v in fitted.laws.items() if k != "rolling_resistance"}
        fitting.RangeModel(fitted.model, fitted.params, laws)
    with pytest.raises(ValueError, match="camber_thrust_factor"):
        fitting.RangeModel(fitted.model, fitted.params,
                           dict(fitted.laws, camber_thrust_factor=11.0))
    plain = tt.units.save_tire(fitted.params, tmp_path / "plain.toml", fitted.units)
    with pytest.raises(tt.FitError, match="no 'laws' table"):
        fitting.RangeModel.from_file(plain)
    nameless = tt.units.save_tire(fitted.params, tmp_path / "nameless.toml", fitted.units,
                                  laws=fitted.laws)
    with pytest.raises(tt.FitError, match="no 'model' key"):
        fitting.RangeModel.from_file(nameless)
    assert fitting.RangeModel.from_file(nameless, model="goodyear").model == "goodyear"


def test_a_subsample_is_fitted_and_reported_every_row_is_scored(rig) -> None:
    """``max_rows`` below the data: an even subsample (every k-th row) is fitted and
    reported in ``rows_fitted``; the metrics still cover every row, and the fit is as
    good as on all rows (within 5 % of the mean per-group nRMSE)."""
    full = tt.fit(rig, "goodyear", operating_range=True)
    part = tt.fit(rig, "goodyear", operating_range=True, max_rows=2000)
    stride = -(-len(rig) // 2000)
    assert part.rows == len(rig)
    assert part.rows_fitted == len(range(0, len(rig), stride)) <= 2000
    assert sum(g["rows"] for g in part.groups) == sum(g["rows"] for g in full.groups)
    for ch in ("fx", "fy"):
        assert part.mean_group_nrmse[ch] < 1.05 * full.mean_group_nrmse[ch]

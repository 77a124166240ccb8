"""Rig programmes: camber and pressure columns, levels found by density clustering with
transition samples between the levels, grouping by load, pressure and camber."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from synthetic_rig import P0, programme

import tiretrac as tt
from tiretrac import _tiretrac, fitting

LOADS = (700.0, 1500.0, 2300.0, 3100.0)
PRESSURES = (180e3, 220e3, 260e3)
CAMBERS = tuple(math.radians(g) for g in (0.0, -2.0, -4.0))


def rig(**kw):
    args = dict(
        loads=LOADS,
        pressures=PRESSURES,
        cambers=CAMBERS,
        alphas_deg=(0.0, 3.0),
        sweep_points=25,
        transition_points=12,
    )
    args.update(kw)
    return programme(**args)


def write_sae_csv(path: Path, c: dict[str, np.ndarray]) -> None:
    """The report-frame columns as a TTC-like SAE J670 file: SL, SA [deg], FZ [N,
    negative], V [km/h], FX, FY, MZ, IA [deg], P [kPa]."""
    sae = _tiretrac.fit_export(
        {k: np.ascontiguousarray(c[k]) for k in ("sx", "alpha", "fz", "v", "fx", "fy", "mz")},
        convention="sae-j670",
        slip_unit="ratio",
        angle_unit="deg",
        speed_unit="km/h",
        force_unit="N",
        moment_unit="N*m",
        units="si",
    )
    cols = [
        sae["sx"], sae["alpha"], sae["fz"], sae["v"], sae["fx"], sae["fy"], sae["mz"],
        np.rad2deg(c["camber"]), c["pressure"] / 1000.0,
    ]
    with open(path, "w") as f:
        f.write("SL,SA,FZ,V,FX,FY,MZ,IA,P\n")
        for row in zip(*cols, strict=True):
            f.write(",".join(repr(float(x)) for x in row) + "\n")


def gap_clusters(values: np.ndarray, relative_gap: float = 0.05) -> int:
    """The former rule: a new cluster wherever sorted values jump by more than the gap."""
    v = np.sort(values)
    return 1 + int(np.sum(np.diff(v) > relative_gap * np.max(np.abs(v))))


def test_acceptance_interface_reads_camber_and_pressure(tmp_path: Path) -> None:
    c = rig()
    path = tmp_path / "ttc.csv"
    write_sae_csv(path, c)
    data = fitting.load_csv(
        path,
        "sx=SL,alpha=SA,fz=FZ,v=V,fx=FX,fy=FY,mz=MZ,camber=IA,pressure=P",
        convention="sae-j670",
        angle_unit="deg",
        speed_unit="km/h",
        pressure_unit="kPa",
    )
    assert len(data) == c["sx"].size and not data.excluded
    np.testing.assert_allclose(data.fz, c["fz"], rtol=1e-12)
    np.testing.assert_allclose(data.camber, c["camber"], rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(data.pressure, c["pressure"], rtol=1e-12)
    np.testing.assert_allclose(data.channel("fy"), c["fy"], rtol=1e-12)
    assert {"camber", "pressure"} <= set(data.arrays())
    # report units: psi, and the subset keeps the columns
    report = fitting.load_csv(
        path, "sx=SL,alpha=SA,fz=FZ,v=V,fx=FX,fy=FY,camber=IA,pressure=P",
        convention="sae", angle_unit="deg", speed_unit="km/h", pressure_unit="kPa",
        units="report",
    )
    psi = 6894.757293168361  # Pa
    np.testing.assert_allclose(report.pressure, c["pressure"] / psi, rtol=1e-12)
    assert report.subset([0, 5]).pressure.shape == (2,)
    frame = data.to_pandas() if _has("pandas") else None
    if frame is not None:
        assert {"camber", "pressure"} <= set(frame.columns)


def _has(module: str) -> bool:
    try:
        __import__(module)
    except ImportError:
        return False
    return True


@pytest.mark.parametrize(
    ("unit", "factor"), [("Pa", 1.0), ("kPa", 1e3), ("bar", 1e5), ("psi", 6894.757293168361)]
)
def test_pressure_units(unit: str, factor: float) -> None:
    d = fitting.from_arrays(
        sx=0.0, alpha=[0.0, 0.1], fz=1000.0, v=10.0, fy=[0.0, 1.0], pressure=2.0,
        pressure_unit=unit,
    )
    np.testing.assert_allclose(d.pressure, 2.0 * factor, rtol=1e-15)
    with pytest.raises(fitting.FitError, match="unknown pressure unit 'atm'"):
        fitting.from_arrays(sx=0.0, alpha=0.0, fz=1.0, v=1.0, pressure=1.0, pressure_unit="atm")


def test_rows_with_bad_camber_or_pressure_are_excluded() -> None:
    d = fitting.from_arrays(
        sx=0.0, alpha=[0.0, 0.1, 0.2, 0.3], fz=1000.0, v=10.0, fy=[0.0, 1.0, 2.0, 3.0],
        camber=[0.0, math.nan, 1.0, 1.0], pressure=[2e5, 2e5, -1.0, 2e5], angle_unit="deg",
    )
    assert list(d.row) == [0, 3]
    assert d.excluded == ((1, "camber is not finite"), (2, "pressure is not finite and positive"))
    assert d.camber[1] == pytest.approx(math.radians(1.0), rel=1e-15)


def test_levels_of_a_rig_with_transition_samples() -> None:
    c = rig()
    d = fitting.from_arrays(**{k: c[k] for k in c})
    # the ramps bridge every gap: the former 5 % gap rule sees one level of each
    assert gap_clusters(d.fz) == 1 and gap_clusters(d.pressure) == 1
    for name, truth in (("load", LOADS), ("pressure", PRESSURES), ("camber", CAMBERS)):
        lv = d.levels(name)
        assert len(lv) == len(truth), lv.describe()
        np.testing.assert_allclose(sorted(lv.centres), sorted(truth), rtol=0.003, atol=1e-3)
        assert sum(lv.counts) == len(d)
        assert list(lv.centres) == sorted(lv.centres) and lv.ids.max() == len(truth) - 1
    # held rows per load level: 3 pressures x 3 cambers x 2 sweeps x 25, plus the ramp
    # samples on its side of the density minima
    counts = d.levels("load").counts
    assert all(n >= 450 for n in counts) and sum(counts) == 4 * 450 + 35 * 12, counts
    held = np.abs(d.fz / np.array(LOADS)[d.levels("load").ids] - 1) < 0.03
    assert held.sum() >= 4 * 450
    # load_clusters (and group_by="load") use the same levels
    ids, centres = d.load_clusters()
    assert len(centres) == 4 and np.array_equal(ids, d.levels("load").ids)
    # a load level is labelled by its rounded centre
    labels = d.levels("load").labels
    assert all(lab == float(f"{lab:.4g}") for lab in labels)
    assert "4 levels" in d.levels("load").describe()


def test_group_by_combinations_clean_sorted_labels() -> None:
    c = rig(loads=LOADS[:2], cambers=CAMBERS[:2], transition_points=6)
    d = fitting.from_arrays(**{k: c[k] for k in c})
    groups = d.groups(("load", "pressure", "camber"))
    assert len(groups) == 2 * 3 * 2
    labels = [g for g, _ in groups]
    assert labels == sorted(labels) and all(len(g) == 3 for g in labels)
    assert d.groups("load,pressure,camber")[0][0] == labels[0]
    for (load, p, g), part in groups:
        assert abs(np.median(part.fz) / load - 1) < 0.01
        assert abs(np.median(part.pressure) / p - 1) < 0.01
        assert abs(np.median(part.camber) - g) < math.radians(0.1)
    assert fitting.data.clean_labels([520.5948000000011, 1100.2]) == (520.6, 1100.0)
    assert fitting.data.clean_labels([1000.04, 1000.06]) == (1000.0, 1000.1)
    assert fitting.data.clean_labels([-0.0349066, -3.7e-06]) == (-0.03491, 0.0)
    # a fit over several camber or pressure levels is refused, a grouped one runs
    with pytest.raises(fitting.FitError, match="one-tyre fit has no camber law"):
        tt.fit(d, "hsri_nbs_1", channels=["fy"])
    one = d.subset(
        (d.levels("camber").ids == 0) & (d.levels("pressure").ids == 1)
    )
    g = tt.fit(one, "hsri_nbs_1", channels=["fx", "fy"], group_by="load", starts=1,
               fix=["contact_length", "carcass_stiffness_x", "carcass_stiffness_y"])
    assert [r.group for r in g.results] == list(one.levels("load").labels)
    assert one.pressure is not None and abs(np.median(one.pressure) / P0 - 1) < 0.01


def test_cli_fit_per_load_level_of_a_rig_file(tmp_path: Path) -> None:
    """A short programme (50 held rows per load, 12 ramp samples between loads): the
    ramps do not form a group of their own, each load is fitted, the levels printed."""
    import io

    from tiretrac.cli import main

    path = tmp_path / "rig.csv"
    write_sae_csv(path, rig(pressures=(P0,), cambers=(0.0,)))
    out = io.StringIO()
    code = main(
        [
            "fit", "--model", "goodyear", "--data", str(path),
            "--columns", "sx=SL,alpha=SA,fz=FZ,v=V,fx=FX,fy=FY,camber=IA,pressure=P",
            "--convention", "sae-j670", "--angle-unit", "deg", "--speed-unit", "km/h",
            "--pressure-unit", "kPa", "--group-by", "load", "--starts", "1",
            "--fix", "contact_length,carcass_stiffness_x,carcass_stiffness_y",
        ],
        out,
    )
    assert code == 0
    text = out.getvalue()
    assert "metrics per group (4 groups)" in text
    assert "load: 4 levels" in text and "pressure: 1 level" in text

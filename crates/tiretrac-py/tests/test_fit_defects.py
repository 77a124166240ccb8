"""Defects of the fitting interface found by new users, each with its test: one kfold
default, the Jacobian named right, per-group metrics, undetermined parameters at a
bound, the CLI's tyre header and sub-command usage, the cost of moment fits."""

from __future__ import annotations

import inspect
import io
import json
from pathlib import Path

import numpy as np
import pytest
from synthetic_rig import forces, programme

import tiretrac as tt
from tiretrac import fitting
from tiretrac.cli import build_parser, main

FIXED = ["contact_length", "carcass_stiffness_x", "carcass_stiffness_y"]


def test_one_kfold_default_for_python_and_the_cli() -> None:
    python = inspect.signature(fitting.fit).parameters["kfold"].default
    args = build_parser().parse_args(["fit", "--model", "goodyear", "--data", "x.csv"])
    assert args.kfold == python == fitting.api.DEFAULT_KFOLD == 0


def test_the_docstring_names_the_exact_jacobian() -> None:
    doc = " ".join((fitting.__doc__ or "").split())
    assert "exact" in doc
    # Only the operating-range fit, which differentiates the whole chain of laws, camber
    # and model, takes central differences.
    for sentence in doc.split(". "):
        if "central differences" in sentence.lower():
            assert "operating-range fit" in sentence, sentence
    d = fitting.from_arrays(
        sx=np.linspace(0, 0.5, 20), alpha=0.0, fz=4000.0, v=10.0,
        fx=-4000.0 * np.tanh(8 * np.linspace(0, 0.5, 20)),
    )
    r = tt.fit(d, "hsri_nbs_1", channels=["fx"], fix=FIXED, starts=1)
    assert r.jacobian == "exact"


def loads_data(loads=(1000.0, 2500.0, 4000.0), seed=0):
    c = programme(loads=loads, alphas_deg=(0.0, 2.0, 5.0), sweep_points=30,
                  transition_points=0, seed=seed)
    return fitting.from_arrays(**{k: c[k] for k in ("sx", "alpha", "fz", "v", "fx", "fy")})


def test_grouped_fit_metrics_per_group_and_pooled() -> None:
    d = loads_data()
    # labels in sorted order, whatever the order of the rows
    shuffled = d.subset(np.random.default_rng(1).permutation(len(d)))
    g = tt.fit(shuffled, "goodyear", fix=FIXED, group_by="load", starts=1)
    assert g.labels == sorted(g.labels) and len(g.labels) == 3
    assert all(lab == float(f"{lab:.4g}") for lab in g.labels)
    # per-group metrics are each group's own; the mean of their nRMSE beside the pooled
    per = g.per_group
    assert list(per) == g.labels
    for r in g.results:
        assert per[r.group]["nrmse"] == r.nrmse and per[r.group]["rows"] == len(r.data)
    for c in ("fx", "fy"):
        mean = np.mean([r.nrmse[c] for r in g.results])
        assert g.mean_nrmse[c] == pytest.approx(mean, rel=1e-12)
        # the pooled nRMSE divides by the range over all loads: smaller than the mean
        lo = min(float(r.data.channel(c).min()) for r in g.results)
        hi = max(float(r.data.channel(c).max()) for r in g.results)
        assert g.nrmse[c] == pytest.approx(g.rmse[c] / (hi - lo), rel=1e-12)
        assert g.nrmse[c] < g.mean_nrmse[c]
    obj = g.to_dict()
    assert obj["nrmse_mean_over_groups"] == g.mean_nrmse
    assert [e["group"] for e in obj["per_group"]] == g.labels
    text = g.report()
    assert "metrics per group" in text and "mean of the groups' nRMSE" in text
    json.dumps(obj)


def test_cs_of_a_cornering_only_fit_is_undetermined() -> None:
    """The case users met: cornering data only (``sx = 0``, here of the Magic Formula
    tyre, which no model matches exactly), ``Cs`` free. In HSRI-NBS-III free-rolling
    ``Fy`` depends on ``Cs`` only weakly (through the transition region), so the
    identifiability check keeps it, it ends at a bound, and it is reported as
    undetermined instead of as a fitted value."""
    alpha = np.deg2rad(np.linspace(-12, 12, 49))
    _, fy, _ = forces(0.0, alpha, 2000.0)
    d = fitting.from_arrays(sx=np.zeros_like(alpha), alpha=alpha, fz=2000.0, v=10.0, fy=fy)
    r = tt.fit(d, "hsri_nbs_3", channels=["fy"], fix=FIXED)
    assert "braking_stiffness" in r.free and "braking_stiffness" in r.at_bound, r.report()
    assert "braking_stiffness" in r.undetermined
    assert r.chi2_inward["braking_stiffness"] < 1.0
    assert "undetermined: braking_stiffness" in r.report()
    assert r.to_dict()["undetermined"] == r.undetermined
    # the others are interior, with standard errors
    for name in ("cornering_stiffness", "static_friction"):
        assert name not in r.at_bound and r.stderr[name] is not None
    # a parameter the data push against a bound is not flagged: the same fit on the
    # model's own noisy data, where Cs has a clear (if small) influence
    truth = tt.TireParams.fr70_14_si()
    fy = tt.model("hsri_nbs_3", truth).evaluate(sx=0.0, alpha=alpha, fz=4000.0, v=10.0).fy
    fy = fy + np.random.default_rng(5).normal(0, 15.0, alpha.size)
    own = fitting.from_arrays(sx=np.zeros_like(alpha), alpha=alpha, fz=4000.0, v=10.0, fy=fy)
    r2 = tt.fit(own, "hsri_nbs_3", channels=["fy"], fix=FIXED)
    assert "braking_stiffness" in r2.at_bound and r2.chi2_inward["braking_stiffness"] > 1.0
    assert "braking_stiffness" not in r2.undetermined


def test_cli_tyre_header_and_subcommand_usage(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    full = tmp_path / "full.toml"
    tt.TireParams.fr70_14().to_file(full, "report")
    part = tmp_path / "part.toml"
    part.write_text('units = "report"\nstatic_friction = 0.9\n')
    out = io.StringIO()
    assert main(["table", "--tire", str(full)], out) == 0
    first = out.getvalue().splitlines()[0]
    assert f"tyre of {full} (" in first and "other keys" not in first
    out = io.StringIO()
    assert main(["table", "--tire", str(part)], out) == 0
    assert "(other keys: FR70-14)" in out.getvalue().splitlines()[0]
    # an error of a sub-command's own checks prints that sub-command's usage line
    with pytest.raises(SystemExit) as e:
        main(["table", "--sx-start", "1", "--sx-stop", "0"], io.StringIO())
    assert e.value.code == 2
    err = capsys.readouterr().err
    assert err.startswith("usage: tiretrac table"), err


def test_moment_fits_converge_without_running_to_the_limit() -> None:
    """Mz fits on combined-slip data took 5-18 times the forces fits: one optimiser run
    crept to the evaluation limit, and every run iterated to the crate's 30-eps
    tolerance. Every best run converges here, well inside its limit of 200 evaluations
    per free parameter; the time against the forces fits is measured by
    ``benches/python/fit_moment.py`` (not asserted: the machine's load is no test)."""
    c = programme(loads=(1000.0, 2500.0, 4000.0, 5500.0), alphas_deg=(0, 1, 2, 4, 6, 8),
                  sweep_points=40, transition_points=0)
    d = fitting.from_arrays(**{k: c[k] for k in ("sx", "alpha", "fz", "v", "fx", "fy", "mz")})
    models = [m for m, cls in tt.MODELS.items() if cls(d.units.tire()).has_aligning_moment]
    assert len(models) == 4
    results = [tt.fit(d, m, channels=["mz"]) for m in models]
    assert all(r.converged for r in results)
    # Measured: 26, 24, 29 and 38 evaluations for 4-5 free parameters.
    assert all(r.evaluations < 20 * (len(r.free) + 1) for r in results)

"""Fitting the five models to measured tyre data (the Rust crate ``tiretrac-fit``).

>>> import numpy as np, tiretrac as tt
>>> model = tt.HsriNbs1(tt.TireParams.fr70_14_si())
>>> sx = np.tile(np.linspace(-0.3, 0.9, 25), 3)
>>> alpha = np.repeat(np.deg2rad([0.0, 3.0, 6.0]), 25)
>>> r = model.evaluate(sx=sx, alpha=alpha, fz=4000.0, v=10.0)
>>> data = tt.fitting.from_arrays(sx=sx, alpha=alpha, fz=4000.0, v=10.0, fx=r.fx, fy=r.fy)
>>> result = tt.fit(data, "hsri_nbs_1", fix=["contact_length", "carcass_stiffness_x",
...                                          "carcass_stiffness_y"])
>>> abs(result.params.braking_stiffness / model.tire.braking_stiffness - 1) < 1e-6
True
>>> result.nrmse["fy"] < 1e-6
True

Data (:class:`FitData`) come from :func:`load_csv`, :func:`from_arrays` or
:func:`from_pandas` with a column mapping; units and the sign convention are converted
on import (SAE J670, ISO 8855 or the report's frame, through the core's conventions),
and rows with missing or non-finite values are reported (:attr:`FitData.excluded`) and
left out.

:func:`fit` fits one model (any subset of the nine parameters; the rest fixed), per
group if asked (``group_by="load"`` clusters the loads); ``model="all"`` fits and ranks
the five (:class:`Comparison`). Results (:class:`FitResult`) hold the parameters as a
:class:`~tiretrac.TireParams` (``.params``), standard errors, the correlation matrix,
RMSE and nRMSE per channel, the identifiability report and held-out metrics (k-fold by
whole sweep segments), with ``.report()``, ``.plot()`` and ``.to_pandas()``.

The report's procedures: :func:`braking_stiffness`, :func:`cornering_stiffness` (slopes
at the origin, with the slip range used), :func:`carcass_stiffness` (load-deflection
records, end of the linear part detected) and :func:`over_the_road` (the report's 20 %
reduction, an explicit option).

Many fits (tyres, pressures, loads) run in parallel through :func:`fit_many` on a
``concurrent.futures`` executor: a local thread pool by default (the fits run in Rust with
the GIL released, so a plain script needs no ``__main__`` guard), ``"process"`` for a
``spawn`` process pool, or any executor with ``submit`` (for example
``dask.distributed.Client(...).get_executor()``).

One tyre over a whole test programme (all loads, pressures and cambers with one parameter
set of the core's operating-range laws): ``fit(data, model, operating_range=True)``
(:func:`fit_operating_range`, a :class:`RangeFit` with ``free``, ``predict``, ``report``,
``save``); the fitted tyre and laws alone, or read from a tyre file, are a
:class:`RangeModel` (``evaluate``, ``derivatives`` at any load, pressure and camber).

Jacobians: the core's exact parameter derivatives (dual numbers);
:attr:`FitResult.jacobian` names the source (``"exact"``). The operating-range fit takes
central differences of the whole chain (laws, camber, model), in parallel over the rows.

The package's modules: ``data`` (:class:`FitData` and its import), ``procedures`` (the
report's identification procedures), ``api`` (:func:`fit`, :func:`compare`,
:func:`fit_many`), ``range`` (:func:`fit_operating_range`, :class:`RangeFit`, :class:`RangeModel`),
``parallel`` (running the jobs in a process or on an executor),
``results`` (:class:`FitResult`, :class:`GroupedFit`, :class:`Comparison`), ``report``
(their text reports, JSON objects and tables) and ``plot``; the ``tiretrac fit`` command
is :mod:`tiretrac.cli.fit`.
"""

from __future__ import annotations

from typing import Any

from .._tiretrac import MODEL_NAMES as MODEL_NAMES
from .._tiretrac import FitError
from .._tiretrac import TireParams as TireParams
from ..units import UnitSystem as UnitSystem
from .api import compare, fit, fit_many
from .data import CHANNELS, COLUMN_KEYS, FitData, from_arrays, from_pandas, load_csv
from .parallel import Progress as Progress
from .procedures import (
    REPORT_OVER_THE_ROAD_REDUCTION,
    Stiffness,
    braking_stiffness,
    carcass_stiffness,
    cornering_stiffness,
    over_the_road,
)
from .range import LAW_PARAMETERS, RangeFit, RangeModel, default_laws, fit_operating_range
from .results import Comparison, FitResult, GroupedFit

__all__ = [
    "CHANNELS",
    "COLUMN_KEYS",
    "REPORT_OVER_THE_ROAD_REDUCTION",
    "Comparison",
    "FitData",
    "FitError",
    "FitResult",
    "GroupedFit",
    "LAW_PARAMETERS",
    "RangeFit",
    "RangeModel",
    "Stiffness",
    "braking_stiffness",
    "carcass_stiffness",
    "compare",
    "cornering_stiffness",
    "default_laws",
    "fit",
    "fit_many",
    "fit_operating_range",
    "from_arrays",
    "from_pandas",
    "load_csv",
    "over_the_road",
]


def __getattr__(name: str) -> Any:
    """``add_fit`` and ``run_fit``, the ``tiretrac fit`` subcommand, live in
    :mod:`tiretrac.cli.fit`; they are found here too, imported on first use (the command
    line imports this package, not the other way round)."""
    if name in ("add_fit", "run_fit"):
        from ..cli import fit as command

        return getattr(command, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

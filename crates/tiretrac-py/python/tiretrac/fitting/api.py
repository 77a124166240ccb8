"""The fit API: :func:`fit`, :func:`compare` and :func:`fit_many` (jobs prepared here,
run by :mod:`.parallel`, assembled into results)."""

from __future__ import annotations

import concurrent.futures as cf
from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any

import numpy as np
import numpy.typing as npt

from .. import _tiretrac
from .._tiretrac import MODEL_NAMES, FitError, TireParams
from .data import FitData, checked
from .parallel import Progress, run_jobs
from .range import RangeFit, fit_operating_range
from .results import Comparison, FitResult, GroupedFit

#: Default number of held-out folds of :func:`fit` and ``tiretrac fit --kfold``: none.
#: Each fold refits the model without its sweeps, so ``k`` folds cost ``k`` more fits
#: (the command line's former 5 made a fit 3 to 6 times slower than the same fit from
#: Python); the in-sample metrics, standard errors and identifiability report come from
#: the one fit, and held-out metrics are asked for with ``kfold=5`` (or
#: ``--kfold 5``) when judging a model on data it has not seen.
DEFAULT_KFOLD = 0


def _fix_spec(
    fix: Mapping[str, float] | Iterable[str] | None, initial: TireParams
) -> tuple[TireParams, list[str]]:
    if fix is None:
        return initial, []
    if isinstance(fix, Mapping):
        names = list(fix)
        values = {k: float(v) for k, v in fix.items() if v is not None}
        unknown = [k for k in names if k not in TireParams.FIELDS]
        if unknown:
            raise FitError(
                f"unknown tire parameter '{unknown[0]}'; "
                f"known parameters: {', '.join(TireParams.FIELDS)}"
            )
        return initial.replace(**values), names
    names = list(fix)
    for k in names:
        if k not in TireParams.FIELDS:
            raise FitError(
                f"unknown tire parameter '{k}'; known parameters: {', '.join(TireParams.FIELDS)}"
            )
    return initial, names


def _options(
    *,
    channels: Sequence[str],
    initial: TireParams,
    fixed: list[str],
    free: Sequence[str] | None,
    bounds: Mapping[str, tuple[float, float]] | None,
    scales: Mapping[str, float] | None,
    starts: int,
    global_samples: int | None,
    identifiability: bool,
    start_from_data: bool,
    kfold: int,
) -> dict[str, Any]:
    return {
        "initial": initial,
        "channels": list(channels),
        "fixed": fixed,
        "free": None if free is None else list(free),
        "bounds": [(k, (float(lo), float(hi))) for k, (lo, hi) in (bounds or {}).items()],
        "scales": [(k, float(v)) for k, v in (scales or {}).items()],
        "starts": int(starts),
        "global_samples": global_samples,
        "identifiability": bool(identifiability),
        "start_from_data": bool(start_from_data),
        "kfold": int(kfold),
    }


def _folds(options: dict[str, Any], data: FitData) -> dict[str, Any]:
    """``options`` with ``kfold`` capped at the number of sweep segments of ``data`` (one
    fold per sweep when there are fewer sweeps than folds)."""
    k = int(options.get("kfold", 0))
    segments = len(np.unique(data.segment))
    if k >= 2 and 2 <= segments < k:
        return {**options, "kfold": segments}
    return options


def fit_many(
    tasks: Sequence[Mapping[str, Any]],
    *,
    executor: cf.Executor | str | None = None,
    max_workers: int | None = None,
    progress: Progress | None = None,
) -> list[Any]:
    """Run many fits in parallel: each task is a dict of :func:`fit` arguments
    (``data`` and ``model`` at least). ``executor``: ``None`` (default) a local thread
    pool of ``max_workers`` threads (one task runs in this thread; the fits run in Rust
    with the GIL released, so a plain script needs no ``__main__`` guard),
    ``"serial"`` in this thread, ``"process"`` a local ``spawn`` process pool, or any
    ``concurrent.futures.Executor`` (e.g. ``dask.distributed.Client(...).get_executor()``).
    Results in task order; ``progress(done, total, what)`` is called as tasks finish."""
    prepared = [_prepare(**t) for t in tasks]
    flat = [job for jobs, _ in prepared for job in jobs]
    results = run_jobs(flat, executor, max_workers, progress)
    out = []
    at = 0
    for jobs, assemble in prepared:
        out.append(assemble(results[at : at + len(jobs)]))
        at += len(jobs)
    return out


def _prepare(
    data: FitData,
    model: str = "hsri_nbs_1",
    *,
    channels: Sequence[str] = ("fx", "fy"),
    fix: Mapping[str, float] | Iterable[str] | None = None,
    free: Sequence[str] | None = None,
    initial: TireParams | None = None,
    bounds: Mapping[str, tuple[float, float]] | None = None,
    scales: Mapping[str, float] | None = None,
    starts: int = 6,
    global_samples: int | None = None,
    identifiability: bool = True,
    start_from_data: bool = True,
    kfold: int = DEFAULT_KFOLD,
    group_by: str | tuple[str, ...] | npt.ArrayLike | None = None,
    relative_gap: float = 0.05,
) -> tuple[list[tuple[Any, ...]], Callable[[list[Any]], Any]]:
    chans = checked(data, channels)
    start = data.units.tire() if initial is None else initial
    start, fixed = _fix_spec(fix, start)
    opts = _options(
        channels=chans,
        initial=start,
        fixed=fixed,
        free=free,
        bounds=bounds,
        scales=scales,
        starts=starts,
        global_samples=global_samples,
        identifiability=identifiability,
        start_from_data=start_from_data,
        kfold=kfold,
    )
    if group_by is None:
        parts: list[tuple[Any, FitData]] = [(None, data)]
        label = None
    else:
        parts = data.groups(group_by, relative_gap)
        if isinstance(group_by, str):
            label = group_by
        elif isinstance(group_by, (tuple, list)) and all(isinstance(k, str) for k in group_by):
            label = ",".join(group_by)
        else:
            label = "labels"
    for g, part in parts:
        _one_level(part, g)
    try:
        models = list(MODEL_NAMES) if model == "all" else [_tiretrac.registry_name(model)]
    except KeyError as e:
        raise FitError(f"{e.args[0]} (or 'all')") from None
    jobs = [(part, m, _folds(opts, part), chans, g) for m in models for g, part in parts]

    def assemble(results: list[Any]) -> Any:
        per_model: dict[str, list[Any]] = {}
        for (_, m, _, _, _), r in zip(jobs, results, strict=True):
            per_model.setdefault(m, []).append(r)
        entries: dict[str, Any] = {}
        failed: dict[str, str] = {}
        for m, rs in per_model.items():
            errors = [r for r in rs if isinstance(r, Exception)]
            if errors:
                if model != "all":
                    raise errors[0]
                failed[m] = str(errors[0])
                continue
            entries[m] = rs[0] if label is None else GroupedFit(m, str(label), rs, chans)
        if model != "all":
            return next(iter(entries.values()))
        ranking = sorted(entries.values(), key=lambda r: r.score)
        return Comparison(ranking, failed, chans)

    return jobs, assemble


def fit(
    data: FitData,
    model: str = "hsri_nbs_1",
    *,
    channels: Sequence[str] = ("fx", "fy"),
    fix: Mapping[str, float] | Iterable[str] | None = None,
    free: Sequence[str] | None = None,
    initial: TireParams | None = None,
    bounds: Mapping[str, tuple[float, float]] | None = None,
    scales: Mapping[str, float] | None = None,
    starts: int = 6,
    global_samples: int | None = None,
    identifiability: bool = True,
    start_from_data: bool = True,
    kfold: int = DEFAULT_KFOLD,
    group_by: str | tuple[str, ...] | npt.ArrayLike | None = None,
    relative_gap: float = 0.05,
    executor: cf.Executor | str | None = None,
    max_workers: int | None = None,
    progress: Progress | None = None,
    operating_range: bool = False,
    laws: Mapping[str, float] | None = None,
    radius: float | None = None,
    max_rows: int = 50_000,
) -> FitResult | GroupedFit | Comparison | RangeFit:
    """Fit ``model`` (a registry or report name; ``"all"``: every model, ranked) to
    ``data``.

    - ``channels``: fitted outputs among ``fx``, ``fy``, ``mz``.
    - ``fix``: parameters held fixed, a list of names (at their value in ``initial``) or a
      dict ``name -> value``; ``free``: the parameters to fit (default: all not fixed).
    - ``initial``: start values and the values of fixed parameters (default: the report's
      FR70-14 tyre in ``data.units``); ``start_from_data`` (default) starts ``Cs``,
      ``Calpha`` from the slopes at the origin and the friction coefficients from the
      peak force over the load.
    - ``bounds``: ``name -> (lower, upper)`` replacing the defaults (stiffnesses and ``L``
      within a factor 10 of the start, friction 0.05..3, ``As`` 0..1/(largest sliding
      speed)); ``scales``: ``channel -> scale`` replacing the channel range in the
      residual scaling.
    - ``starts``: Levenberg-Marquardt runs from the best samples of the global stage
      (``global_samples``, default 32 per free parameter); ``identifiability``: fix and
      report parameters the data do not determine (default on).
    - ``kfold``: k-fold held-out metrics by whole sweep segments (default
      :data:`DEFAULT_KFOLD`, 0: none; the command line has the same default); with fewer
      sweeps than ``kfold`` (but at least 2), one fold per sweep (leave one sweep out).
    - ``group_by``: ``"load"`` (load levels, ``relative_gap``), ``"pressure"``,
      ``"camber"``, a tuple of these (every combination of levels, e.g.
      ``("load", "pressure", "camber")``), ``"column"`` (the ``group`` column) or labels
      per row: one fit per group (:class:`GroupedFit`, groups in sorted label order).
      A one-tyre fit has no camber or pressure law: data with several camber or
      pressure levels in one fitted group are refused (group by them, or fit with
      ``operating_range=True``).
    - ``executor``, ``max_workers``, ``progress``: as in :func:`fit_many` (several groups
      or models run on a local thread pool by default; no ``__main__`` guard needed).

    - ``operating_range=True``: one tyre and one set of operating-range laws over every
      row, all loads, pressures and cambers at once (:func:`fit_operating_range`, which
      takes ``channels``, ``fix``, ``free``, ``initial``, ``laws``, ``radius``,
      ``max_rows`` and ``relative_gap``; returns a :class:`RangeFit`).

    Returns a :class:`FitResult` (one model, no groups), a :class:`GroupedFit`, a
    :class:`Comparison` (``model="all"``) or a :class:`RangeFit`
    (``operating_range=True``). Raises :class:`FitError` (unknown model,
    parameter or channel, too little data, a constant channel, ...) or the core's
    ``ParameterError``.
    """
    if operating_range:
        if group_by is not None:
            raise FitError(
                "operating_range=True fits every group with one parameter set; "
                "group_by does not apply"
            )
        return fit_operating_range(
            data,
            model,
            channels=channels,
            fix=fix,
            free=free,
            initial=initial,
            laws=laws,
            radius=radius,
            max_rows=max_rows,
            relative_gap=relative_gap,
        )
    task = {
        "data": data,
        "model": model,
        "channels": channels,
        "fix": fix,
        "free": free,
        "initial": initial,
        "bounds": bounds,
        "scales": scales,
        "starts": starts,
        "global_samples": global_samples,
        "identifiability": identifiability,
        "start_from_data": start_from_data,
        "kfold": kfold,
        "group_by": group_by,
        "relative_gap": relative_gap,
    }
    return fit_many([task], executor=executor, max_workers=max_workers, progress=progress)[0]


def _one_level(data: FitData, group: Any) -> None:
    """Refuse data whose camber or pressure holds more than one level: a one-tyre fit
    takes neither, so it would average over them without saying so."""
    for name in ("camber", "pressure"):
        if getattr(data, name) is None or len(data) == 0:
            continue
        levels = data.levels(name)
        if len(levels) > 1:
            where = "" if group is None else f" (group {group})"
            raise FitError(
                f"the data{where} hold {levels.describe()}; a one-tyre fit has no {name} "
                f"law: fit the operating range (operating_range=True), one level at a time "
                f"with group_by=\"{name}\" (or group_by=(\"load\", \"pressure\", \"camber\")), "
                "or select one level with data.subset(...)"
            )


def compare(data: FitData, **kwargs: Any) -> Comparison:
    """All five models fitted to ``data`` and ranked (:func:`fit` with ``model="all"``)."""
    result = fit(data, "all", **kwargs)
    assert isinstance(result, Comparison)
    return result

"""``tiretrac fit``: one model (or all, ranked) fitted to measured data in a CSV file."""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from typing import IO, Any

from .._tiretrac import MODEL_NAMES, FitError, TireParams
from ..fitting.api import DEFAULT_KFOLD, fit
from ..fitting.data import COLUMN_KEYS, LEVEL_KEYS, FitData, _mapping, load_csv
from ..fitting.parallel import Progress
from ..fitting.procedures import (
    REPORT_OVER_THE_ROAD_REDUCTION,
    braking_stiffness,
    cornering_stiffness,
)
from ..fitting.report import _clean
from ..units import UnitSystem


def _parse_fix(text: str | None) -> dict[str, float | None]:
    out: dict[str, float | None] = {}
    if not text:
        return out
    for part in text.split(","):
        part = part.strip()
        if not part:
            continue
        name, sep, value = part.partition("=")
        name = name.strip()
        if not sep:
            out[name] = None
            continue
        try:
            out[name] = float(value) if value.strip().lower() not in ("inf", "rigid") else math.inf
        except ValueError:
            raise FitError(f"--fix {part!r}: {value!r} is not a number") from None
    return out


def _parse_pairs(text: str | None, what: str) -> dict[str, str]:
    out: dict[str, str] = {}
    for part in (text or "").split(","):
        part = part.strip()
        if not part:
            continue
        name, sep, value = part.partition("=")
        if not sep:
            raise FitError(f"{what} {part!r}: expected NAME=VALUE")
        out[name.strip()] = value.strip()
    return out


def add_fit(subparsers: Any) -> None:
    """The ``tiretrac fit`` subcommand."""
    p = subparsers.add_parser(
        "fit",
        help="fit a model (or all five) to measured data in a CSV file",
        description="Fit one of the five models (or all, ranked) to measured steady-state tyre "
        "data: units and sign convention converted on import, rows with missing or non-finite "
        "values reported and excluded, bounded multi-start Levenberg-Marquardt, identifiability "
        "report, standard errors, RMSE/nRMSE per channel, k-fold held-out metrics by sweep "
        "segments. Parameters come out in --units (default si).",
    )
    p.add_argument(
        "--model",
        required=True,
        help="model to fit: " + ", ".join(MODEL_NAMES) + " (or a report name), or 'all'",
    )
    p.add_argument("--data", required=True, metavar="FILE.csv", help="CSV file with a header row")
    p.add_argument(
        "--columns",
        default=None,
        metavar="KEY=COL,...",
        help="column mapping, keys "
        + ", ".join(COLUMN_KEYS)
        + " (e.g. sx=SL,alpha=SA,fz=FZ,v=V,fx=FX,fy=FY,mz=MZ); unmapped keys use "
        "their own name",
    )
    p.add_argument(
        "--convention",
        default="report",
        help="sign convention of the data: report, iso8855 (iso, tydex), sae-j670 "
        "(sae) (default: %(default)s)",
    )
    p.add_argument(
        "--slip-unit",
        default="ratio",
        choices=["ratio", "percent"],
        help="unit of the slip column (the slip in the convention's sense) (default: %(default)s)",
    )
    p.add_argument(
        "--angle-unit",
        default="rad",
        choices=["rad", "deg"],
        help="unit of the slip-angle column (default: %(default)s)",
    )
    p.add_argument(
        "--speed-unit",
        default="m/s",
        choices=["m/s", "km/h", "mph", "ft/s"],
        help="unit of the speed column (default: %(default)s)",
    )
    p.add_argument(
        "--force-unit",
        default="N",
        choices=["N", "kN", "lbf"],
        help="unit of the force columns (default: %(default)s)",
    )
    p.add_argument(
        "--moment-unit",
        default=None,
        choices=["N*m", "kN*m", "lbf*in", "lbf*ft"],
        help="unit of the moment column (default: N*m, or lbf*in for lbf forces)",
    )
    p.add_argument(
        "--pressure-unit",
        default="Pa",
        choices=["Pa", "kPa", "bar", "psi"],
        help="unit of the inflation pressure column (default: %(default)s)",
    )
    p.add_argument(
        "--v",
        type=float,
        default=None,
        help="constant speed (in --speed-unit) when the file has no speed column",
    )
    p.add_argument(
        "--units",
        default="si",
        choices=["si", "report"],
        help="units of the fitted parameters: si (N, m, m/s) or report (lb, in, ft/s) "
        "(default: %(default)s)",
    )
    p.add_argument(
        "--channels",
        default="fx,fy",
        help="fitted channels among fx, fy, mz (default: %(default)s)",
    )
    p.add_argument(
        "--fix",
        default=None,
        metavar="NAME[=VALUE],...",
        help="parameters held fixed (value in --units; without a value: the start value)",
    )
    p.add_argument(
        "--free",
        default=None,
        metavar="NAME,...",
        help="parameters to fit (default: every parameter not fixed)",
    )
    p.add_argument(
        "--tire",
        default=None,
        metavar="FILE",
        help="start values (tyre file, .toml or .json, as for the other commands; "
        "default: the report's FR70-14 tyre in --units)",
    )
    p.add_argument("--bounds", default=None, metavar="NAME=LO:HI,...", help="parameter bounds")
    p.add_argument(
        "--scales",
        default=None,
        metavar="CH=SCALE,...",
        help="residual scale per channel (default: the channel's measured range)",
    )
    p.add_argument(
        "--starts",
        type=int,
        default=6,
        help="Levenberg-Marquardt runs from the best global samples (default: %(default)s)",
    )
    p.add_argument(
        "--kfold",
        type=int,
        default=DEFAULT_KFOLD,
        help="k-fold held-out metrics by whole sweep segments, one fold per sweep when there "
        "are fewer sweeps; each fold is one more fit; 0: none (default: %(default)s, as "
        "in Python)",
    )
    p.add_argument(
        "--group-by",
        default=None,
        metavar="load|pressure|camber|COLUMN",
        help="fit per group: 'load', 'pressure' or 'camber' (their levels), a combination "
        "such as 'load,pressure,camber', or a CSV column",
    )
    p.add_argument(
        "--operating-range",
        action="store_true",
        help="fit one tyre and one set of operating-range laws (load, pressure, camber) "
        "on every row, all groups at once; --fix and --free also take law parameters",
    )
    p.add_argument(
        "--max-rows",
        type=int,
        default=50_000,
        help="with --operating-range: rows the optimiser uses at most, an even subsample "
        "(0: all; the metrics use every row) (default: %(default)s)",
    )
    p.add_argument(
        "--save",
        default=None,
        metavar="FILE.json",
        help="with --operating-range: also write the fitted tyre and laws (RangeFit.save)",
    )
    p.add_argument(
        "--over-the-road",
        type=float,
        default=None,
        metavar="REDUCTION",
        nargs="?",
        const=REPORT_OVER_THE_ROAD_REDUCTION,
        help="also report the over-the-road traction stiffnesses, the slopes at the "
        "origin reduced by REDUCTION (the report's 0.2 without a value)",
    )
    p.add_argument(
        "--format",
        default="text",
        choices=["text", "json"],
        help="output: text report or one JSON object (default: %(default)s)",
    )
    p.add_argument(
        "--plot",
        default=None,
        metavar="FILE",
        help="also save a plot of data and fitted curves per channel (PNG, SVG, PDF)",
    )
    p.add_argument(
        "--workers",
        type=int,
        default=None,
        help="threads for several groups or models (default: one per core)",
    )
    p.add_argument(
        "--progress",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="progress bar on stderr (default: only when stderr is a terminal)",
    )
    p.set_defaults(run=run_fit)


def _progress_bar(enabled: bool) -> Progress | None:
    if not enabled:
        return None

    def bar(done: int, total: int, what: str) -> None:
        width = 30
        filled = int(width * done / max(total, 1))
        end = "\n" if done >= total else ""
        sys.stderr.write(
            f"\r[{'#' * filled}{'.' * (width - filled)}] {done}/{total} {what:<28}{end}"
        )
        sys.stderr.flush()

    return bar


def _procedures(data: FitData, reduction: float | None) -> dict[str, Any]:
    """The report's slopes at the origin per load cluster (the report reads them per
    load, Figures 27 and 28), with the over-the-road values when a reduction is given."""
    loads = []
    for fz, part in data.groups("load"):
        entry: dict[str, Any] = {"fz": fz, "rows": len(part)}
        for name, fn in (
            ("braking_stiffness", braking_stiffness),
            ("cornering_stiffness", cornering_stiffness),
        ):
            try:
                entry[name] = fn(part, over_the_road=reduction).to_dict()
            except ValueError as e:
                entry[name] = {"error": str(e)}
        loads.append(entry)
    return {"over_the_road_reduction": reduction, "loads": loads}


def run_fit(args: argparse.Namespace, out: IO[str]) -> int:
    """Run ``tiretrac fit``."""
    from ..units import load_tire

    units = UnitSystem.parse(args.units)
    try:
        os.stat(args.data)
    except OSError as e:
        raise FitError(f"data file {args.data}: cannot read it: {e.strerror or e}") from None
    data = load_csv(
        args.data,
        args.columns,
        v=args.v,
        convention=args.convention,
        slip_unit=args.slip_unit,
        angle_unit=args.angle_unit,
        speed_unit=args.speed_unit,
        force_unit=args.force_unit,
        moment_unit=args.moment_unit,
        pressure_unit=args.pressure_unit,
        units=units,
    )
    initial = units.tire() if args.tire is None else load_tire(args.tire, units)[0]
    fix = _parse_fix(args.fix)
    if args.operating_range:
        return _run_operating_range(args, data, initial, fix, units, out)
    if args.save is not None:
        raise FitError("--save: only with --operating-range (a one-tyre fit: --format json)")
    for k in fix:
        if k not in TireParams.FIELDS:
            raise FitError(
                f"--fix: unknown tire parameter '{k}'; "
                f"known parameters: {', '.join(TireParams.FIELDS)}"
            )
    initial = initial.replace(**{k: v for k, v in fix.items() if v is not None})
    bounds = {}
    for k, v in _parse_pairs(args.bounds, "--bounds").items():
        lo, _, hi = v.partition(":")
        try:
            bounds[k] = (float(lo), float(hi))
        except ValueError:
            raise FitError(f"--bounds {k}={v}: expected LO:HI") from None
    scales = {k: float(v) for k, v in _parse_pairs(args.scales, "--scales").items()}
    channels = [c.strip() for c in args.channels.split(",") if c.strip()]
    group_by: Any = None
    keys = [k.strip() for k in (args.group_by or "").split(",") if k.strip()]
    if keys and all(k in LEVEL_KEYS for k in keys):
        group_by = tuple(keys) if len(keys) > 1 else keys[0]
    elif args.group_by is not None:
        data = load_csv(
            args.data,
            {**_mapping(args.columns), "group": args.group_by},
            v=args.v,
            convention=args.convention,
            slip_unit=args.slip_unit,
            angle_unit=args.angle_unit,
            speed_unit=args.speed_unit,
            force_unit=args.force_unit,
            moment_unit=args.moment_unit,
            pressure_unit=args.pressure_unit,
            units=units,
        )
        group_by = "column"
    enabled = args.progress if args.progress is not None else sys.stderr.isatty()
    result = fit(
        data,
        args.model,
        channels=channels,
        fix=list(fix),
        initial=initial,
        free=None if args.free is None else [x.strip() for x in args.free.split(",") if x.strip()],
        bounds=bounds or None,
        scales=scales or None,
        starts=args.starts,
        kfold=args.kfold,
        group_by=group_by,
        max_workers=args.workers,
        progress=_progress_bar(enabled),
    )
    procedures = _procedures(data, args.over_the_road)
    if _write(result, args, data, units, out, {"procedures": procedures}):
        out.write(
            "\nthe report's procedures (slopes at the origin"
            + (
                ""
                if args.over_the_road is None
                else f", over-the-road reduction {args.over_the_road:g}"
            )
            + "):\n"
        )
        for entry in procedures["loads"]:
            out.write(f"  Fz = {entry['fz']:.6g} {units.force} ({entry['rows']} rows):\n")
            for name in ("braking_stiffness", "cornering_stiffness"):
                p = entry[name]
                if "error" in p:
                    out.write(f"    {name}: not available ({p['error']})\n")
                    continue
                rng = "sx" if name == "braking_stiffness" else "tan(alpha)"
                otr = (
                    ""
                    if p["over_the_road"] is None
                    else f", over the road {p['over_the_road']:.6g}"
                )
                out.write(
                    f"    {name}: {p['value']:.6g} (+- {p['stderr']:.3g}) "
                    f"from {p['points']} points, "
                    f"{rng} in [{p['x_min']:.4g}, {p['x_max']:.4g}]{otr}\n"
                )
    if args.plot:
        import matplotlib

        matplotlib.use("Agg")
        result.plot(args.plot)
    return 0


def _run_operating_range(
    args: argparse.Namespace,
    data: FitData,
    initial: TireParams,
    fix: dict[str, float | None],
    units: UnitSystem,
    out: IO[str],
) -> int:
    """``tiretrac fit --operating-range``: one tyre and its laws on every row."""
    for flag, given in (
        ("--group-by", args.group_by is not None),
        ("--bounds", args.bounds is not None),
        ("--scales", args.scales is not None),
        ("--plot", args.plot is not None),
        ("--kfold", args.kfold != DEFAULT_KFOLD),
        ("--starts", args.starts != 6),
        ("--over-the-road", args.over_the_road is not None),
    ):
        if given:
            raise FitError(f"{flag} does not apply to --operating-range")
    channels = [c.strip() for c in args.channels.split(",") if c.strip()]
    free = None if args.free is None else [x.strip() for x in args.free.split(",") if x.strip()]
    result = fit(
        data,
        args.model,
        operating_range=True,
        channels=channels,
        fix=fix or None,
        initial=initial,
        free=free,
        max_rows=args.max_rows,
    )
    if args.save is not None:
        result.save(args.save)
    _write(result, args, data, units, out, {})
    return 0


def _write(
    result: Any,
    args: argparse.Namespace,
    data: FitData,
    units: UnitSystem,
    out: IO[str],
    extra: dict[str, Any],
) -> bool:
    """Write ``result`` as one JSON object (``to_dict()`` with ``extra``, the levels of
    the data and what was read) or as its text report with the levels; returns whether
    the text form was written (the caller may add to it)."""
    levels = [
        data.levels(k) for k in LEVEL_KEYS if k == "load" or getattr(data, k) is not None
    ]
    if args.format == "json":
        obj = result.to_dict()
        obj.update(extra)
        obj["levels"] = {
            lv.name: {"centres": list(lv.labels), "counts": list(lv.counts)} for lv in levels
        }
        obj["data"] = {
            "file": str(args.data),
            "rows": len(data) + len(data.excluded),
            "used": len(data),
            "excluded": len(data.excluded),
            "units": units.value,
        }
        json.dump(_clean(obj), out, indent=2, allow_nan=False)
        out.write("\n")
        return False
    out.write(result.report() + "\n")
    out.write("\nlevels of the data (density clustering; centre and rows):\n")
    for lv in levels:
        out.write(f"  {lv.describe()}\n")
    return True

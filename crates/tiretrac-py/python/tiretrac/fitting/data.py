"""Measured data for the fits: :class:`FitData` and its import from CSV files, arrays
and pandas frames (units and sign convention converted, bad rows reported and left out)."""

from __future__ import annotations

import csv
import math
import os
from collections.abc import Mapping
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from .. import _tiretrac
from .._tiretrac import FitError
from ..units import UnitSystem

#: Channels that can be fitted.
CHANNELS = ("fx", "fy", "mz")
#: Keys of a column mapping: operating point, channels, optional ``camber`` and
#: ``pressure`` (inflation pressure) columns, and optional ``weight``, ``segment``
#: (sweep id) and ``group`` columns.
COLUMN_KEYS = (
    "sx",
    "alpha",
    "fz",
    "v",
    "fx",
    "fy",
    "mz",
    "camber",
    "pressure",
    "weight",
    "segment",
    "group",
)
#: Held variables whose levels :meth:`FitData.levels` finds and :meth:`FitData.groups`
#: groups by.
LEVEL_KEYS = ("load", "pressure", "camber")
#: A combination of levels with fewer than this share of the rows of the largest is
#: transition samples between held points, not a held point of its own.
TRANSITION_SHARE = 0.02
#: Default minimum separation of two levels: a fraction of the largest load or pressure
#: (rigs hold them within a few percent, and steps between levels are larger), and an
#: absolute camber step [rad] (0.5 deg: camber levels are whole degrees apart).
LEVEL_SEPARATION = {"load": 0.05, "pressure": 0.05, "camber": math.radians(0.5)}


@dataclass(frozen=True)
class Levels:
    """The levels of a held variable (:meth:`FitData.levels`): ``name`` (``"load"``,
    ``"pressure"`` or ``"camber"``), the level of each row (``ids``, ordered by centre),
    each level's ``centres`` (median of its held samples, in the data's units) and
    ``counts`` (rows, transition samples between levels included), and ``labels``: the
    centres rounded to the fewest significant digits (at least 4) that keep them
    distinct, the group labels of :meth:`FitData.groups`."""

    name: str
    ids: np.ndarray
    centres: tuple[float, ...]
    counts: tuple[int, ...]
    labels: tuple[float, ...]

    def __len__(self) -> int:
        return len(self.centres)

    def describe(self) -> str:
        """``"load: 3 levels, 1000 (420 rows), 2500 (431 rows), 4000 (417 rows)"``."""
        cells = ", ".join(f"{lab:g} ({n} rows)" for lab, n in zip(self.labels, self.counts))
        return f"{self.name}: {len(self)} level{'s' if len(self) != 1 else ''}, {cells}"


def clean_labels(centres: Any, digits: int = 4) -> tuple[float, ...]:
    """``centres`` rounded to ``digits`` significant digits, more where two would
    coincide (``520.5948000000011`` -> ``520.6``); a centre below ``1e-3`` of the
    largest in magnitude is ``0.0`` (a camber level of ``-3.7e-06`` rad is the zero
    level measured with noise)."""
    values = [float(c) for c in centres]
    largest = max((abs(v) for v in values), default=0.0)
    values = [0.0 if abs(v) < 1e-3 * largest else v for v in values]
    for d in range(digits, 18):
        out = tuple(float(f"{v:.{d}g}") + 0.0 for v in values)
        if len(set(out)) == len(set(values)):
            return out
    return tuple(values)

_FLOAT = np.float64


@dataclass(frozen=True)
class FitData:
    """Measured data in the report's frame and one unit system (see :func:`load_csv`).

    Arrays have one entry per kept row: ``sx`` [-], ``alpha`` [rad], ``fz`` [force,
    positive], ``v`` [speed], measured ``fx``, ``fy`` [force] and ``mz`` [force x
    length] (``None`` when absent), ``weight``, ``segment`` (sweep id, detected unless
    given), ``row`` (index of the row in the source), ``group`` (group label per row,
    from a ``group`` column, or ``None``), ``camber`` [rad] (the inclination angle in
    the data's sign convention) and ``pressure`` (inflation pressure, Pa in SI units,
    psi in report units), ``None`` when the data have no such column. ``excluded``
    lists ``(row, reason)`` of the rows left out (non-finite, missing, outside the
    models' domain).

    Camber and pressure are data columns, group keys (``groups("camber")``,
    ``groups(("load", "pressure", "camber"))``) and part of :meth:`arrays` (the columns
    the Rust fit reads): the operating-range fit (``fit(..., operating_range=True)``)
    evaluates every row at its own, and a one-tyre fit of data that hold more than one
    camber or pressure level is refused (:func:`~tiretrac.fitting.fit` asks to group by
    them)."""

    sx: np.ndarray
    alpha: np.ndarray
    fz: np.ndarray
    v: np.ndarray
    fx: np.ndarray | None
    fy: np.ndarray | None
    mz: np.ndarray | None
    weight: np.ndarray
    segment: np.ndarray
    row: np.ndarray
    units: UnitSystem = UnitSystem.SI
    excluded: tuple[tuple[int, str], ...] = ()
    group: np.ndarray | None = None
    source: str = ""
    camber: np.ndarray | None = None
    pressure: np.ndarray | None = None

    def __len__(self) -> int:
        return int(self.sx.shape[0])

    def channel(self, name: str) -> np.ndarray | None:
        """The measured values of channel ``name`` (``"fx"``, ``"fy"``, ``"mz"``)."""
        if name not in CHANNELS:
            raise FitError(f"unknown channel '{name}'; known channels: fx, fy, mz")
        return getattr(self, name)

    def subset(self, index: npt.ArrayLike) -> FitData:
        """The rows ``index`` (integer indices or a boolean mask)."""
        idx = np.asarray(index)
        pick = lambda a: None if a is None else a[idx]  # noqa: E731
        return replace(
            self,
            sx=self.sx[idx],
            alpha=self.alpha[idx],
            fz=self.fz[idx],
            v=self.v[idx],
            fx=pick(self.fx),
            fy=pick(self.fy),
            mz=pick(self.mz),
            weight=self.weight[idx],
            segment=self.segment[idx],
            row=self.row[idx],
            group=pick(self.group),
            camber=pick(self.camber),
            pressure=pick(self.pressure),
            excluded=(),
        )

    def load_clusters(self, relative_gap: float = 0.05) -> tuple[np.ndarray, list[float]]:
        """Cluster id of each row by load and the centre of each cluster: the load
        levels of :meth:`levels` (density clustering, robust to transition samples;
        levels closer than ``relative_gap`` times the largest load are one)."""
        lv = self.levels("load", relative_gap)
        return lv.ids, list(lv.centres)

    def levels(self, name: str = "load", separation: float | None = None) -> Levels:
        """The levels of the held variable ``name`` (``"load"``, ``"pressure"``,
        ``"camber"``) by density clustering of its values (the Rust
        ``tiretrac_fit::level_clusters``): a level is a peak of the smoothed histogram,
        and transition samples between two levels (a load ramping from one to the next)
        neither bridge them nor form a level of their own. ``separation``: the smallest
        step between two levels, relative to the largest value for load and pressure
        (default 0.05), absolute in radians for camber (default 0.5 deg). Raises
        :class:`FitError` for an unknown name or a column the data do not have."""
        if name not in LEVEL_KEYS:
            raise FitError(f"unknown level {name!r}; known: {', '.join(LEVEL_KEYS)}")
        values = self.fz if name == "load" else getattr(self, name)
        if values is None:
            raise FitError(f"the data have no {name} column (map one with {name}=COLUMN)")
        sep = LEVEL_SEPARATION[name] if separation is None else float(separation)
        if name != "camber":
            finite = values[np.isfinite(values)]
            sep *= float(np.max(np.abs(finite))) if finite.size else 0.0
        ids, centres, counts = _tiretrac.fit_level_clusters(
            np.ascontiguousarray(values, dtype=_FLOAT), sep
        )
        return Levels(
            name=name,
            ids=np.asarray(ids),
            centres=tuple(float(c) for c in centres),
            counts=tuple(int(n) for n in counts),
            labels=clean_labels(centres),
        )

    def groups(
        self, by: str | tuple[str, ...] | list[str] | npt.ArrayLike = "load",
        relative_gap: float = 0.05,
    ) -> list[tuple[Any, FitData]]:
        """Split into ``(label, data)``, labels in sorted order: ``by="load"``,
        ``"pressure"`` or ``"camber"`` by the levels of :meth:`levels` (label: the
        rounded level centre, e.g. ``520.6``; ``relative_gap`` the load's level
        separation), a tuple of those (or ``"load,pressure,camber"``) by their
        combinations (label: a tuple of centres; a combination with fewer than 2 % of
        the rows of the largest is transition samples between held points, whose load,
        pressure and camber levels come from different points, and is left out),
        ``by="column"`` by the ``group`` column of the import, or by an array of
        labels, one per row."""
        keys: tuple[str, ...] | None = None
        if isinstance(by, str) and by != "column":
            keys = tuple(k.strip() for k in by.split(",") if k.strip())
        elif isinstance(by, (tuple, list)) and by and all(isinstance(k, str) for k in by):
            keys = tuple(by)  # type: ignore[arg-type]
        if keys is not None:
            unknown = [k for k in keys if k not in LEVEL_KEYS]
            if unknown or not keys:
                raise FitError(
                    f"group_by must be 'load', 'pressure', 'camber' (or a tuple of them), "
                    f"'column' or an array of labels, not {by!r}"
                )
            by_key, combos = self.level_combinations(keys, relative_gap)
            levels = [by_key[k] for k in keys]
            out = []
            largest = max((len(rows) for rows in combos.values()), default=0)
            for combo in combos:
                if len(keys) > 1 and len(combos[combo]) < TRANSITION_SHARE * largest:
                    continue  # transition samples between held points
                label = tuple(lv.labels[k] for lv, k in zip(levels, combo))
                out.append((label[0] if len(keys) == 1 else label, self.subset(combos[combo])))
            return out
        if isinstance(by, str):
            if self.group is None:
                raise FitError(
                    "the data have no group column (map one with columns={'group': ...})"
                )
            labels = self.group
        else:
            labels = np.asarray(by)
            if labels.shape != (len(self),):
                raise FitError(
                    f"{labels.shape[0] if labels.ndim else 0} group labels for {len(self)} rows"
                )
        out = []
        for label in _unique(labels):
            out.append((label, self.subset(labels == label)))
        return out

    def level_combinations(
        self, keys: tuple[str, ...] | list[str], relative_gap: float = 0.05
    ) -> tuple[dict[str, Levels], dict[tuple[int, ...], list[int]]]:
        """The levels of each held variable of ``keys`` (:meth:`levels`; ``relative_gap``
        the load's separation) and the rows of each combination of their level ids, in
        sorted order. A combination with fewer than :data:`TRANSITION_SHARE` of the rows
        of the largest is transition samples between held points (its load, pressure and
        camber levels come from different points)."""
        levels = {k: self.levels(k, relative_gap if k == "load" else None) for k in keys}
        combos: dict[tuple[int, ...], list[int]] = {}
        for i, combo in enumerate(zip(*(levels[k].ids.tolist() for k in keys), strict=True)):
            combos.setdefault(combo, []).append(i)
        return levels, {c: combos[c] for c in sorted(combos)}

    def arrays(self) -> dict[str, np.ndarray]:
        """The report-frame columns as the Rust fit takes them."""
        d = {
            "sx": self.sx,
            "alpha": self.alpha,
            "fz": self.fz,
            "v": self.v,
            "weight": self.weight,
            "segment": self.segment.astype(_FLOAT),
        }
        for c in (*CHANNELS, "camber", "pressure"):
            col = getattr(self, c)
            if col is not None:
                d[c] = col
        return {k: np.ascontiguousarray(v, dtype=_FLOAT) for k, v in d.items()}

    def to_pandas(self) -> Any:
        """The kept rows as a ``pandas.DataFrame`` (report frame, :attr:`units`)."""
        import pandas as pd

        cols: dict[str, Any] = {
            "row": self.row,
            "sx": self.sx,
            "alpha": self.alpha,
            "fz": self.fz,
            "v": self.v,
        }
        for c in (*CHANNELS, "camber", "pressure"):
            col = getattr(self, c)
            if col is not None:
                cols[c] = col
        cols["weight"] = self.weight
        cols["segment"] = self.segment
        if self.group is not None:
            cols["group"] = self.group
        return pd.DataFrame(cols)


def _unique(labels: np.ndarray) -> list[Any]:
    """The distinct labels, sorted (by value, or by text for labels of mixed types)."""
    seen: list[Any] = []
    for x in labels.tolist():
        if x not in seen:
            seen.append(x)
    try:
        return sorted(seen)
    except TypeError:
        return sorted(seen, key=str)


def _units_default(moment_unit: str | None, force_unit: str) -> str:
    if moment_unit is not None:
        return moment_unit
    return {"N": "N*m", "kN": "kN*m", "lbf": "lbf*in", "lb": "lbf*in"}.get(force_unit, "N*m")


def from_arrays(
    *,
    sx: npt.ArrayLike,
    alpha: npt.ArrayLike,
    fz: npt.ArrayLike,
    v: npt.ArrayLike,
    fx: npt.ArrayLike | None = None,
    fy: npt.ArrayLike | None = None,
    mz: npt.ArrayLike | None = None,
    weight: npt.ArrayLike | None = None,
    segment: npt.ArrayLike | None = None,
    group: npt.ArrayLike | None = None,
    camber: npt.ArrayLike | None = None,
    pressure: npt.ArrayLike | None = None,
    convention: str = "report",
    slip_unit: str = "ratio",
    angle_unit: str = "rad",
    speed_unit: str = "m/s",
    force_unit: str = "N",
    moment_unit: str | None = None,
    pressure_unit: str = "Pa",
    units: UnitSystem | str = UnitSystem.SI,
    source: str = "arrays",
) -> FitData:
    """:class:`FitData` from arrays (scalars broadcast) given in ``convention``
    (``"report"``, ``"iso8855"``/``"iso"``/``"tydex"``, ``"sae_j670"``/``"sae"``/
    ``"sae-j670"``) and the named units: ``slip_unit`` ``ratio``/``percent`` (the slip in
    the convention's own sense: SAE and ISO slip ratios are ``-sx``), ``angle_unit``
    ``rad``/``deg``, ``speed_unit`` ``m/s``/``km/h``/``mph``/``ft/s``, ``force_unit``
    ``N``/``kN``/``lbf``, ``moment_unit`` ``N*m``/``kN*m``/``lbf*in``/``lbf*ft`` (default:
    the force unit times m, or in for lbf); converted to ``units`` (``"si"`` N, m, m/s or
    ``"report"`` lb, in, ft/s), the units of the fitted parameters. ``camber`` (the
    inclination angle) is in ``angle_unit`` and kept in the data's sign convention
    (converted to rad); ``pressure`` (inflation pressure) in ``pressure_unit``
    ``Pa``/``kPa``/``bar``/``psi``, converted to the pressure unit of ``units`` (Pa in
    SI, psi in report units).

    Rows with a missing or non-finite value in any given column, or outside the models'
    domain (``sx > 1``, ``|alpha| >= 90 deg``, a negative load after conversion), are
    left out and listed in :attr:`FitData.excluded`, as are rows with a non-finite
    camber or a pressure that is not finite and positive; raises :class:`FitError` for
    an unknown unit or convention or columns of different lengths."""
    system = UnitSystem.parse(units)
    given = {
        "sx": sx,
        "alpha": alpha,
        "fz": fz,
        "v": v,
        "fx": fx,
        "fy": fy,
        "mz": mz,
        "weight": weight,
        "camber": camber,
        "pressure": pressure,
    }
    present = {k: np.asarray(x, dtype=_FLOAT) for k, x in given.items() if x is not None}
    try:
        shape = np.broadcast_shapes(*(a.shape for a in present.values()))
    except ValueError as e:
        raise FitError(f"columns of different lengths: {e}") from None
    if len(shape) > 1:
        raise FitError(f"columns must be one-dimensional, not of shape {shape}")
    n = shape[0] if shape else 1
    cols = {
        k: np.ascontiguousarray(np.broadcast_to(a, (n,)), dtype=_FLOAT) for k, a in present.items()
    }
    if segment is not None:
        cols["segment"] = np.ascontiguousarray(
            np.broadcast_to(np.asarray(segment), (n,)), dtype=_FLOAT
        )
    held = {k: cols.pop(k) for k in ("camber", "pressure") if k in cols}
    out = _tiretrac.fit_import(
        cols,
        convention=convention,
        slip_unit=slip_unit,
        angle_unit=angle_unit,
        speed_unit=speed_unit,
        force_unit=force_unit,
        moment_unit=_units_default(moment_unit, force_unit),
        units=system.value,
    )
    row = np.asarray(out["row"])
    excluded = [(int(r), str(why)) for r, why in out["excluded"]]
    extra: dict[str, np.ndarray] = {}
    if "camber" in held:
        extra["camber"] = held["camber"][row] * _ANGLE_FACTOR[angle_unit]
    if "pressure" in held:
        factor = _tiretrac.fit_pressure_factor(pressure_unit, system.value)
        extra["pressure"] = held["pressure"][row] * factor
    keep = np.ones(row.shape, dtype=bool)
    for k, col in extra.items():
        bad = ~np.isfinite(col) if k == "camber" else ~(np.isfinite(col) & (col > 0))
        why = "camber is not finite" if k == "camber" else "pressure is not finite and positive"
        excluded += [(int(r), why) for r in row[bad & keep]]
        keep &= ~bad
    grp = None
    if group is not None:
        g = np.asarray(group)
        grp = np.broadcast_to(g, (n,))[row] if g.ndim else np.full(row.shape, g.item())
    col = lambda k: np.asarray(out[k])[keep] if k in out else None  # noqa: E731
    return FitData(
        sx=col("sx"),  # type: ignore[arg-type]
        alpha=col("alpha"),  # type: ignore[arg-type]
        fz=col("fz"),  # type: ignore[arg-type]
        v=col("v"),  # type: ignore[arg-type]
        fx=col("fx"),
        fy=col("fy"),
        mz=col("mz"),
        weight=col("weight"),  # type: ignore[arg-type]
        segment=col("segment"),  # type: ignore[arg-type]
        row=row[keep],
        units=system,
        excluded=tuple(sorted(excluded)),
        group=None if grp is None else grp[keep],
        source=source,
        camber=extra["camber"][keep] if "camber" in extra else None,
        pressure=extra["pressure"][keep] if "pressure" in extra else None,
    )


#: Factor of an ``angle_unit`` to rad (the names of the Rust import's angle units;
#: the import refuses any other before this is read).
_ANGLE_FACTOR = {
    "deg": math.pi / 180.0,
    "degree": math.pi / 180.0,
    "degrees": math.pi / 180.0,
    "rad": 1.0,
    "radian": 1.0,
    "radians": 1.0,
}


def _mapping(columns: Mapping[str, str] | str | None) -> dict[str, str]:
    """A column mapping ``{key: source column}`` from a dict or ``"sx=SL,alpha=SA"``."""
    if columns is None:
        return {}
    if isinstance(columns, str):
        out = {}
        for part in columns.split(","):
            part = part.strip()
            if not part:
                continue
            key, sep, name = part.partition("=")
            if not sep or not name.strip():
                raise FitError(f"column mapping {part!r}: expected KEY=COLUMN (e.g. sx=SL)")
            out[key.strip()] = name.strip()
        columns = out
    for key in columns:
        if key not in COLUMN_KEYS:
            raise FitError(f"unknown column key {key!r}; known keys: {', '.join(COLUMN_KEYS)}")
    return dict(columns)


def _float(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        return math.nan


def load_csv(
    path: str | os.PathLike[str],
    columns: Mapping[str, str] | str | None = None,
    *,
    v: float | None = None,
    delimiter: str | None = None,
    **conversion: Any,
) -> FitData:
    """:class:`FitData` from a CSV file with a header row. ``columns`` maps the keys
    :data:`COLUMN_KEYS` to header names (a dict or ``"sx=SL,alpha=SA,fz=FZ,..."``); keys
    not mapped are looked up under their own name, and channels without a column are
    absent (as are ``camber`` and ``pressure``). ``v`` gives a constant speed when the
    file has no speed column. ``conversion`` are the convention and unit keywords of
    :func:`from_arrays` (``angle_unit`` also for the camber, ``pressure_unit``), e.g.
    ``load_csv(path, "sx=SL,alpha=SA,fz=FZ,v=V,fx=FX,fy=FY,mz=MZ,camber=IA,pressure=P",
    convention="sae-j670", angle_unit="deg", speed_unit="km/h", pressure_unit="kPa")``.
    Empty cells and text that is not a number count as missing (the row is excluded and
    reported). Raises ``OSError`` for an unreadable file and :class:`FitError` for a
    mapped column that the header lacks."""
    name = str(path)
    mapping = _mapping(columns)
    try:
        text = Path(path).read_text(encoding="utf-8-sig")
    except OSError as e:
        raise OSError(f"data file {name}: cannot read it: {e.strerror or e}") from None
    lines = text.splitlines()
    if not lines:
        raise FitError(f"data file {name} is empty")
    if delimiter is None:
        try:
            delimiter = csv.Sniffer().sniff(lines[0], delimiters=",;\t").delimiter
        except csv.Error:
            delimiter = ","
    rows = list(csv.reader(lines, delimiter=delimiter))
    header = [h.strip() for h in rows[0]]
    body = [r for r in rows[1:] if any(c.strip() for c in r)]
    where = {h: i for i, h in enumerate(header)}

    def column(key: str, required: bool) -> np.ndarray | None:
        src = mapping.get(key, key)
        if src not in where:
            if key in mapping or required:
                raise FitError(
                    f"data file {name}: no column {src!r} for {key} (columns: {', '.join(header)})"
                )
            return None
        i = where[src]
        return np.array([_float(r[i]) if i < len(r) else math.nan for r in body], dtype=_FLOAT)

    def raw_column(key: str) -> np.ndarray | None:
        src = mapping.get(key)
        if src is None:
            return None
        if src not in where:
            raise FitError(f"data file {name}: no column {src!r} for {key}")
        i = where[src]
        return np.array([r[i].strip() if i < len(r) else "" for r in body], dtype=object)

    sx, alpha, fz = column("sx", True), column("alpha", True), column("fz", True)
    speed = column("v", required=False)
    if speed is None:
        if v is None:
            raise FitError(
                f"data file {name}: no speed column "
                "(map one with v=COLUMN or give a constant speed)"
            )
        speed = np.full(len(body), float(v))
    group = raw_column("group")
    if group is not None:
        nums = np.array([_float(g) for g in group])
        if np.all(np.isfinite(nums)):
            group = nums
    segment = column("segment", required=False) if "segment" in mapping else None
    return from_arrays(
        sx=sx,  # type: ignore[arg-type]
        alpha=alpha,  # type: ignore[arg-type]
        fz=fz,  # type: ignore[arg-type]
        v=speed,
        fx=column("fx", False),
        fy=column("fy", False),
        mz=column("mz", False),
        camber=column("camber", False),
        pressure=column("pressure", False),
        weight=column("weight", False) if "weight" in mapping else None,
        segment=segment,
        group=group,
        source=name,
        **conversion,
    )


def from_pandas(
    df: Any, columns: Mapping[str, str] | str | None = None, **conversion: Any
) -> FitData:
    """:class:`FitData` from a ``pandas.DataFrame`` (or any mapping of column name to
    array) with a column mapping as in :func:`load_csv`; ``conversion`` as in
    :func:`from_arrays` (plus ``v`` for a constant speed)."""
    mapping = _mapping(columns)
    v_const = conversion.pop("v", None)
    names = list(df.keys())

    def column(key: str, required: bool) -> Any:
        src = mapping.get(key, key)
        if src in names:
            return np.asarray(df[src], dtype=_FLOAT) if key != "group" else np.asarray(df[src])
        if key in mapping or required:
            raise FitError(f"no column {src!r} for {key} (columns: {', '.join(map(str, names))})")
        return None

    speed = column("v", False)
    if speed is None:
        if v_const is None:
            raise FitError("no speed column (map one with v=COLUMN or give a constant speed v=...)")
        speed = float(v_const)
    return from_arrays(
        sx=column("sx", True),
        alpha=column("alpha", True),
        fz=column("fz", True),
        v=speed,
        fx=column("fx", False),
        fy=column("fy", False),
        mz=column("mz", False),
        camber=column("camber", False),
        pressure=column("pressure", False),
        weight=column("weight", False) if "weight" in mapping else None,
        segment=column("segment", False) if "segment" in mapping else None,
        group=column("group", False) if "group" in mapping else None,
        source="DataFrame",
        **conversion,
    )


def checked(data: Any, channels: Any) -> list[str]:
    """``channels`` without repeats, after checking that ``data`` is a :class:`FitData`
    (``TypeError``) and each channel is known (:class:`FitError`)."""
    if not isinstance(data, FitData):
        raise TypeError(
            "data must be a FitData (see load_csv, from_arrays, from_pandas), "
            f"not {type(data).__name__}"
        )
    chans = list(dict.fromkeys(channels))
    for c in chans:
        if c not in CHANNELS:
            raise FitError(f"unknown channel '{c}'; known channels: fx, fy, mz")
    return chans

"""One tyre over its operating range: :func:`fit_operating_range` (``tt.fit(...,
operating_range=True)``) fits the tyre at a reference condition and the core's
operating-range laws (load, inflation pressure, camber; ``RangeLaws`` of
``tiretrac-core``) as one parameter set on every row, and :class:`RangeFit` predicts any
data with them.

The fit runs in Rust (``tiretrac_fit::range``, GIL released): the group of rows nearest
the reference condition is fitted alone first (the tyre's parameters there), then one
bounded Levenberg-Marquardt run fits the free tyre and law parameters over all rows (an
even subsample of at most ``max_rows``, reported as :attr:`RangeFit.rows_fitted`).
Groups are the load x pressure x camber levels of :meth:`FitData.levels`.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from .. import _tiretrac
from .._tiretrac import FitError, TireParams
from ..units import UnitSystem, _read_table, load_laws, load_tire, save_tire
from .data import LEVEL_KEYS, TRANSITION_SHARE, FitData, checked

__all__ = ["LAW_PARAMETERS", "RangeFit", "RangeModel", "default_laws", "fit_operating_range"]

#: The law parameters, in the core's order (``RangeLaws::PARAMETERS``).
LAW_PARAMETERS: tuple[str, ...] = _tiretrac.LAW_PARAMETERS

#: Share parameters' start values: the FR70-14 worked example's
#: (``RangeLaws::fr70_14``, ``docs/derivations/10-operating-range.md``).
_START_SHARES = {
    "vertical_inflation_share": 0.85,
    "braking_compliance_share": 0.7,
    "cornering_compliance_share": 0.7,
    "static_friction_saturation": 0.2,
    "sliding_friction_saturation": 0.2,
    "carcass_inflation_share": 0.5,
    "ply_steer": 0.0,
    "conicity": 0.0,
    "camber_thrust_factor": 1.0,
    "friction_pressure_slope": 0.0,
    "rolling_resistance": 0.0,
}

#: Reference deflection over the radius assumed for the start laws (a loaded tyre
#: deflects by about a tenth of its radius): ``kz0 = Fz0 / (0.1 R)``, and without a given
#: radius ``R = L0 / (2 sqrt(0.2 - 0.01))``, the radius whose 10 % chord is the start
#: contact length ``L0``.
_DEFLECTION_SHARE = 0.1

#: Nominal pressure used when the data have no pressure column (the pressure laws are
#: then unused): 2 bar in SI units, 29 psi in report units.
_NO_PRESSURE = {UnitSystem.SI: 2.0e5, UnitSystem.REPORT: 29.0}


def default_laws(
    reference_load: float,
    nominal_pressure: float,
    contact_length: float,
    radius: float | None = None,
) -> dict[str, float]:
    """Start laws for a tyre whose parameters hold at ``(reference_load,
    nominal_pressure)`` with contact length ``contact_length`` there: the FR70-14
    example's shares (stiffnesses ``~Fz^0.3``, friction ``~Fz^-0.1``, the thin-disc
    camber thrust, no offsets) and a reference deflection of a tenth of ``radius``
    (default: the radius whose 10 % chord is ``contact_length``)."""
    d = _DEFLECTION_SHARE
    r = float(radius) if radius is not None else contact_length / (2 * math.sqrt(2 * d - d * d))
    laws = {
        "reference_load": float(reference_load),
        "nominal_pressure": float(nominal_pressure),
        "radius": r,
        "vertical_stiffness": float(reference_load) / (d * r),
    }
    laws.update(_START_SHARES)
    return laws


def _level_groups(data: FitData, relative_gap: float) -> tuple[np.ndarray, dict[str, Any]]:
    """Group id per row (-1: transition samples, a combination with under 2 % of the
    rows of the largest) and the levels found."""
    keys = [k for k in LEVEL_KEYS if k == "load" or getattr(data, k) is not None]
    levels, combos = data.level_combinations(keys, relative_gap)
    largest = max((len(rows) for rows in combos.values()), default=0)
    groups = np.full(len(data), -1, dtype=np.int64)
    held = (rows for rows in combos.values() if len(rows) >= TRANSITION_SHARE * largest)
    for i, rows in enumerate(held):
        groups[rows] = i
    return groups, levels


def _middle(centres: Sequence[float]) -> float:
    """The middle level (the lower of the two middle ones for an even count)."""
    s = sorted(centres)
    return float(s[(len(s) - 1) // 2])


@dataclass(frozen=True)
class RangeModel:
    """A model of one tyre over its operating range: the tyre ``params`` at the laws'
    reference condition (``laws["reference_load"]``, ``laws["nominal_pressure"]``,
    zero camber), the 15 law parameters ``laws`` (:data:`LAW_PARAMETERS`) and the
    registry name ``model``, in the unit system ``units``. What a fit
    (a :class:`RangeFit` is one) or a tyre file with a ``laws`` table (:meth:`from_file`)
    describes, evaluated over arrays at any load, pressure and camber.

    Raises ``FitError`` for an unknown model, and the core's ``ParameterError`` for
    laws out of range or a missing law parameter (``FitError``)."""

    model: str
    params: TireParams
    laws: dict[str, float]
    units: UnitSystem = UnitSystem.SI

    def __post_init__(self) -> None:
        if self.model not in _tiretrac.MODEL_NAMES:
            known = ", ".join(_tiretrac.MODEL_NAMES)
            raise FitError(f"unknown model {self.model!r}; known models: {known}")
        if not isinstance(self.params, TireParams):
            raise TypeError(f"params must be a TireParams, not {type(self.params).__name__}")
        object.__setattr__(self, "laws", dict(_tiretrac.range_laws(dict(self.laws))))

    @staticmethod
    def from_file(path: str | os.PathLike[str], model: str | None = None) -> RangeModel:
        """The tyre of tyre file ``path`` with its ``laws`` table (as written by
        :meth:`save_tire`), for ``model`` (default: the file's
        ``model`` key). Raises ``OSError``/``ValueError`` as
        :func:`tiretrac.units.load_tire`, and ``FitError`` for a file without laws or
        without a model."""
        params, units = load_tire(path)
        laws = load_laws(path)
        if laws is None:
            raise FitError(f"tire file {path}: no 'laws' table (a tyre at one condition)")
        if model is None:
            name = _read_table(str(path), Path(path).read_bytes()).get("model")
            if not isinstance(name, str):
                raise FitError(f"tire file {path}: no 'model' key; pass model=")
            model = name
        return RangeModel(model=model, params=params, laws=laws, units=units)

    def save_tire(self, path: str | os.PathLike[str], *, comment: str | None = None) -> Path:
        """Write the tyre file (TOML by ``.toml``, else JSON) that :meth:`from_file`,
        ``--tire`` (the tyre at the reference condition) and
        :func:`tiretrac.units.load_laws` read back exactly. Returns the path."""
        return save_tire(
            self.params, path, self.units, model=self.model, comment=comment, laws=self.laws
        )

    def evaluate(
        self,
        *,
        sx: npt.ArrayLike,
        alpha: npt.ArrayLike | None = None,
        alpha_deg: npt.ArrayLike | None = None,
        fz: npt.ArrayLike,
        v: npt.ArrayLike,
        camber: npt.ArrayLike | None = None,
        camber_deg: npt.ArrayLike | None = None,
        pressure: npt.ArrayLike | None = None,
    ) -> dict[str, np.ndarray]:
        """The tyre at any operating points, report frame and :attr:`units`: ``sx``
        [-], the slip angle ``alpha`` [rad] or ``alpha_deg``, ``fz``, ``v``, the camber
        ``camber`` [rad] or ``camber_deg`` (default 0) and the inflation ``pressure``
        (default the nominal one), broadcast together like the inputs of
        ``Model.evaluate``. Returns ``fx``, ``fy`` (and ``mz``) of the broadcast shape.
        Each point has its own tyre through the laws (the core's ``RangeLaws::point``);
        the core's ``TractionModel::evaluate_ranged_into`` runs the contact kernel on
        eight points at a time, one tyre per lane (AVX2 where the CPU has it), in
        parallel over rayon's pool with the GIL released. Raises ``TypeError`` for
        non-real inputs and the core's domain errors (naming the model) for points
        outside it."""
        cols, shape = _columns(sx, alpha, alpha_deg, fz, v, camber, camber_deg, pressure)
        out = _tiretrac.fit_range_evaluate(self.model, self.params, self.laws, cols)
        return {k: np.asarray(x).reshape(shape) for k, x in out.items()}

    def derivatives(
        self,
        *,
        sx: npt.ArrayLike,
        alpha: npt.ArrayLike | None = None,
        alpha_deg: npt.ArrayLike | None = None,
        fz: npt.ArrayLike,
        v: npt.ArrayLike,
        camber: npt.ArrayLike | None = None,
        camber_deg: npt.ArrayLike | None = None,
        pressure: npt.ArrayLike | None = None,
    ) -> dict[str, dict[str, np.ndarray]]:
        """The exact derivatives of ``fx``, ``fy`` (and ``mz``) with respect to ``sx``,
        ``alpha`` [per rad], ``fz`` (through the laws' load dependence too), ``v``,
        ``camber`` [per rad] and ``pressure``, at the points of :meth:`evaluate` (the same
        inputs, broadcast): ``{"fx": {"sx": array, ..., "pressure": array}, ...}``. The
        core's ``AnyModel::range_derivatives``: the model's dual-number derivatives
        chained with those of the laws, of the camber's equivalent slip angle and of the
        conicity and rolling-resistance forces. Raises as :meth:`evaluate`."""
        cols, shape = _columns(sx, alpha, alpha_deg, fz, v, camber, camber_deg, pressure)
        out = _tiretrac.fit_range_derivatives(self.model, self.params, self.laws, cols)
        return {o: {i: np.asarray(x).reshape(shape) for i, x in d.items()} for o, d in out.items()}


@dataclass(frozen=True, kw_only=True)
class RangeFit(RangeModel):
    """One tyre fitted over its operating range (:func:`fit_operating_range`): the
    :class:`RangeModel` of the fitted tyre and laws (its ``evaluate``, ``derivatives``,
    ``save_tire``) with the fit's report.

    - ``model``: registry name; ``params``: the tyre at the reference condition
      (``laws["reference_load"]``, ``laws["nominal_pressure"]``, zero camber);
      ``laws``: the 15 law parameters (:data:`LAW_PARAMETERS`).
    - ``free``: names of the fitted parameters (tyre and law), ``values``, ``stderr``
      (``None`` at a bound or for a singular information matrix), ``bounds``,
      ``correlation`` (matrix in the order of ``free``); ``held``: parameters held for
      want of influence (or beyond 15), ``undetermined``: fitted ones at a bound or
      correlated beyond 0.999 with another, each ``{"name", "value", "reason"}``.
    - ``pooled``: per channel ``{"rmse", "nrmse", "range"}`` over every row (nRMSE
      relative to the whole range); ``groups``: per load x pressure x camber group its
      ``load``, ``pressure``, ``camber`` (means), ``rows`` and per-channel metrics
      (nRMSE relative to the group's own range); ``mean_group_nrmse``: their mean per
      channel.
    - ``rows``, ``rows_fitted`` (the optimiser's even subsample), ``iterations``,
      ``evaluations``, ``converged``, ``termination``; ``levels``: the levels found
      (``FitData.levels`` per held variable); ``data``: the fitted data.
    """

    free: list[str]
    values: dict[str, float]
    stderr: dict[str, float | None]
    bounds: dict[str, tuple[float, float]]
    correlation: list[list[float | None]]
    held: list[dict[str, Any]]
    undetermined: list[dict[str, Any]]
    pooled: dict[str, dict[str, Any]]
    groups: list[dict[str, Any]]
    mean_group_nrmse: dict[str, float | None]
    rows: int
    rows_fitted: int
    iterations: int
    evaluations: int
    converged: bool
    termination: str
    levels: dict[str, Any] = field(default_factory=dict)
    data: FitData | None = field(default=None, repr=False, compare=False)

    @property
    def nrmse(self) -> dict[str, float | None]:
        """Mean over the groups of the per-group nRMSE, per channel."""
        return dict(self.mean_group_nrmse)

    def predict(
        self, data: FitData | None = None, *, convention: str | None = None
    ) -> dict[str, np.ndarray]:
        """Model ``fx``, ``fy`` (and ``mz`` where the model has one) at every row of
        ``data`` (default: the fitted data) with the fitted tyre and laws, each row at
        its own load, pressure (nominal without a pressure column) and camber (0
        without one). Report frame, in ``data``'s units; ``convention`` (e.g.
        ``"sae-j670"``, ``"iso8855"``) gives the forces in that frame instead."""
        d = self.data if data is None else data
        if d is None:
            raise FitError("no data to predict at")
        if not isinstance(d, FitData):
            raise TypeError(f"data must be a FitData, not {type(d).__name__}")
        if d.units != self.units:
            raise FitError(
                f"the data are in {d.units.value} units, the fit in {self.units.value}: "
                "import them in the fit's units"
            )
        out = _tiretrac.fit_range_evaluate(self.model, self.params, self.laws, d.arrays())
        res = {k: np.asarray(v) for k, v in out.items()}
        if convention is None:
            return res
        from ..conventions import from_report

        # The names of load_csv: "-" read as "_" ("sae-j670").
        name = convention.replace("-", "_")
        flipped = from_report(name, {"fx": res["fx"], "fy": res["fy"], "mz": res.get("mz")})
        return {k: np.asarray(flipped[k]) for k in res}

    @property
    def tire(self) -> RangeModel:
        """The fitted tyre and laws alone, as a :class:`RangeModel` (a fit is one: its
        :meth:`evaluate`, :meth:`derivatives` and :meth:`save_tire` are those)."""
        return RangeModel(model=self.model, params=self.params, laws=self.laws, units=self.units)

    def to_dict(self) -> dict[str, Any]:
        """A JSON-ready dict: model, units, tyre (``params``), laws, the fitted
        parameters with standard errors and bounds, held and undetermined parameters,
        pooled and per-group metrics, and the run."""
        return {
            "model": self.model,
            "units": self.units.value,
            "params": self.params.to_dict(),
            "laws": dict(self.laws),
            "free": list(self.free),
            "values": dict(self.values),
            "stderr": dict(self.stderr),
            "bounds": {k: list(v) for k, v in self.bounds.items()},
            "correlation": self.correlation,
            "held": self.held,
            "undetermined": self.undetermined,
            "pooled": self.pooled,
            "groups": self.groups,
            "mean_group_nrmse": self.mean_group_nrmse,
            "rows": self.rows,
            "rows_fitted": self.rows_fitted,
            "iterations": self.iterations,
            "evaluations": self.evaluations,
            "converged": self.converged,
            "termination": self.termination,
        }

    def save_tire(self, path: str | os.PathLike[str], *, comment: str | None = None) -> Path:
        """Write the fitted tyre as a tyre file (TOML by ``.toml``, else JSON;
        :func:`tiretrac.units.save_tire`): the tyre at the reference condition, which
        ``--tire``, ``TireParams.from_file`` and :func:`tiretrac.load_tire` read, the
        model's name and the ``laws`` table, which :func:`tiretrac.units.load_laws` reads
        back exactly. Returns the path."""
        if comment is None:
            comment = f"{self.model} fitted over its operating range by tiretrac"
        return super().save_tire(path, comment=comment)

    def save(self, path: str | os.PathLike[str]) -> Path:
        """Write :meth:`to_dict` as JSON to ``path``; :meth:`load` reads it back (the
        tyre and laws exactly: JSON floats round-trip). Returns the path."""
        p = Path(path)
        p.write_text(json.dumps(self.to_dict(), indent=2) + "\n", encoding="utf-8")
        return p

    @staticmethod
    def load(path: str | os.PathLike[str]) -> RangeFit:
        """A fit written by :meth:`save` (without its data: pass data to
        :meth:`predict`)."""
        d = json.loads(Path(path).read_text(encoding="utf-8"))
        try:
            return RangeFit._of(
                d, params=TireParams(**d["params"]), units=UnitSystem.parse(d["units"])
            )
        except (KeyError, TypeError, IndexError, AttributeError) as e:
            raise FitError(f"{path}: not a saved operating-range fit ({e})") from None

    @staticmethod
    def _of(d: Mapping[str, Any], **given: Any) -> RangeFit:
        """A fit from the dict of :meth:`to_dict` (or of the Rust fit), ``given``
        replacing entries (``params``, ``units``, ``levels``, ``data``)."""
        return RangeFit(
            model=d["model"],
            params=given.pop("params", None) or d["params"],
            laws={k: float(d["laws"][k]) for k in LAW_PARAMETERS},
            free=list(d["free"]),
            values=dict(d["values"]),
            stderr=dict(d["stderr"]),
            bounds={k: (float(v[0]), float(v[1])) for k, v in d["bounds"].items()},
            correlation=d["correlation"],
            held=list(d["held"]),
            undetermined=list(d["undetermined"]),
            pooled=dict(d["pooled"]),
            groups=list(d["groups"]),
            mean_group_nrmse=dict(d["mean_group_nrmse"]),
            rows=int(d["rows"]),
            rows_fitted=int(d["rows_fitted"]),
            iterations=int(d["iterations"]),
            evaluations=int(d["evaluations"]),
            converged=bool(d["converged"]),
            termination=str(d["termination"]),
            **given,
        )

    def report(self) -> str:
        """A text report: parameters with standard errors, held and undetermined ones
        with the reasons, metrics pooled and per group, and the run."""
        lines = [
            f"{self.model} over its operating range: {self.rows} rows "
            f"({self.rows_fitted} fitted), {len(self.groups)} groups, "
            f"{len(self.free)} free parameters",
            f"reference: Fz0 = {self.laws['reference_load']:g}, "
            f"p0 = {self.laws['nominal_pressure']:g}, camber 0",
            "",
            f"{'parameter':<30} {'value':>14} {'stderr':>12}",
        ]
        for name in self.free:
            se = self.stderr.get(name)
            lines.append(
                f"{name:<30} {self.values[name]:>14.6g} "
                f"{'-' if se is None else format(se, '.3g'):>12}"
            )
        for title, entries in (("held", self.held), ("undetermined", self.undetermined)):
            for h in entries:
                lines.append(f"{title}: {h['name']} = {h['value']:.6g} ({h['reason']})")
        lines.append("")
        chans = list(self.pooled)
        lines.append(f"{'group (load, pressure, camber)':<40} {'rows':>6} " + " ".join(
            f"{'nrmse ' + c:>11}" for c in chans))
        for g in self.groups:
            p = "-" if g["pressure"] is None else f"{g['pressure']:.4g}"
            where = f"{g['load']:.4g}, {p}, {math.degrees(g['camber']):.2f} deg"
            cells = " ".join(
                f"{_fmt(g['channels'][c]['nrmse']):>11}" for c in chans
            )
            lines.append(f"{where:<40} {g['rows']:>6} {cells}")
        lines.append(
            f"{'mean over the groups':<40} {'':>6} "
            + " ".join(f"{_fmt(self.mean_group_nrmse.get(c)):>11}" for c in chans)
        )
        lines.append(
            f"{'pooled (whole range)':<40} {self.rows:>6} "
            + " ".join(f"{_fmt(self.pooled[c]['nrmse']):>11}" for c in chans)
        )
        lines.append("")
        lines.append(
            f"{self.iterations} Jacobians, {self.evaluations} evaluations: "
            f"{'converged' if self.converged else 'not converged'} ({self.termination})"
        )
        return "\n".join(lines)


def _columns(
    sx: Any, alpha: Any, alpha_deg: Any, fz: Any, v: Any, camber: Any, camber_deg: Any,
    pressure: Any,
) -> tuple[dict[str, np.ndarray], tuple[int, ...]]:
    """The inputs of :meth:`RangeFit.evaluate` as flat float64 columns (radians,
    broadcast together) and their broadcast shape."""
    named = {
        "sx": sx,
        "alpha": _angle(alpha, alpha_deg, "alpha"),
        "fz": fz,
        "v": v,
        "camber": _angle(camber, camber_deg, "camber", default=0.0),
    }
    if pressure is not None:
        named["pressure"] = pressure
    arrays = {k: _real(k, x) for k, x in named.items()}
    shaped = np.broadcast_arrays(*arrays.values())
    cols = {
        k: np.ascontiguousarray(a, dtype=np.float64).ravel()
        for k, a in zip(arrays, shaped, strict=True)
    }
    return cols, shaped[0].shape


def _angle(
    rad: Any, deg: Any, name: str, default: float | None = None
) -> Any:
    """The angle given in rad or in degrees (not both)."""
    if rad is not None and deg is not None:
        raise FitError(f"give {name} or {name}_deg, not both")
    if deg is not None:
        return np.deg2rad(_real(f"{name}_deg", deg))
    if rad is None:
        if default is None:
            raise FitError(f"give {name} (rad) or {name}_deg")
        return default
    return rad


def _real(name: str, x: Any) -> np.ndarray:
    """``x`` as a real array: ``TypeError`` for complex, bool, string or object input."""
    a = np.asarray(x)
    if a.dtype.kind not in "fiu":
        raise TypeError(f"{name} must be real numbers, not {a.dtype}")
    return a


def _fmt(x: float | None) -> str:
    return "-" if x is None else f"{x:.4f}"


def fit_operating_range(
    data: FitData,
    model: str = "hsri_nbs_1",
    *,
    channels: Sequence[str] = ("fx", "fy"),
    fix: Mapping[str, float | None] | Iterable[str] | None = None,
    free: Sequence[str] | None = None,
    initial: TireParams | None = None,
    laws: Mapping[str, float] | None = None,
    radius: float | None = None,
    max_rows: int = 50_000,
    relative_gap: float = 0.05,
    group_scaling: bool = True,
) -> RangeFit:
    """Fit ``model`` over the operating range of ``data``: one tyre (at the reference
    condition) and one set of operating-range laws for every row, all loads, pressures
    and cambers at once (module documentation).

    - ``channels``: fitted outputs among ``fx``, ``fy``, ``mz``.
    - ``free``: tyre and law parameter names to fit (default: chosen from the data, at
      most 15: the tyre's stiffnesses and friction, the laws' load sensitivities, the
      pressure laws with several pressures, camber thrust with a non-zero camber, ply
      steer and conicity with ``fy``, rolling resistance with ``fx``; ``As`` with a
      spread of speeds); ``fix``: names held
      (a list) or ``name -> value`` (tyre or law parameters).
    - ``initial``: start tyre (default: the FR70-14 in ``data.units``; refitted on the
      reference group first); ``laws``: start values of law parameters replacing
      :func:`default_laws` (``reference_load`` default: the middle load level;
      ``nominal_pressure``: the middle pressure level); ``radius``: the tyre's unloaded
      radius (length unit of ``data.units``; default from the contact length).
    - ``max_rows``: rows the optimiser uses at most (an even subsample; 0: all).
    - ``group_scaling``: scale each residual by its group's range of the channel (default),
      so that the fit minimises the groups' nRMSE; ``False``: by the range over all rows.

    Raises :class:`FitError` (unknown model or parameter, too little data, more than 15
    free parameters) or the core's errors."""
    chans = checked(data, channels)
    try:
        name = _tiretrac.registry_name(model)
    except KeyError as e:
        raise FitError(f"{e.args[0]} (operating_range=True fits one model)") from None
    start = data.units.tire() if initial is None else initial
    groups, levels = _level_groups(data, relative_gap)
    fz0 = _middle(levels["load"].centres)
    p0 = _middle(levels["pressure"].centres) if "pressure" in levels else _NO_PRESSURE[data.units]
    law = default_laws(fz0, p0, start.contact_length, radius)
    fixed: list[str] = []
    tire_fix: dict[str, float] = {}
    if fix is not None:
        items = fix.items() if isinstance(fix, Mapping) else ((k, None) for k in fix)
        for k, v in items:
            if k in LAW_PARAMETERS:
                if v is not None:
                    law[k] = float(v)
            elif k in TireParams.FIELDS:
                if v is not None:
                    tire_fix[k] = float(v)
            else:
                raise FitError(
                    f"unknown parameter '{k}'; known: {', '.join(TireParams.FIELDS)}, "
                    f"{', '.join(LAW_PARAMETERS)}"
                )
            fixed.append(k)
    if tire_fix:
        start = start.replace(**tire_fix)
    for k, v in (laws or {}).items():
        if k not in LAW_PARAMETERS:
            raise FitError(f"unknown law parameter '{k}'; known: {', '.join(LAW_PARAMETERS)}")
        law[k] = float(v)
    options = {
        "initial": start,
        "laws": law,
        "channels": chans,
        "free": None if free is None else list(free),
        "fixed": fixed,
        "camber": data.camber,
        "pressure": data.pressure,
        "groups": groups,
        "max_rows": int(max_rows),
        "group_scaling": bool(group_scaling),
    }
    cols = data.arrays()
    cols.pop("camber", None)
    cols.pop("pressure", None)
    # The Rust options index camber, pressure and groups by the row of these columns.
    r = _tiretrac.fit_range_run(name, cols, options)
    return RangeFit._of(r, units=data.units, levels=levels, data=data)

"""Unit systems and the report's operating point: the one place the sweeps, the figures
and the command line take their defaults from.

The core is unit-agnostic: forces, lengths and speeds are in whatever units the
:class:`~tiretrac.TireParams` use. Two systems are built in:

- :attr:`UnitSystem.REPORT`: the report's lb, in, ft/s (the FR70-14 tyre of
  :meth:`TireParams.fr70_14`);
- :attr:`UnitSystem.SI`: N, m, m/s (:meth:`TireParams.fr70_14_si`).

Each carries the report's operating point of the comparisons (``Fz = 1000 lb``,
``V = 25 ft/s``, report p. 91) converted into it, so an SI tyre gets ``Fz = 4448.2 N``
and ``V = 7.62 m/s``, never 1000 and 25.

>>> import tiretrac as tt
>>> from tiretrac.units import UnitSystem
>>> UnitSystem.of(tt.TireParams.fr70_14_si()).fz
4448.2216152605
>>> UnitSystem.REPORT.fz, UnitSystem.REPORT.v
(1000.0, 25.0)
"""

from __future__ import annotations

import enum
import json
import math
import os
from collections.abc import Callable
from pathlib import Path

import numpy as np
import numpy.typing as npt

from . import _tiretrac
from ._tiretrac import TireParams

__all__ = [
    "REPORT_ALPHAS_DEG",
    "REPORT_FZ_LB",
    "REPORT_V_FT_S",
    "UnitSystem",
    "check_plausible",
    "load_laws",
    "load_tire",
    "save_tire",
    "tire_file_keys",
    "to_degrees",
    "to_radians",
]

#: Load of the report's comparisons [lb] (report p. 91).
REPORT_FZ_LB = 1000.0
#: Travel speed of the report's comparisons [ft/s] (report p. 91).
REPORT_V_FT_S = 25.0
#: Slip angles of the report's tables and curves [deg].
REPORT_ALPHAS_DEG = (0.0, 4.0, 8.0, 12.0, 16.0)

#: Contact length [length] above which :meth:`UnitSystem.of` takes a tyre to be in
#: report units (inches): no road tyre has a contact patch shorter than 1 in or longer
#: than 1 m, so the two systems do not overlap there.
_LENGTH_SPLIT = 1.0


class UnitSystem(str, enum.Enum):
    """A unit system of tyre parameters and operating points (a ``str`` enum: the
    member compares equal to its value, ``"report"`` or ``"si"``).

    The systems and their units in SI are those of the Rust crate ``tiretrac-fit``
    (:attr:`core`, the class ``tiretrac._tiretrac.UnitSystem``), in which imported data
    are converted and fitted parameters come out; this enum adds the unit symbols, the
    report's operating point and the FR70-14 tyre in each system."""

    #: The report's units: force lb, length in, speed ft/s.
    REPORT = "report"
    #: SI units: force N, length m, speed m/s.
    SI = "si"

    @property
    def core(self) -> _tiretrac.UnitSystem:
        """The system as the Rust crate defines it (``force_in_n``, ``length_in_m``,
        ``speed_in_m_s``)."""
        return _CORE[self.value]

    @property
    def force(self) -> str:
        """Force unit (``"lb"`` or ``"N"``)."""
        return _SYMBOLS[self.value][0]

    @property
    def length(self) -> str:
        """Length unit (``"in"`` or ``"m"``)."""
        return _SYMBOLS[self.value][1]

    @property
    def speed(self) -> str:
        """Speed unit (``"ft/s"`` or ``"m/s"``)."""
        return _SYMBOLS[self.value][2]

    @property
    def moment(self) -> str:
        """Moment unit (``"lb in"`` or ``"N m"``)."""
        return f"{self.force} {self.length}"

    @property
    def fz(self) -> float:
        """The report's load of the comparisons, 1000 lb, in this system [force]."""
        report = UnitSystem.REPORT.core
        return REPORT_FZ_LB * (report.force_in_n / self.core.force_in_n)

    @property
    def v(self) -> float:
        """The report's travel speed of the comparisons, 25 ft/s, in this system
        [speed]."""
        report = UnitSystem.REPORT.core
        return REPORT_V_FT_S * (report.speed_in_m_s / self.core.speed_in_m_s)

    @property
    def tire_factory(self) -> Callable[[], TireParams]:
        """The constructor of the report's FR70-14 tyre in this system."""
        return TireParams.fr70_14 if self is UnitSystem.REPORT else TireParams.fr70_14_si

    def tire(self) -> TireParams:
        """The report's FR70-14 tyre in this system."""
        return self.tire_factory()

    def describe(self) -> str:
        """``"report units: lb, in, ft/s"`` or ``"si units: N, m, m/s"``."""
        return f"{self.value} units: {self.force}, {self.length}, {self.speed}"

    @classmethod
    def parse(cls, value: UnitSystem | str) -> UnitSystem:
        """The member of ``value`` (a member or ``"report"`` / ``"si"``); ``ValueError``
        naming the choices otherwise."""
        try:
            return cls(value)
        except ValueError:
            choices = ", ".join(repr(m.value) for m in cls)
            raise ValueError(f"units must be one of {choices}, not {value!r}") from None

    @classmethod
    def of(cls, tire: TireParams) -> UnitSystem:
        """The unit system ``tire`` is given in, judged by its contact length: below
        1 length unit it is metres (:attr:`SI`), else inches (:attr:`REPORT`). A road
        tyre's contact patch is a few inches, i.e. about 0.1-0.3 m, so the two never
        meet. Other systems (mm, kN) are not recognised: pass ``fz`` and ``v``
        explicitly for them."""
        return cls.SI if tire.contact_length < _LENGTH_SPLIT else cls.REPORT


#: Each member's system of the Rust crate (``from_name`` refuses a name it does not
#: know, so a member without a Rust system fails at import).
_CORE = {m.value: _tiretrac.UnitSystem.from_name(m.value) for m in UnitSystem}
#: Unit symbols (force, length, speed) of each system.
_SYMBOLS = {"report": ("lb", "in", "ft/s"), "si": ("N", "m", "m/s")}


#: Plausible range of every field in each system (field -> {system: (low, high)}),
#: wide enough for a kart or Formula Student tyre up to an aircraft or truck tyre:
#: contact length 5 mm to 2 m; carcass rates 2 kN/m to 100 MN/m; traction stiffnesses
#: 200 N to 20 MN per unit slip or rad; friction coefficients 0.05 to 5; speed
#: sensitivity up to 1 s/m (friction halved at 0.5 m/s sliding is implausible beyond
#: that). Where the ranges of the systems differ they also tell them apart. Infinite
#: carcass stiffnesses (rigid carcass) are always plausible.
PLAUSIBLE: dict[str, dict[UnitSystem, tuple[float, float]]] = {
    "contact_length": {UnitSystem.REPORT: (0.5, 100.0), UnitSystem.SI: (0.005, 2.0)},
    "carcass_stiffness_x": {UnitSystem.REPORT: (10.0, 5e4), UnitSystem.SI: (2e3, 1e8)},
    "carcass_stiffness_y": {UnitSystem.REPORT: (10.0, 5e4), UnitSystem.SI: (2e3, 1e8)},
    "braking_stiffness": {UnitSystem.REPORT: (50.0, 5e6), UnitSystem.SI: (200.0, 2e7)},
    "cornering_stiffness": {UnitSystem.REPORT: (50.0, 5e6), UnitSystem.SI: (200.0, 2e7)},
    "static_friction": {UnitSystem.REPORT: (0.05, 5.0), UnitSystem.SI: (0.05, 5.0)},
    "speed_sensitivity": {UnitSystem.REPORT: (0.0, 0.3048), UnitSystem.SI: (0.0, 1.0)},
    "sliding_friction_x": {UnitSystem.REPORT: (0.05, 5.0), UnitSystem.SI: (0.05, 5.0)},
    "sliding_friction_y": {UnitSystem.REPORT: (0.05, 5.0), UnitSystem.SI: (0.05, 5.0)},
}


def _unit_of(field: str, system: UnitSystem) -> str:
    """The unit symbol of ``field`` in ``system``."""
    if field == "contact_length":
        return system.length
    if field.startswith("carcass"):
        return f"{system.force}/{system.length}"
    if field in ("braking_stiffness", "cornering_stiffness"):
        return system.force
    if field == "speed_sensitivity":
        return "s/" + ("ft" if system is UnitSystem.REPORT else "m")
    return "(dimensionless)"


def check_plausible(tire: TireParams, units: UnitSystem | str) -> None:
    """Refuse a tyre whose values do not fit the unit system it is declared in (for
    example ``contact_length = 0.19`` declared in report units, i.e. 0.19 in, or
    ``contact_length = 7.5`` in SI, i.e. 7.5 m). Raises ``ValueError`` naming the
    field, its value, the plausible range and the other system when the value fits
    that one."""
    system = UnitSystem.parse(units)
    for field, ranges in PLAUSIBLE.items():
        value = getattr(tire, field)
        if math.isinf(value):
            continue
        low, high = ranges[system]
        if low <= value <= high:
            continue
        unit = _unit_of(field, system)
        hint = ""
        for other, (lo, hi) in ranges.items():
            if other is not system and lo <= value <= hi and ranges[system] != (lo, hi):
                hint = f"; it fits {other.value} units: declare units = \"{other.value}\""
        raise ValueError(
            f"{field} = {value:g} is implausible in {system.value} units "
            f"(expected {low:g} to {high:g} {unit}){hint}"
        )


#: Values a tyre file may give for an infinite (rigid) carcass stiffness.
_INFINITE = {"inf", "+inf", "infinity", "+infinity", "rigid"}


def _read_table(name: str, raw: bytes) -> dict[str, object]:
    if name.lower().endswith(".toml"):
        try:
            import tomllib  # type: ignore[import-not-found]
        except ImportError:  # Python 3.10
            try:
                import tomli as tomllib  # type: ignore[import-not-found,no-redef]
            except ImportError:
                raise ValueError(
                    f"tire file {name}: reading TOML needs Python 3.11+ or the tomli "
                    "package (pip install tomli); or write the file as JSON"
                ) from None
        try:
            data = tomllib.loads(raw.decode("utf-8"))
        except (tomllib.TOMLDecodeError, UnicodeDecodeError) as e:
            raise ValueError(f"tire file {name}: invalid TOML: {e}") from None
    else:
        try:
            data = json.loads(raw.decode("utf-8"))
        except (json.JSONDecodeError, UnicodeDecodeError) as e:
            raise ValueError(f"tire file {name}: invalid JSON: {e}") from None
    if not isinstance(data, dict):
        raise ValueError(f"tire file {name}: expected a table of parameters at the top level")
    return data


def load_tire(
    path: str | os.PathLike[str], units: UnitSystem | str | None = None
) -> tuple[TireParams, UnitSystem]:
    """The tyre of parameter file ``path`` (TOML by ``.toml``, else JSON) and its unit
    system.

    The file is a flat table of :attr:`TireParams.FIELDS` keys and ``units = "report"``
    or ``"si"``. Keys left out keep the value of the report's FR70-14 tyre in that
    system; a carcass stiffness may be ``"inf"`` (rigid). The unit system is the file's
    ``units``, else ``units`` given here, else report units; a file that declares
    other units than ``units`` is refused. Every value is validated, and the tyre must
    be plausible in its unit system (:func:`check_plausible`), so an SI file read as
    report units is refused instead of printing ``L = 0.19 in``.

    Raises ``OSError`` when the file cannot be read and ``ValueError`` naming the file
    and the key for anything wrong in it.
    """
    name = str(path)
    try:
        raw = Path(path).read_bytes()
    except OSError as e:
        raise OSError(f"tire file {name}: cannot read it: {e.strerror or e}") from None
    data = dict(_read_table(name, raw))
    given = None if units is None else UnitSystem.parse(units)
    declared = data.pop("units", None)
    if declared is not None:
        try:
            declared = UnitSystem.parse(declared)  # type: ignore[arg-type]
        except ValueError as e:
            raise ValueError(f"tire file {name}: key 'units': {e}") from None
        if given is not None and given is not declared:
            raise ValueError(
                f"tire file {name} declares units = \"{declared.value}\" but "
                f"{given.value} units were asked for"
            )
    system = declared or given or UnitSystem.REPORT
    laws = data.pop("laws", None)
    if laws is not None:
        _checked_laws(name, laws)
    for meta in _METADATA:
        if meta in data and not isinstance(data.pop(meta), str):
            raise ValueError(f"tire file {name}: key {meta!r} must be a string")
    base = system.tire()
    known = TireParams.FIELDS
    values: dict[str, float] = {}
    for key, value in data.items():
        if key not in known:
            raise ValueError(
                f"tire file {name}: unknown key {key!r} (known keys: units, "
                f"{', '.join(_METADATA)}, {', '.join(known)})"
            )
        if isinstance(value, str) and value.strip().lower() in _INFINITE:
            value = math.inf
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueError(f"tire file {name}: key {key!r} must be a number, not {value!r}")
        try:
            base.replace(**{key: float(value)})
        except ValueError as e:
            raise ValueError(f"tire file {name}: key {key!r}: {e}") from None
        values[key] = float(value)
    tire = base.replace(**values)
    try:
        check_plausible(tire, system)
    except ValueError as e:
        where = "declared" if declared is not None else "assumed (the file declares no units)"
        raise ValueError(f"tire file {name}: {e} [{system.value} units {where}]") from None
    return tire, system


#: Keys of a tyre file that describe it and do not change the tyre (strings).
_METADATA = ("model", "comment")


def _checked_laws(name: str, laws: object) -> dict[str, float]:
    """The ``laws`` table of tyre file ``name``, validated by the core."""
    if not isinstance(laws, dict):
        raise ValueError(f"tire file {name}: key 'laws' must be a table of the 15 law parameters")
    for key, value in laws.items():
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueError(f"tire file {name}: laws key {key!r} must be a number, not {value!r}")
    try:
        return dict(_tiretrac.range_laws({k: float(v) for k, v in laws.items()}))
    except ValueError as e:
        raise ValueError(f"tire file {name}: key 'laws': {e}") from None


def load_laws(path: str | os.PathLike[str]) -> dict[str, float] | None:
    """The operating-range laws of tyre file ``path`` (its ``laws`` table, written by
    :func:`save_tire` with ``laws=`` or ``RangeFit.save_tire``), validated, or ``None``
    when the file has none. With :func:`load_tire`'s tyre (the one at the laws'
    reference condition) they give the tyre at any load, pressure and camber, e.g.
    ``sim.Wheel(tt.model(name, tire), laws=laws)``, or over arrays
    ``tiretrac.fitting.RangeModel.from_file(path)``. Raises as :func:`load_tire`."""
    name = str(path)
    try:
        raw = Path(path).read_bytes()
    except OSError as e:
        raise OSError(f"tire file {name}: cannot read it: {e.strerror or e}") from None
    laws = _read_table(name, raw).get("laws")
    return None if laws is None else _checked_laws(name, laws)


def tire_file_keys(path: str | os.PathLike[str]) -> list[str]:
    """The keys a tyre file sets (``units``, parameters, metadata), in file order.
    Raises ``OSError`` or ``ValueError`` as :func:`load_tire`."""
    name = str(path)
    try:
        raw = Path(path).read_bytes()
    except OSError as e:
        raise OSError(f"tire file {name}: cannot read it: {e.strerror or e}") from None
    return list(_read_table(name, raw))


def _toml_value(value: float | str) -> str:
    if isinstance(value, str):
        return json.dumps(value)  # a TOML basic string: JSON's escapes are TOML's
    if math.isinf(value):
        return "inf" if value > 0 else "-inf"
    return repr(float(value))


def save_tire(
    tire: TireParams,
    path: str | os.PathLike[str],
    units: UnitSystem | str | None = None,
    *,
    model: str | None = None,
    comment: str | None = None,
    laws: dict[str, float] | None = None,
) -> Path:
    """Write ``tire`` to the tyre file ``path`` (TOML by ``.toml``, else JSON) that
    :func:`load_tire`, ``TireParams.from_file`` and every command's ``--tire`` read:
    ``units`` (default: :meth:`UnitSystem.of` the tyre) first, every parameter with its
    value written by ``repr`` (the shortest text that reads back to the same float, so
    the round trip is exact; ``inf`` for a rigid carcass, ``"inf"`` in JSON), and
    optionally ``model`` and ``comment`` (strings that describe the file) and ``laws``
    (the 15 operating-range law parameters, validated, as a ``laws`` table; ``tire`` is
    then the tyre at their reference condition; :func:`load_laws` reads them). The tyre
    must be plausible in ``units`` (:func:`check_plausible`). Returns the path."""
    system = UnitSystem.of(tire) if units is None else UnitSystem.parse(units)
    check_plausible(tire, system)
    table = None if laws is None else _checked_laws(str(path), dict(laws))
    target = Path(path)
    meta = {k: v for k, v in (("model", model), ("comment", comment)) if v is not None}
    values = tire.to_dict()
    if str(target).lower().endswith(".toml"):
        lines = [f"units = {_toml_value(system.value)}"]
        lines += [f"{k} = {_toml_value(v)}" for k, v in meta.items()]
        lines += [
            f"{k} = {_toml_value(v)}  # {_unit_of(k, system)}" for k, v in values.items()
        ]
        if table is not None:
            lines += ["", "[laws]"] + [f"{k} = {_toml_value(v)}" for k, v in table.items()]
        text = "\n".join(lines) + "\n"
    else:
        doc: dict[str, object] = {"units": system.value, **meta}
        doc.update({k: ("inf" if math.isinf(v) else v) for k, v in values.items()})
        if table is not None:
            doc["laws"] = table
        text = json.dumps(doc, indent=2) + "\n"
    target.write_text(text, encoding="utf-8")
    return target


def to_radians(degrees: npt.ArrayLike) -> float | np.ndarray:
    """Slip angles in degrees -> radians (a float for a scalar, else an array)."""
    r = np.deg2rad(np.asarray(degrees, dtype=np.float64))
    return float(r) if r.ndim == 0 else r


def to_degrees(radians: npt.ArrayLike) -> float | np.ndarray:
    """Slip angles in radians -> degrees (a float for a scalar, else an array)."""
    d = np.rad2deg(np.asarray(radians, dtype=np.float64))
    return float(d) if d.ndim == 0 else d

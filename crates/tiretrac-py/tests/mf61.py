"""A published Magic Formula 6.1 tyre for synthetic rig data: the steady-state forces
``Fx``, ``Fy`` of MF 6.1 with load, inflation pressure and camber, combined slip included.

Equations: Pacejka, *Tire and Vehicle Dynamics*, 3rd ed. (2012), section 4.3.2 (the
MF-Tyre 6.1 equations of the steady-state forces), without turn slip (every zeta = 1),
with every scaling factor lambda = 1, ``gamma* = sin(gamma)`` and ``alpha* = tan(alpha)``.

Parameters: the MF 6.1 sample property file ``MagicFormula61_Parameters.tir`` distributed
with MFeval (M. Furlan, MathWorks), a 255/55 R20-size car tyre fitted with OptimumT
(``FNOMIN`` 6752 N, ``NOMPRES`` 260 kPa, valid 200-400 kPa, camber -5..6 deg). Only the
coefficients that the forces use are copied; their names are the file's.

Frame: ISO 8855 / TYDEX W as in the file (``kappa`` positive driving, ``Fy`` negative for a
positive slip angle, ``Fy`` negative for a positive inclination angle). Load rig data in
this frame with ``convention="iso8855"`` (:func:`rig_data`).

:func:`figures` scores a fit on the programme as a whole test programme is judged: per
load x pressure x camber group the nRMSE (RMSE over the group's measured range) of
cornering ``Fy`` and of drive/brake ``Fx``, ``Fy``, averaged over the groups.
"""

from __future__ import annotations

from typing import Any

import numpy as np

FNOMIN = 6752.0  # nominal load [N]
NOMPRES = 260e3  # nominal inflation pressure [Pa]

P = {
    # longitudinal
    "PCX1": 1.5482, "PDX1": 1.1632, "PDX2": -0.11154, "PDX3": 0.94173,
    "PEX1": 0.27, "PEX2": 0.011693, "PEX3": 0.053303, "PEX4": 0.59223,
    "PKX1": 32.9102, "PKX2": 12.7911, "PKX3": -0.11254,
    "PHX1": -0.0017527, "PHX2": 0.00068824, "PVX1": 0.068079, "PVX2": 0.0023429,
    "PPX1": -0.8733, "PPX2": 0.7035, "PPX3": -0.0080216, "PPX4": -0.47776,
    "RBX1": 18.3369, "RBX2": 18.2559, "RBX3": 607.8133, "RCX1": 0.96372,
    "REX1": -1.2699, "REX2": -0.14323, "RHX1": 0.0037359,
    # lateral
    "PCY1": 1.4759, "PDY1": 1.0085, "PDY2": -0.1323, "PDY3": 2.4957,
    "PEY1": -0.34653, "PEY2": -0.60297, "PEY3": -0.084051, "PEY4": -20.7741,
    "PEY5": 57.615,
    "PKY1": -28.3155, "PKY2": 3.313, "PKY3": -0.21509, "PKY4": 2.7364,
    "PKY5": 49.8685, "PKY6": -1.001, "PKY7": 0.17458,
    "PHY1": 0.0016662, "PHY2": 0.00081921,
    "PVY1": 0.022144, "PVY2": 0.0073185, "PVY3": -0.47424, "PVY4": -0.2317,
    "PPY1": 0.34039, "PPY2": 1.1056, "PPY3": 0.098508, "PPY4": -0.10018,
    "PPY5": -0.81071,
    "RBY1": 25.972, "RBY2": -16.0345, "RBY3": -0.012821, "RBY4": 1747.3832,
    "RCY1": 0.93848, "REY1": 0.47225, "REY2": 0.089042,
    "RHY1": -0.0062355, "RHY2": 0.0044985,
    "RVY1": 0.013748, "RVY2": 0.012074, "RVY3": 0.47896, "RVY4": -97.0538,
    "RVY5": -1.7992, "RVY6": -27.5155,
}

EPS = 1e-6  # the manual's epsilon against division by zero


def _magic(b, c, d, e, x):
    bx = b * x
    return d * np.sin(c * np.arctan(bx - e * (bx - np.arctan(bx))))


def _weight(b, c, e, x, shift):
    """The combined-slip weighting ``G = cos(C atan(B x - E (B x - atan B x)))`` at the
    shifted slip over its value at the shift."""

    def cosine(z):
        bz = b * z
        return np.cos(c * np.arctan(bz - e * (bz - np.arctan(bz))))

    return cosine(x + shift) / cosine(shift)


def forces(kappa, alpha, fz, pressure=NOMPRES, gamma=0.0, p=P):
    """``Fx, Fy`` [N] of MF 6.1, ISO frame: ``kappa`` [-] (driving positive), ``alpha``
    and ``gamma`` [rad], ``fz`` [N] > 0, ``pressure`` [Pa]."""
    kappa, alpha, fz, pressure, gamma = np.broadcast_arrays(
        *(np.asarray(a, dtype=float) for a in (kappa, alpha, fz, pressure, gamma))
    )
    dfz = (fz - FNOMIN) / FNOMIN
    dpi = (pressure - NOMPRES) / NOMPRES
    gs = np.sin(gamma)  # gamma*
    ta = np.tan(alpha)  # alpha*

    # pure longitudinal slip
    shx = p["PHX1"] + p["PHX2"] * dfz
    kx = kappa + shx
    mux = (p["PDX1"] + p["PDX2"] * dfz) * (1 + p["PPX3"] * dpi + p["PPX4"] * dpi**2) * (
        1 - p["PDX3"] * gamma**2
    )
    dx = mux * fz
    ex = np.minimum(
        (p["PEX1"] + p["PEX2"] * dfz + p["PEX3"] * dfz**2) * (1 - p["PEX4"] * np.sign(kx)), 1.0
    )
    kxk = fz * (p["PKX1"] + p["PKX2"] * dfz) * np.exp(p["PKX3"] * dfz) * (
        1 + p["PPX1"] * dpi + p["PPX2"] * dpi**2
    )
    cx = p["PCX1"]
    bx = kxk / (cx * dx + EPS)
    svx = fz * (p["PVX1"] + p["PVX2"] * dfz)
    fx0 = _magic(bx, cx, dx, ex, kx) + svx

    # pure side slip
    load_at_peak = (p["PKY2"] + p["PKY5"] * gs**2) * (1 + p["PPY2"] * dpi) * FNOMIN
    kya = (
        p["PKY1"] * FNOMIN * (1 + p["PPY1"] * dpi) * (1 - p["PKY3"] * np.abs(gs))
        * np.sin(p["PKY4"] * np.arctan(fz / load_at_peak))
    )
    kyg0 = fz * (p["PKY6"] + p["PKY7"] * dfz) * (1 + p["PPY5"] * dpi)
    svyg = fz * (p["PVY3"] + p["PVY4"] * dfz) * gs
    svy = fz * (p["PVY1"] + p["PVY2"] * dfz) + svyg
    kya_safe = np.where(kya < 0, kya - EPS, kya + EPS)
    shy = p["PHY1"] + p["PHY2"] * dfz + (kyg0 * gs - svyg) / kya_safe
    ay = ta + shy
    muy = (p["PDY1"] + p["PDY2"] * dfz) * (1 + p["PPY3"] * dpi + p["PPY4"] * dpi**2) * (
        1 - p["PDY3"] * gs**2
    )
    dy = muy * fz
    cy = p["PCY1"]
    ey = np.minimum(
        (p["PEY1"] + p["PEY2"] * dfz)
        * (1 + p["PEY5"] * gs**2 - (p["PEY3"] + p["PEY4"] * gs) * np.sign(ay)),
        1.0,
    )
    by = kya / (cy * dy + EPS)
    fy0 = _magic(by, cy, dy, ey, ay) + svy

    # combined slip
    bxa = (p["RBX1"] + p["RBX3"] * gs**2) * np.cos(np.arctan(p["RBX2"] * kappa))
    exa = np.minimum(p["REX1"] + p["REX2"] * dfz, 1.0)
    fx = _weight(bxa, p["RCX1"], exa, ta, p["RHX1"]) * fx0
    byk = (p["RBY1"] + p["RBY4"] * gs**2) * np.cos(np.arctan(p["RBY2"] * (ta - p["RBY3"])))
    eyk = np.minimum(p["REY1"] + p["REY2"] * dfz, 1.0)
    shyk = p["RHY1"] + p["RHY2"] * dfz
    dvyk = muy * fz * (p["RVY1"] + p["RVY2"] * dfz + p["RVY3"] * gs) * np.cos(
        np.arctan(p["RVY4"] * ta)
    )
    svyk = dvyk * np.sin(p["RVY5"] * np.arctan(p["RVY6"] * kappa))
    fy = _weight(byk, p["RCY1"], eyk, kappa, shyk) * fy0 + svyk
    return fx, fy


def programme(
    loads=(2250.0, 4500.0, 6750.0, 9000.0),
    pressures=(200e3, 260e3, 320e3),
    cambers_deg=(0.0, 2.0, 4.0),
    alphas_deg=(0.0, -3.0, -6.0),
    alpha_points=241,
    slip_points=121,
    noise=0.005,
    seed=0,
):
    """A flat-track programme of this tyre, ISO frame, SI units and radians: at every
    pressure, camber and load a cornering sweep (``alpha`` -12..12 deg at ``kappa`` = 0,
    ``alpha_points``) and drive/brake sweeps (``kappa`` -0.25..0.25, ``slip_points``) at
    each slip angle of ``alphas_deg``; the rig holds load, pressure and camber within
    0.5 %, 0.3 % and 0.02 deg; Gaussian noise of ``noise`` times each channel's range.

    Returns the columns ``kappa, alpha, fz, v, pressure, camber, fx, fy`` and ``sweep``
    (0 cornering, 1 drive/brake) and the level indices ``load_level``,
    ``pressure_level``, ``camber_level``."""
    rng = np.random.default_rng(seed)
    keys = ("kappa", "alpha", "fz", "pressure", "camber", "sweep",
            "load_level", "pressure_level", "camber_level")
    cols = {k: [] for k in keys}
    for ip, pr in enumerate(pressures):
        for ig, g in enumerate(np.radians(cambers_deg)):
            for il, f in enumerate(loads):
                a = np.radians(np.linspace(-12.0, 12.0, alpha_points))
                sweeps = [(np.zeros_like(a), a, 0)]
                for ad in alphas_deg:
                    k = np.linspace(-0.25, 0.25, slip_points)
                    sweeps.append((k, np.full(k.shape, np.radians(ad)), 1))
                for k, al, kind in sweeps:
                    n = k.shape
                    cols["kappa"].append(k)
                    cols["alpha"].append(al)
                    cols["fz"].append(f * (1.0 + 0.005 * rng.standard_normal(n)))
                    cols["pressure"].append(pr * (1.0 + 0.003 * rng.standard_normal(n)))
                    cols["camber"].append(g + np.radians(0.02) * rng.standard_normal(n))
                    cols["sweep"].append(np.full(n, kind))
                    cols["load_level"].append(np.full(n, il))
                    cols["pressure_level"].append(np.full(n, ip))
                    cols["camber_level"].append(np.full(n, ig))
    out = {k: np.concatenate(v) for k, v in cols.items()}
    out["v"] = np.full(out["kappa"].shape, 40.0 / 3.6)
    fx, fy = forces(out["kappa"], out["alpha"], out["fz"], out["pressure"], out["camber"])
    for k, x in (("fx", fx), ("fy", fy)):
        out[k] = x + noise * np.ptp(x) * rng.standard_normal(x.shape)
    return out


#: The columns that name a row's load, pressure and camber level.
LEVELS = ("load_level", "pressure_level", "camber_level")


def rig_data(c: dict[str, np.ndarray], rows: np.ndarray) -> Any:
    """Rows ``rows`` of the programme ``c`` as a user's ISO-frame rig file
    (``tiretrac.fitting.FitData``)."""
    from tiretrac import fitting

    return fitting.from_arrays(
        sx=c["kappa"][rows], alpha=c["alpha"][rows], fz=c["fz"][rows], v=c["v"][rows],
        fx=c["fx"][rows], fy=c["fy"][rows], camber=c["camber"][rows],
        pressure=c["pressure"][rows], convention="iso8855",
    )


def figures(fit: Any, c: dict[str, np.ndarray], rows: np.ndarray) -> dict[str, float]:
    """Mean over the groups among ``rows`` of the nRMSE of ``fit.predict`` for cornering
    ``Fy`` (``"corner fy"``) and drive/brake ``Fx``, ``Fy`` (``"combined fx"``,
    ``"combined fy"``)."""
    data = rig_data(c, rows)
    pred = fit.predict(data)
    keys = np.stack([c[k][rows] for k in LEVELS], axis=1)
    sweep = c["sweep"][rows]
    out: dict[str, list[float]] = {"corner fy": [], "combined fx": [], "combined fy": []}
    for key in np.unique(keys, axis=0):
        g = np.all(keys == key, axis=1)
        for name, kind, ch in (("corner fy", 0, "fy"), ("combined fx", 1, "fx"),
                               ("combined fy", 1, "fy")):
            m = g & (sweep == kind)
            y = data.channel(ch)[m]
            out[name].append(float(np.sqrt(np.mean((pred[ch][m] - y) ** 2)) / np.ptp(y)))
    return {k: float(np.mean(v)) for k, v in out.items()}

"""Synthetic flat-track rig data for the fitting tests and benchmarks: a Magic Formula
tyre (Pacejka's sine-arctangent curves) swept like a rig programme, with noise.

No measured data are in the repository. The curves are the Magic Formula's
``D sin(C atan(B x - E (B x - atan(B x))))`` with load-dependent peak and stiffness
(``mu = mu0 (1 + d2 dfz)``, ``K = k1 Fz0 sin(2 atan(Fz / (k2 Fz0)))``, ``dfz = Fz / Fz0
- 1``), combined slip by the cosine weighting functions of MF 5.2, ``Mz = -t Fy`` with a
pneumatic trail of the cosine form, and inflation pressure and camber as simple
sensitivities (stiffness and friction linear in ``dp``, camber thrust ``C_gamma gamma
Fz``). The coefficients are of the order of a passenger car tyre (``Fz0 = 4000 N``);
the signs are those of the report's frame: ``Fx = -mu Fz`` at wheel lock (``sx = 1``),
``Fy`` of the sign of ``-alpha``.
"""

from __future__ import annotations

import numpy as np

FZ0 = 4000.0
P0 = 220e3  # nominal inflation pressure [Pa]


def magic(x, b, c, d, e):
    bx = b * x
    return d * np.sin(c * np.arctan(bx - e * (bx - np.arctan(bx))))


def forces(sx, alpha, fz, pressure=P0, camber=0.0):
    """``fx, fy, mz`` [N, N m] in the report's frame (``sx`` braking positive)."""
    sx, alpha, fz, pressure, camber = np.broadcast_arrays(
        *(np.asarray(a, dtype=float) for a in (sx, alpha, fz, pressure, camber))
    )
    dfz = fz / FZ0 - 1.0
    dp = pressure / P0 - 1.0
    kappa = -sx  # SAE/ISO slip ratio: driving positive
    # longitudinal
    mux = 1.15 * (1.0 - 0.08 * dfz) * (1.0 - 0.3 * dp)
    kx = fz * 21.0 * np.exp(-0.2 * dfz) * (1.0 + 0.4 * dp)
    cx, ex = 1.65, 0.3
    bx = kx / (cx * mux * fz)
    fx0 = magic(kappa, bx, cx, mux * fz, ex)
    # lateral
    muy = 1.05 * (1.0 - 0.12 * dfz) * (1.0 - 0.25 * dp) * (1.0 - 2.0 * camber**2)
    ky = 15.0 * FZ0 * np.sin(2.0 * np.arctan(fz / (1.6 * FZ0))) * (1.0 + 0.3 * dp)
    cy, ey = 1.3, -0.6
    by = ky / (cy * muy * fz)
    # camber thrust toward the lean (report +y for camber > 0, as a negative slip angle):
    # a horizontal shift of the slip angle
    shift = -0.8 * camber * fz / ky
    fy0 = -magic(alpha + shift, by, cy, muy * fz, ey)
    # combined slip weighting (MF 5.2 cosine form)
    gx = np.cos(1.0 * np.arctan(12.0 * np.cos(np.arctan(10.0 * alpha)) * alpha))
    gy = np.cos(1.0 * np.arctan(8.0 * np.cos(np.arctan(10.0 * kappa)) * kappa))
    fx = fx0 * gx
    fy = fy0 * gy
    # aligning moment: pneumatic trail (cosine form) times Fy, plus a residual torque
    t0 = 0.04 * (1.0 - 0.3 * dfz)
    bt = 10.0
    trail = t0 * np.cos(np.arctan(bt * np.hypot(alpha, 0.3 * kappa))) * np.cos(np.arctan(bt * alpha))
    mz = -trail * fy + 0.02 * camber * fz * 0.05
    return fx, fy, mz


def programme(
    loads=(1000.0, 2500.0, 4000.0, 5500.0),
    pressures=(P0,),
    cambers=(0.0,),
    alphas_deg=(0.0, 2.0, 4.0, 6.0),
    sweep_points=60,
    transition_points=8,
    noise=0.01,
    seed=0,
):
    """A rig programme: for each pressure, camber and load, an ``sx`` sweep at every
    slip angle, with ``transition_points`` ramp samples (load, pressure and camber moving
    linearly to the next level, at random points of the ramp) between consecutive levels, and Gaussian noise of
    ``noise`` times each channel's range. Returns a dict of columns in SI and radians
    (``sx, alpha, fz, v, pressure, camber, fx, fy, mz``)."""
    rng = np.random.default_rng(seed)
    levels = [(p, g, f) for p in pressures for g in cambers for f in loads]
    cols = {k: [] for k in ("sx", "alpha", "fz", "pressure", "camber")}
    for i, (p, g, f) in enumerate(levels):
        for a in alphas_deg:
            s = np.linspace(-0.25, 0.5, sweep_points)
            cols["sx"].append(s)
            cols["alpha"].append(np.full(s.shape, np.deg2rad(a)))
            # the rig holds a level within about 1 %
            cols["fz"].append(f * (1.0 + 0.005 * rng.standard_normal(s.shape)))
            cols["pressure"].append(p * (1.0 + 0.003 * rng.standard_normal(s.shape)))
            cols["camber"].append(g + np.deg2rad(0.02) * rng.standard_normal(s.shape))
        if i + 1 < len(levels) and transition_points:
            q, h, e = levels[i + 1]
            # a ramp at a speed of its own: the samples fall elsewhere on each ramp
            w = np.sort(rng.uniform(0.0, 1.0, transition_points))
            cols["sx"].append(np.zeros(w.shape))
            cols["alpha"].append(np.zeros(w.shape))
            cols["fz"].append(f + w * (e - f))
            cols["pressure"].append(p + w * (q - p))
            cols["camber"].append(g + w * (h - g))
    return _measured(cols, noise, rng)


def steady_programme(
    loads=(1000.0, 2500.0, 4000.0, 5500.0),
    pressures=(P0,),
    cambers=(0.0,),
    alphas_deg=(0.0, 3.0, 6.0),
    noise=0.005,
    seed=0,
    alpha_points=49,
    slip_points=41,
):
    """Steady sweeps of a flat-track programme at every load, pressure and camber: a
    cornering sweep (``alpha`` -12..12 deg, ``alpha_points``) and drive/brake sweeps
    (``sx`` -0.25..0.25, ``slip_points``) at each slip angle of ``alphas_deg``, with
    Gaussian noise of ``noise`` times each channel's range. Returns the columns of
    :func:`programme`."""
    rng = np.random.default_rng(seed)
    cols = {k: [] for k in ("sx", "alpha", "fz", "pressure", "camber")}
    for p in pressures:
        for g in cambers:
            for f in loads:
                a = np.deg2rad(np.linspace(-12.0, 12.0, alpha_points))
                sweeps = [(np.zeros_like(a), a)]
                for ad in alphas_deg:
                    s = np.linspace(-0.25, 0.25, slip_points)
                    sweeps.append((s, np.full(s.shape, np.deg2rad(ad))))
                for s, al in sweeps:
                    cols["sx"].append(s)
                    cols["alpha"].append(al)
                    cols["fz"].append(f * (1.0 + 0.005 * rng.standard_normal(s.shape)))
                    cols["pressure"].append(p * (1.0 + 0.003 * rng.standard_normal(s.shape)))
                    cols["camber"].append(g + np.deg2rad(0.02) * rng.standard_normal(s.shape))
    return _measured(cols, noise, rng)


def _measured(cols, noise, rng):
    """The columns joined, at 10 m/s, with the forces of :func:`forces` and Gaussian noise
    of ``noise`` times each channel's range."""
    out = {k: np.concatenate(v) for k, v in cols.items()}
    out["v"] = np.full(out["sx"].shape, 10.0)
    fx, fy, mz = forces(out["sx"], out["alpha"], out["fz"], out["pressure"], out["camber"])
    for k, x in (("fx", fx), ("fy", fy), ("mz", mz)):
        out[k] = x + noise * np.ptp(x) * rng.standard_normal(x.shape)
    return out

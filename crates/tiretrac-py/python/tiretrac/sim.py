"""The simulator layer: a wheel with transient slip stepped by a time loop, a wheel that
owns its spin (brake and drive torques, stable at any step), the steady
wheel kinematics, the saturating evaluation, relaxation lengths and load dependence.

>>> import tiretrac as tt
>>> from tiretrac import sim
>>> wheel = sim.Wheel(tt.HsriNbs3(tt.TireParams.fr70_14_si()))
>>> s = wheel.step(1e-3, vx=30.0, vy=0.0, omega=95.0, rolling_radius=0.3, fz=3924.0)
>>> s.fx < 0                                            # the wheel turns slower: braking
True
>>> spin = sim.SpinWheel(tt.HsriNbs3(tt.TireParams.fr70_14_si()), inertia=1.2,
...                      rolling_radius=0.3, omega=100.0)
>>> step, omega, brake, held, _ = spin.step(0.02, 30.0, 0.0, 3924.0, brake_torque=3000.0)
>>> omega < 100.0 and brake == 3000.0 and not held     # the brake slows the wheel
True

All of it is the Rust core's (``tiretrac_core::{wheel, transient, saturation, load}``);
models, equations and choices: ``docs/derivations/08-simulator.md``.
"""

from __future__ import annotations

from ._tiretrac import (
    SpinWheel,
    Wheel,
    WheelStep,
    evaluate_saturating_point,
    fr70_14_load_table,
    relaxation_lengths,
    tire_at_load,
    wheel_operating_point,
)

__all__ = [
    "SpinWheel",
    "Wheel",
    "WheelStep",
    "evaluate_saturating_point",
    "fr70_14_load_table",
    "relaxation_lengths",
    "tire_at_load",
    "wheel_operating_point",
]

"""The simulator layer in Python: Wheel, wheel kinematics, saturating evaluation,
relaxation lengths, load dependence, and the two Python examples."""

from __future__ import annotations

import importlib.util
import math
import sys
from pathlib import Path

import numpy as np
import pytest

import tiretrac as tt
from tiretrac import sim

SI = tt.TireParams.fr70_14_si()
EXAMPLES = Path(__file__).parents[3] / "examples" / "python"


def _example(name):
    spec = importlib.util.spec_from_file_location(f"example_{name}", EXAMPLES / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up there
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("name", tt.MODEL_NAMES)
def test_wheel_reaches_the_steady_state_of_the_kinematics(name):
    model = tt.MODELS[name](SI)
    wheel = sim.Wheel(model)
    motion = dict(vx=20.0, vy=0.7, omega=20.0 * 0.95 / 0.3, rolling_radius=0.3)
    for _ in range(2000):
        s = wheel.step(1e-3, fz=3000.0, **motion)
    sx, alpha, fz, v, reversed_ = sim.wheel_operating_point(fz=3000.0, min_speed=0.5, **motion)
    assert not reversed_ and not s.reversed
    assert s.sx == pytest.approx(sx, abs=1e-9) and s.alpha == pytest.approx(alpha, abs=1e-9)
    steady = model.evaluate(sx, alpha, fz, v)
    assert s.fx == pytest.approx(steady.fx, rel=1e-4)
    assert s.fy == pytest.approx(steady.fy, rel=1e-4)
    assert s.traction.fx == s.fx
    assert wheel.state == (s.transient_sx, s.transient_sy)


def test_kinematics_reverse_is_forward_turned_around():
    fwd = sim.wheel_operating_point(12.0, 1.5, 35.0, 0.3, 3000.0, 0.1)
    rev = sim.wheel_operating_point(-12.0, -1.5, -35.0, 0.3, 3000.0, 0.1)
    assert fwd[:4] == rev[:4] and not fwd[4] and rev[4]
    # sx = 1 - omega Re / vx (report eq. 5).
    assert fwd[0] == pytest.approx(1 - 35.0 * 0.3 / 12.0)
    # Standstill is finite.
    assert sim.wheel_operating_point(0.0, 0.0, 10.0, 0.3, 1.0, 0.5)[0] == pytest.approx(-6.0)
    with pytest.raises(ValueError, match="wheel kinematics"):
        sim.wheel_operating_point(math.nan, 0.0, 0.0, 0.3, 1.0, 0.5)
    with pytest.raises(ValueError, match="rolling radius"):
        sim.wheel_operating_point(1.0, 0.0, 0.0, 0.0, 1.0, 0.5)


@pytest.mark.parametrize("name", tt.MODEL_NAMES)
def test_saturating_evaluation_clamps_and_reports(name):
    model = tt.MODELS[name](tt.TireParams.fr70_14())
    with pytest.raises(ValueError, match="exceeds 1"):
        model.evaluate(1.0 + 1e-12, 0.1, 1000.0, 25.0)
    t, csx, calpha = sim.evaluate_saturating_point(model, 1.0 + 1e-12, 0.1, 1000.0, 25.0)
    lock = model.evaluate(1.0, 0.1, 1000.0, 25.0)
    assert (t.fx, t.fy, t.mz) == (lock.fx, lock.fy, lock.mz)
    assert csx and not calpha
    t, csx, calpha = sim.evaluate_saturating_point(model, 0.1, -math.pi / 2, 1000.0, 25.0)
    assert calpha and not csx and math.isfinite(t.fx)
    with pytest.raises(ValueError):
        sim.evaluate_saturating_point(model, 0.1, 0.0, -1.0, 25.0)


def test_wheel_errors_leave_the_state_unchanged():
    wheel = sim.Wheel(tt.HsriNbs2(SI))
    wheel.step(1e-3, 10.0, 0.5, 30.0, 0.3, 3000.0)
    before = wheel.state
    for dt in (-1.0, math.nan):
        with pytest.raises(ValueError, match="time step"):
            wheel.step(dt, 10.0, 0.5, 30.0, 0.3, 3000.0)
    with pytest.raises(ValueError, match="negative"):
        wheel.step(1e-3, 10.0, 0.5, 30.0, 0.3, -1.0)
    assert wheel.state == before
    with pytest.raises(ValueError, match="low_speed"):
        sim.Wheel(tt.HsriNbs2(SI), low_speed=0.0)
    with pytest.raises(ValueError, match="relaxation_length_x"):
        sim.Wheel(tt.HsriNbs2(SI), relaxation_lengths=(0.0, 1.0))
    wheel.set_state(0.0, 0.0)
    assert wheel.state == (0.0, 0.0)
    assert "WheelStep(fx=" in repr(wheel.step(1e-3, 10.0, 0.0, 33.0, 0.3, 3000.0))


def test_relaxation_lengths_and_load_dependence():
    report = tt.TireParams.fr70_14()
    assert sim.relaxation_lengths(report) == (19.75, 19.75)
    assert sim.relaxation_lengths(report.with_rigid_carcass()) == (3.75, 3.75)
    assert sim.tire_at_load(report, 4000.0) == report
    assert sim.tire_at_load(report, 1000.0, load_scaling=(1000.0, 0.5, 1.0, 1.0)) == report
    scaled = sim.tire_at_load(report, 4000.0, load_scaling=(1000.0, 0.5, 1.0, 0.0))
    assert scaled.contact_length == pytest.approx(15.0)
    assert scaled.braking_stiffness == pytest.approx(64_000.0)
    assert scaled.cornering_stiffness == 8_000.0
    table = sim.fr70_14_load_table()
    assert [r[0] for r in table] == [700.0, 900.0, 1000.0, 1100.0, 1600.0]
    assert sim.tire_at_load(report, 1000.0, load_table=table) == report
    assert sim.tire_at_load(report, 5000.0, load_table=table).contact_length == table[-1][1]
    si = sim.fr70_14_load_table(si=True)
    assert si[2][1] == pytest.approx(SI.contact_length)
    with pytest.raises(ValueError, match="not both"):
        sim.tire_at_load(report, 1.0, load_scaling=(1.0, 0, 0, 0), load_table=table)
    with pytest.raises(ValueError, match="strictly increasing"):
        sim.tire_at_load(report, 1.0, load_table=table[::-1])


@pytest.mark.parametrize("torque", [1000.0, 3000.0])
def test_python_quarter_car_stops_for_every_model(torque):
    qc = _example("quarter_car")
    for name in tt.MODEL_NAMES:
        r = qc.simulate(name, torque)
        assert 40.0 < r.stop_distance < 80.0 and 3.0 < r.stop_time < 5.0, name
        last = r.t > r.t[-1] - 1.0
        assert np.max(np.abs(r.v[last])) < 1e-3, name  # at rest: no limit cycle
        assert np.all(np.isfinite(r.fx))


def test_python_single_track_turns_left_and_settles():
    st = _example("single_track")
    for name in tt.MODEL_NAMES:
        res = st.simulate(name, 2.0)
        r, ay = res["yaw_rate"], res["lateral_acceleration"]
        assert r[-1] > 0.0 and ay[-1] == pytest.approx(20.0 * r[-1], rel=1e-3), name
        assert abs(r[-1] - r[-500]) < 1e-3 * r[-1], name  # steady state reached


def test_wheel_with_load_dependence():
    # SI: the wheel's relaxation mixes speeds and lengths, so both must use one length
    # unit (the report preset has lengths in inches but speeds in ft/s).
    model = tt.HsriNbs1(SI)
    alpha = math.radians(0.2)

    def stiffness(fz, **load):
        wheel = sim.Wheel(model, **load)
        for _ in range(3000):
            s = wheel.step(1e-3, 10.0, 10.0 * math.tan(alpha), 10.0 / 0.3, 0.3, fz)
        return -s.fy / alpha

    off = stiffness(1000.0), stiffness(8000.0)
    assert off[0] == pytest.approx(off[1], rel=1e-6)
    law = (1000.0, 0.5, 1.0, 1.0)
    on = stiffness(1000.0, load_scaling=law), stiffness(8000.0, load_scaling=law)
    assert on[0] == off[0]  # at the reference load: the tire itself
    assert on[1] / on[0] == pytest.approx(8.0, rel=0.01)
    table = sim.fr70_14_load_table(si=True)
    assert stiffness(table[2][0], load_table=table) == stiffness(table[2][0])


@pytest.mark.parametrize("name,args", [("quarter_car", ["--brake-torque", "3000"]), ("single_track", [])])
def test_python_examples_draw_their_plots(name, args, tmp_path, monkeypatch, capsys):
    pytest.importorskip("matplotlib")
    out = tmp_path / f"{name}.png"
    monkeypatch.setattr(sys, "argv", [name, *args, "--out", str(out)])
    _example(name).main()
    assert out.stat().st_size > 10_000
    printed = capsys.readouterr().out
    assert all(model in printed for model in tt.MODEL_NAMES)


def _quarter_car_stop(name: str, dt: float, torque: float) -> tuple[float, float, float]:
    """Distance to rest of a 400 kg quarter car braking from 30 m/s, and the largest |v|
    and spin over the last second of 3 s after the stop."""
    spin = sim.SpinWheel(
        tt.MODELS[name](SI),
        inertia=1.2,
        rolling_radius=0.3,
        omega=100.0,
    )
    v, x, t, stop = 30.0, 0.0, 0.0, None
    late_v, late_w = 0.0, 0.0
    while t < 12.0:
        step, omega, _, _, _ = spin.step(dt, v, 0.0, 3924.0, brake_torque=torque)
        v += dt * step.fx / 400.0
        x += dt * v
        t += dt
        if stop is None and v <= 0.0:
            stop = (x, t)
        if stop is not None and t > stop[1] + 2.0:
            late_v, late_w = max(late_v, abs(v)), max(late_w, abs(omega))
        if stop is not None and t > stop[1] + 3.0:
            break
    assert stop is not None, name
    return stop[0], late_v, late_w


@pytest.mark.parametrize("name", tt.MODEL_NAMES)
def test_spin_wheel_stops_at_20_ms_steps_as_at_1_ms(name: str) -> None:
    fine, _, _ = _quarter_car_stop(name, 1e-3, 3000.0)
    coarse, late_v, late_w = _quarter_car_stop(name, 0.02, 3000.0)
    assert abs(coarse - fine) <= 0.03 * fine
    assert late_v < 1e-3 and late_w == 0.0


def test_spin_wheel_brake_holds_and_inputs_are_checked() -> None:
    spin = sim.SpinWheel(
        tt.HsriNbs1(SI), inertia=1.2, rolling_radius=0.3
    )
    for _ in range(50):
        step, omega, brake, held, _ = spin.step(
            0.02, 0.0, 0.0, 3924.0, drive_torque=300.0, brake_torque=400.0
        )
        assert held and omega == 0.0 and brake == pytest.approx(300.0, rel=1e-9)
    with pytest.raises(ValueError):
        spin.step(0.02, 0.0, 0.0, 3924.0, brake_torque=-1.0)
    with pytest.raises(ValueError):
        sim.SpinWheel(tt.HsriNbs1(SI), inertia=0.0, rolling_radius=0.3)

//! A quarter car on the SI FR70-14 tyre: braking in a straight line from 30 m/s, or
//! driving off from rest.
//!
//! ```text
//! cargo run --release -p tiretrac-core --example quarter_car -- --model NAME --brake-torque NM [--dt S]
//! cargo run --release -p tiretrac-core --example quarter_car -- --model NAME --drive-torque NM [--dt S]
//! ```
//!
//! 400 kg on the corner, wheel inertia 1.2 kg m^2, rolling radius 0.3 m; steps of `--dt`
//! seconds (default 0.001). The tyre is a [`SpinWheel`]: a [`Wheel`] with transient slip
//! (relaxation lengths from the tyre's stiffnesses) and the low-speed treatment that
//! owns the wheel spin, integrated implicitly with the exact slope, the brake a Coulomb
//! friction torque with stiction. The car is integrated by semi-implicit Euler.
//!
//! * Braking: the brake torque capacity rises linearly to `NM` over 1 s. Prints the
//!   state every 0.5 s, checks over 3 s after the stop that the car stays at rest (no
//!   limit cycle), and ends with `stopped after D m in T s` (distance and time at which
//!   the speed first reaches 0).
//! * Drive-off: the drive torque `NM` from t = 0, the car at rest; ends with
//!   `reached V m/s after D m in T s` once the speed reaches 10 m/s, after a line with the
//!   number of sign changes of `Fx` (none expected: the tyre pushes forwards throughout).
//!
//! `--list-models` prints the model names, one a line. Exits with status 1 if a step
//! fails, a value is not finite, the car does not stop (or reach the speed), or `Fx`
//! changes sign during the drive-off.
use std::process::ExitCode;
use tiretrac_core::{
    sim::spin::{SpinWheel, Torques},
    sim::transient::LowSpeed,
    sim::transient::Relaxation,
    AnyModel, TireParams, Wheel, MODEL_NAMES,
};

const MASS: f64 = 400.0; // [kg] per corner
const INERTIA: f64 = 1.2; // [kg m^2]
const RADIUS: f64 = 0.3; // [m]
const G: f64 = 9.81; // [m/s^2]
const V0: f64 = 30.0; // [m/s] braking from
const V_TARGET: f64 = 10.0; // [m/s] drive-off to
const RAMP: f64 = 1.0; // [s] brake torque ramp
const SETTLE: f64 = 3.0; // [s] simulated after the stop
const T_MAX: f64 = 60.0; // [s]

fn usage() -> String {
    format!(
        "usage: quarter_car --model NAME (--brake-torque NM | --drive-torque NM) [--dt S]   (NAME: {})",
        MODEL_NAMES.join(", ")
    )
}

/// What to simulate.
enum Manoeuvre {
    Brake(f64),
    Drive(f64),
}

fn number(flag: &str, v: Option<String>) -> Result<f64, String> {
    let v = v.ok_or_else(usage)?;
    let x = v.parse::<f64>().map_err(|e| format!("{flag} {v}: {e}"))?;
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(format!("{flag} {v}: must be finite and >= 0"))
    }
}

fn args() -> Result<(String, Manoeuvre, f64), String> {
    let mut model = None;
    let mut manoeuvre = None;
    let mut dt = 1e-3;
    let mut it = std::env::args().skip(1);
    while let Some(a) = it.next() {
        match a.as_str() {
            "--list-models" => {
                println!("{}", MODEL_NAMES.join("\n"));
                std::process::exit(0);
            }
            "--model" => model = it.next(),
            "--brake-torque" => manoeuvre = Some(Manoeuvre::Brake(number(&a, it.next())?)),
            "--drive-torque" => manoeuvre = Some(Manoeuvre::Drive(number(&a, it.next())?)),
            "--dt" => dt = number(&a, it.next())?,
            _ => return Err(usage()),
        }
    }
    match (model, manoeuvre) {
        (Some(m), Some(t)) if dt > 0.0 => Ok((m, t, dt)),
        _ => Err(usage()),
    }
}

fn run() -> Result<(), String> {
    let (name, manoeuvre, dt) = args()?;
    let model = AnyModel::from_name(&name, TireParams::fr70_14_si())
        .ok_or_else(|| format!("unknown model {name:?}\n{}", usage()))?;
    // Low-speed band 0.5 m/s, damping gain 0.05 (docs/derivations/08-simulator.md).
    let low_speed = LowSpeed::new(0.5, 0.05).map_err(|e| e.to_string())?;
    let wheel = Wheel::new(model, Relaxation::FromTire, low_speed);
    let fz = MASS * G;
    let (v0, what) = match manoeuvre {
        Manoeuvre::Brake(t) => (V0, format!("brake torque {t} N m")),
        Manoeuvre::Drive(t) => (0.0, format!("drive torque {t} N m")),
    };
    let mut spin =
        SpinWheel::new(wheel, INERTIA, RADIUS, v0 / RADIUS).map_err(|e| e.to_string())?;
    let (mut t, mut x, mut v) = (0.0_f64, 0.0_f64, v0);
    let mut stop: Option<(f64, f64)> = None;
    let (mut settle_v, mut settle_fx) = (0.0_f64, 0.0_f64);
    let (mut last_sign, mut sign_changes) = (0.0_f64, 0_u32);
    println!("model {name}, {what}, dt = {dt} s, Fz = {fz} N");
    println!(
        "{:>7} {:>9} {:>9} {:>9} {:>10}",
        "t [s]", "v [m/s]", "w [1/s]", "sx'", "Fx [N]"
    );
    let mut printed = 0_u64;
    loop {
        let torques = match manoeuvre {
            Manoeuvre::Brake(torque) => Torques::new(0.0, torque * (t / RAMP).min(1.0)),
            Manoeuvre::Drive(torque) => Torques::new(torque, 0.0),
        }
        .map_err(|e| e.to_string())?;
        let s = spin
            .step(dt, v, 0.0, fz, torques)
            .map_err(|e| format!("t = {t:.3} s: {e}"))?;
        let fx = s.step.traction.fx;
        v += dt * fx / MASS;
        x += dt * v;
        t += dt;
        if ![v, x, s.omega, fx, s.step.state.sx]
            .iter()
            .all(|q| q.is_finite())
        {
            return Err(format!("t = {t:.3} s: non-finite state"));
        }
        if fx != 0.0 {
            if last_sign != 0.0 && fx.signum() != last_sign {
                sign_changes += 1;
            }
            last_sign = fx.signum();
        }
        // Every 0.5 s (to the step).
        if (t / 0.5 + 1e-9).floor() as u64 > printed {
            printed += 1;
            println!(
                "{t:7.3} {v:9.4} {:9.3} {:9.5} {fx:10.2}",
                s.omega, s.step.state.sx
            );
        }
        if t > T_MAX {
            return Err(format!("not done within {T_MAX} s"));
        }
        if let Manoeuvre::Drive(_) = manoeuvre {
            if v >= V_TARGET {
                println!("Fx sign changes: {sign_changes}");
                if sign_changes > 0 {
                    return Err(format!("Fx changed sign {sign_changes} times"));
                }
                println!("reached {v:.2} m/s after {x:.2} m in {t:.3} s");
                return Ok(());
            }
            continue;
        }
        match stop {
            None if v <= 0.0 => stop = Some((x, t)),
            Some((_, ts)) if t > ts + SETTLE - 1.0 => {
                settle_v = settle_v.max(v.abs());
                settle_fx = settle_fx.max(fx.abs());
            }
            _ => {}
        }
        if let Some((_, ts)) = stop {
            if t >= ts + SETTLE {
                break;
            }
        }
    }
    let Some((d, ts)) = stop else {
        return Err("did not stop".into());
    };
    println!("last second: max |v| = {settle_v:.2e} m/s, max |Fx| = {settle_fx:.2e} N, final x = {x:.4} m");
    if settle_v > 1e-3 {
        return Err(format!(
            "no rest after the stop: |v| up to {settle_v:e} m/s"
        ));
    }
    println!("stopped after {d:.2} m in {ts:.3} s");
    Ok(())
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("quarter_car: {e}");
            ExitCode::FAILURE
        }
    }
}

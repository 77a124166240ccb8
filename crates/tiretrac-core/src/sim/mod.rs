//! The simulator layer: wheel kinematics, the transient (relaxation-length) wheel,
//! saturation of slip inputs, the operating-range (load) laws the wheel that owns its
//! spin and (feature `derivatives`) the Jacobian of a step.

pub mod load;
pub mod saturation;
mod slope;
pub mod spin;
pub mod transient;
pub mod wheel;

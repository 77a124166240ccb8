//! Numbers: the scalar type the model kernels are written over ([`Scalar`](scalar::Scalar)),
//! its lane form for many points at once ([`Lanes`](lanes::Lanes)), its fixed-size dual form
//! for exact derivatives ([`Dual`](dual::Dual)), the overflow-safe
//! products and fast trigonometry the kernels share, and numerical quadrature. Nothing here
//! knows a tire.

pub mod dual;
pub mod lanes;
pub mod products;
pub mod quadrature;
pub mod scalar;
pub mod trig;

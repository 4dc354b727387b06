//! Compiled membership functions.
//!
//! [`Mf::eval`] reproduces fuzzylite 6's `Term::membership` formula by formula
//! (same operation order, same `1e-6` tolerant comparisons when `tol` is
//! [`MACHEPS`](crate::engine::norms::MACHEPS)), so that fuzzification and the
//! `resolution` mode match fuzzylite bit for bit. With `tol = 0` the comparisons
//! are exact, which is what the exact defuzzifiers integrate. One small
//! function per family: [`linear`] (the piecewise-linear shapes), [`bells`],
//! [`sigmoids`], [`splines`].
//!
//! Piecewise-linear shapes (points, triangle, trapezoid, rectangle, ramp,
//! discrete, binary, constant) also export their knots ([`Mf::knots`]): a list
//! of `(x, μ)` with flat extension beyond both ends, where two knots with the
//! same `x` are a jump.

mod bells;
mod integrals;
mod knots;
mod linear;
mod mf;
mod sigmoids;
mod splines;
mod tol;

pub(crate) use integrals::{erf_diff, erfc_abs, gaussian_area_moment};
pub(crate) use knots::{knots_left, knots_right, restrict};
pub(crate) use mf::{Mf, Vars};

#[cfg(test)]
mod tests;

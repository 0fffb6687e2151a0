//! The plots the command line draws, as SVG with plotters' SVG backend: a regulation's
//! convergence ([`convergence`]) and a sweep's C_g entries over its grid ([`sweep`]).

pub mod convergence;
pub mod sweep;

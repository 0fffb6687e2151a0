//! A point of the grasp's state space, the triple every solver reads: the chart (the
//! reference orientation of a spatial model and the states of its unilateral contacts,
//! [`crate::chart`]), the dependent variables φ_d = [u, f, τ, q, η] and the independent
//! ones φ_i = [w, k_q, σ] (eq. 17; docs/design.md, "Variables and units").
//!
//! The solvers take a [`Point`] where they read or move all three:
//! [`crate::solve_equilibrium`] moves φ_d (and the chart) with φ_i fixed,
//! [`crate::tangent()`], [`crate::compliance_derivative`], [`crate::stability`] and
//! [`crate::equilibrium_check`] read one. The model's evaluations
//! ([`crate::GraspModel`]) take its three parts sized: the [`Chart`] and φ_d, φ_i as
//! `OVector`s of the model's dimensions.

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OVector, U1};

use crate::chart::Chart;
use crate::errors::RuntimeError;
use crate::model::GraspModel;

/// A state (φ_d, φ_i) with its chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Point<D: Dim, I: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<I>,
{
    /// The chart of the state ([`Chart::NONE`] for a planar model without unilateral
    /// contacts).
    pub chart: Chart,
    /// φ_d = [u, f, τ, q, η] (n_d entries).
    pub phi_d: OVector<f64, D>,
    /// φ_i = [w, k_q, σ] (n_i entries).
    pub phi_i: OVector<f64, I>,
}

/// The [`Point`] of a model's dimensions.
pub type ModelPoint<M> = Point<<M as GraspModel>::D, <M as GraspModel>::I>;

impl<D: Dim, I: Dim> Point<D, I>
where
    DefaultAllocator: Allocator<D> + Allocator<I>,
{
    /// The point of these parts.
    pub fn new(chart: Chart, phi_d: OVector<f64, D>, phi_i: OVector<f64, I>) -> Self {
        Point {
            chart,
            phi_d,
            phi_i,
        }
    }

    /// The point of `m` with `chart`, φ_d = `phi_d` and φ_i = `phi_i` (copied).
    /// Errors: a length that is not the model's n_d or n_i
    /// ([`RuntimeError::DimensionMismatch`]).
    pub fn from_slices<M: GraspModel<D = D, I = I> + ?Sized>(
        m: &M,
        chart: Chart,
        phi_d: &[f64],
        phi_i: &[f64],
    ) -> Result<Self, RuntimeError> {
        let dims = m.dims();
        for (what, expected, found) in [
            ("phi_d", dims.n_d(), phi_d.len()),
            ("phi_i", dims.n_i(), phi_i.len()),
        ] {
            if expected != found {
                return Err(RuntimeError::DimensionMismatch {
                    what,
                    expected,
                    found,
                });
            }
        }
        let (d, i) = (m.dim_d(), m.dim_i());
        Ok(Point {
            chart,
            phi_d: OVector::from_iterator_generic(d, U1, phi_d.iter().copied()),
            phi_i: OVector::from_iterator_generic(i, U1, phi_i.iter().copied()),
        })
    }
}

//! Checked, scaled evaluation of a [`GraspModel`].

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OMatrix, OVector};

use crate::chart::Chart;
use crate::errors::RuntimeError;
use crate::linalg::first_non_finite;
use crate::model::{Dims, GraspModel};

/// Checks the model's sizes and scales; returns its [`Dims`].
pub(crate) fn check_model<M: GraspModel>(m: &M) -> Result<Dims, RuntimeError> {
    let dims = m.dims();
    let (nd, ni, nu) = (dims.n_d(), dims.n_i(), dims.n_u);
    let mismatch = |what, expected, found| {
        if expected == found {
            Ok(())
        } else {
            Err(RuntimeError::DimensionMismatch {
                what,
                expected,
                found,
            })
        }
    };
    mismatch("model dim_d", nd, m.dim_d().value())?;
    mismatch("model dim_i", ni, m.dim_i().value())?;
    mismatch("model dim_u", nu, m.dim_u().value())?;
    mismatch("residual_scale", nd, m.residual_scale().len())?;
    mismatch("variable_scale", nd, m.variable_scale().len())?;
    for (what, s) in [
        ("residual_scale must be finite and > 0", m.residual_scale()),
        ("variable_scale must be finite and > 0", m.variable_scale()),
    ] {
        if let Some(index) = s.iter().position(|&x| !(x.is_finite() && x > 0.0)) {
            return Err(RuntimeError::InvalidModel { what, index });
        }
    }
    Ok(dims)
}

/// Checks the lengths and finiteness of the chart, φ_d and φ_i.
pub(crate) fn check_point<M: GraspModel + ?Sized, D: Dim, I: Dim>(
    m: &M,
    dims: &Dims,
    chart: &Chart,
    phi_d: &OVector<f64, D>,
    phi_i: &OVector<f64, I>,
) -> Result<(), RuntimeError>
where
    DefaultAllocator: Allocator<D> + Allocator<I>,
{
    for (what, expected, v) in [
        ("chart", m.chart_len(), chart.as_slice()),
        ("phi_d", dims.n_d(), phi_d.as_slice()),
        ("phi_i", dims.n_i(), phi_i.as_slice()),
    ] {
        if v.len() != expected {
            return Err(RuntimeError::DimensionMismatch {
                what,
                expected,
                found: v.len(),
            });
        }
        if let Some(index) = first_non_finite(v) {
            return Err(RuntimeError::NonFinite { what, index });
        }
    }
    Ok(())
}

/// The scaled residual W_e^{1/2} E(φ) (row r divided by `residual_scale[r]`).
pub(crate) fn scaled_residual<M: GraspModel>(
    m: &M,
    chart: &Chart,
    phi_d: &[f64],
    phi_i: &[f64],
    out: &mut [f64],
) -> Result<(), RuntimeError> {
    m.residual(chart.as_slice(), phi_d, phi_i, out);
    if let Some(index) = first_non_finite(out) {
        return Err(RuntimeError::NonFinite {
            what: "residual",
            index,
        });
    }
    for (o, s) in out.iter_mut().zip(m.residual_scale()) {
        *o /= s;
    }
    Ok(())
}

/// Φ_d* and Φ_i* (eq. 32) at φ, checked for finiteness, unscaled.
pub(crate) fn jacobians<M: GraspModel>(
    m: &M,
    chart: &Chart,
    phi_d: &[f64],
    phi_i: &[f64],
    jd: &mut OMatrix<f64, M::D, M::D>,
    ji: &mut OMatrix<f64, M::D, M::I>,
) -> Result<(), RuntimeError>
where
    DefaultAllocator: Allocator<M::D, M::D> + Allocator<M::D, M::I>,
{
    m.jacobians(
        chart.as_slice(),
        phi_d,
        phi_i,
        jd.as_mut_slice(),
        ji.as_mut_slice(),
    );
    if let Some(index) = first_non_finite(jd.as_slice()) {
        return Err(RuntimeError::NonFinite {
            what: "jacobian_d",
            index,
        });
    }
    if let Some(index) = first_non_finite(ji.as_slice()) {
        return Err(RuntimeError::NonFinite {
            what: "jacobian_i",
            index,
        });
    }
    Ok(())
}

/// Scales Φ_d* in place to W_e^{1/2} Φ_d* S_v: row r / `residual_scale[r]`, column c ×
/// `variable_scale[c]`.
pub(crate) fn scale_jd<M: GraspModel, D: Dim>(m: &M, jd: &mut OMatrix<f64, D, D>)
where
    DefaultAllocator: Allocator<D, D>,
{
    let rs = m.residual_scale();
    let vs = m.variable_scale();
    let n = jd.nrows();
    for c in 0..n {
        for r in 0..n {
            jd[(r, c)] *= vs[c] / rs[r];
        }
    }
}

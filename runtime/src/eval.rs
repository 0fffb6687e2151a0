//! Checked, scaled evaluation of a [`GraspModel`].

use nalgebra::allocator::Allocator;
use nalgebra::{DefaultAllocator, Dim, OMatrix, OVector, U1};

use crate::chart::Chart;
use crate::errors::RuntimeError;
use crate::linalg::first_non_finite;
use crate::model::{Dims, GraspModel, ModelAllocator};
use crate::point::Point;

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
    if let Some(p) = m.jacobian_pattern() {
        mismatch("jacobian_pattern d_cols", p.d_rows.len(), p.d_cols.len())?;
        mismatch("jacobian_pattern i_cols", p.i_rows.len(), p.i_cols.len())?;
        for (what, rows, cols, n_cols) in [
            (
                "jacobian_pattern: Φ_d* entry outside n_d × n_d",
                p.d_rows,
                p.d_cols,
                nd,
            ),
            (
                "jacobian_pattern: Φ_i* entry outside n_d × n_i",
                p.i_rows,
                p.i_cols,
                ni,
            ),
        ] {
            if let Some(index) = rows
                .iter()
                .zip(cols)
                .position(|(&r, &c)| r as usize >= nd || c as usize >= n_cols)
            {
                return Err(RuntimeError::InvalidModel { what, index });
            }
        }
    }
    Ok(dims)
}

/// Checks the lengths and finiteness of the chart, φ_d and φ_i.
pub(crate) fn check_point<M: GraspModel + ?Sized, D: Dim, I: Dim>(
    m: &M,
    dims: &Dims,
    point: &Point<D, I>,
) -> Result<(), RuntimeError>
where
    DefaultAllocator: Allocator<D> + Allocator<I>,
{
    for (what, expected, v) in [
        ("chart", m.chart_len(), point.chart.as_slice()),
        ("phi_d", dims.n_d(), point.phi_d.as_slice()),
        ("phi_i", dims.n_i(), point.phi_i.as_slice()),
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
    if point.chart.n_unilateral() != m.n_unilateral() {
        return Err(RuntimeError::DimensionMismatch {
            what: "chart: unilateral contact states",
            expected: m.n_unilateral(),
            found: point.chart.n_unilateral(),
        });
    }
    Ok(())
}

/// The scaled residual W_e^{1/2} E(φ) (row r divided by `residual_scale[r]`).
pub(crate) fn scaled_residual<M: GraspModel>(
    m: &M,
    chart: &Chart,
    phi_d: &OVector<f64, M::D>,
    phi_i: &OVector<f64, M::I>,
    out: &mut OVector<f64, M::D>,
) -> Result<(), RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    m.residual(chart, phi_d, phi_i, out);
    let out = out.as_mut_slice();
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

/// Φ_d* and Φ_i* (eq. 32) at φ, checked for finiteness, unscaled. A model with a
/// [`GraspModel::jacobian_pattern`] writes (and is checked on) its structural non-zeros
/// only, through its fused [`GraspModel::evaluate`]: `jd` and `ji` must hold 0 outside
/// the pattern (zeroed storage that only this function writes).
pub(crate) fn jacobians<M: GraspModel>(
    m: &M,
    chart: &Chart,
    phi_d: &OVector<f64, M::D>,
    phi_i: &OVector<f64, M::I>,
    jd: &mut OMatrix<f64, M::D, M::D>,
    ji: &mut OMatrix<f64, M::D, M::I>,
) -> Result<(), RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    if m.jacobian_pattern().is_some() {
        let mut e = OVector::<f64, M::D>::zeros_generic(jd.shape_generic().0, U1);
        m.evaluate(chart, phi_d, phi_i, &mut e, Some((jd, ji)));
    } else {
        m.jacobians(chart, phi_d, phi_i, jd, ji);
    }
    check_jacobians(m, jd, ji)
}

/// The scaled residual W_e^{1/2} E into `r` and the unscaled Φ_d*, Φ_i* at one point in
/// one evaluation of the model ([`GraspModel::evaluate`]), checked for finiteness; the
/// storage rules of [`jacobians`] apply.
pub(crate) fn evaluate_scaled<M: GraspModel>(
    m: &M,
    chart: &Chart,
    phi_d: &OVector<f64, M::D>,
    phi_i: &OVector<f64, M::I>,
    r: &mut OVector<f64, M::D>,
    jd: &mut OMatrix<f64, M::D, M::D>,
    ji: &mut OMatrix<f64, M::D, M::I>,
) -> Result<(), RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    m.evaluate(chart, phi_d, phi_i, r, Some((&mut *jd, &mut *ji)));
    let r = r.as_mut_slice();
    if let Some(index) = first_non_finite(r) {
        return Err(RuntimeError::NonFinite {
            what: "residual",
            index,
        });
    }
    for (o, s) in r.iter_mut().zip(m.residual_scale()) {
        *o /= s;
    }
    check_jacobians(m, jd, ji)
}

/// The first non-finite entry of `v` among the dense column-major positions
/// `c · n + r` of a pattern (all of `v` without one).
fn first_non_finite_in(v: &[f64], n: usize, pattern: Option<(&[u16], &[u16])>) -> Option<usize> {
    match pattern {
        Some((rows, cols)) => rows
            .iter()
            .zip(cols)
            .map(|(&r, &c)| c as usize * n + r as usize)
            .find(|&k| !v[k].is_finite()),
        None => first_non_finite(v),
    }
}

fn check_jacobians<M: GraspModel>(
    m: &M,
    jd: &OMatrix<f64, M::D, M::D>,
    ji: &OMatrix<f64, M::D, M::I>,
) -> Result<(), RuntimeError>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let p = m.jacobian_pattern();
    let n = jd.nrows();
    if let Some(index) = first_non_finite_in(jd.as_slice(), n, p.map(|p| (p.d_rows, p.d_cols))) {
        return Err(RuntimeError::NonFinite {
            what: "jacobian_d",
            index,
        });
    }
    if let Some(index) = first_non_finite_in(ji.as_slice(), n, p.map(|p| (p.i_rows, p.i_cols))) {
        return Err(RuntimeError::NonFinite {
            what: "jacobian_i",
            index,
        });
    }
    Ok(())
}

/// Scales Φ_d* in place to W_e^{1/2} Φ_d* S_v: row r / `residual_scale[r]`, column c ×
/// `variable_scale[c]` (the structural non-zeros only, for a model with a pattern).
pub(crate) fn scale_jd<M: GraspModel, D: Dim>(m: &M, jd: &mut OMatrix<f64, D, D>)
where
    DefaultAllocator: Allocator<D, D>,
{
    let Some(p) = m.jacobian_pattern() else {
        return scale_jd_dense(m, jd);
    };
    let rs = m.residual_scale();
    let vs = m.variable_scale();
    let n = jd.nrows();
    let a = jd.as_mut_slice();
    for (&r, &c) in p.d_rows.iter().zip(p.d_cols) {
        let (r, c) = (r as usize, c as usize);
        a[c * n + r] *= vs[c] / rs[r];
    }
}

/// [`scale_jd`] over every entry, for a matrix whose non-zeros are no longer the model's
/// pattern (after a change of coordinates, the `shift` module).
pub(crate) fn scale_jd_dense<M: GraspModel, D: Dim>(m: &M, jd: &mut OMatrix<f64, D, D>)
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

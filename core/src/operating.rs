//! The operating state (docs/design.md, "Operating state"): a model's `[operating] sigma`
//! is reached from the unloaded start by continuation in σ, and every command then starts
//! there. [`Operating`] is the model with that start: it answers as the model it wraps,
//! but its initial σ ([`GraspModel::sigma0`]), φ_d and chart are the operating state's.
//! The generated code and the firmware keep the unloaded start; `--from-unloaded`
//! ([`graspc_codegen::LoadOptions::from_unloaded`]) skips the continuation.

use graspc_runtime::chart::MAX_UNILATERAL;
use graspc_runtime::{
    Chart, ContactSpec, Dims, GraspModel, InnerOptions, JacobianPattern, JacobiansMut,
    ModelAllocator, Part, Point, UnilateralSpec,
};
use nalgebra::{DefaultAllocator, OMatrix, OVector, U1};

use crate::errors::Error;
use crate::stop::StopReason as _;

/// Smallest continuation step, as a fraction of the way from the unloaded start.
const MIN_STEP: f64 = 1.0 / 1024.0;

/// A model started at its operating state.
pub struct Operating<'a, M: GraspModel> {
    inner: &'a M,
    sigma: Vec<f64>,
    phi_d: Vec<f64>,
    chart: Vec<f64>,
}

/// Reach σ = `sigma` from `m`'s unloaded start (σ = 0, the start's k_q, w = 0) by
/// continuation: steps of an eighth of the way, each solved from the last, halved on a
/// failed solve down to 1/1024 of it. A named error when it cannot be reached.
pub fn reach<'a, M: GraspModel>(m: &'a M, sigma: &[f64]) -> Result<Operating<'a, M>, Error>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let d = m.dims();
    let fail = |message: String| Error::Usage {
        option: "operating".into(),
        message: format!(
            "model `{}`: [operating] sigma = {sigma:?} is not reached from the unloaded start by continuation: {message} (run with --from-unloaded to start unloaded)",
            m.name()
        ),
    };
    if sigma.len() != d.n_s {
        return Err(fail(format!(
            "{} values for {} synergies",
            sigma.len(),
            d.n_s
        )));
    }
    let mut phi_i = vec![0.0; d.n_i()];
    phi_i[Part::Kq.range(&d)].copy_from_slice(m.kq0());
    let mut phi_d = OVector::<f64, M::D>::zeros_generic(m.dim_d(), U1);
    m.initial_phi_d(&mut phi_d);
    let mut point = Point::new(
        Chart::initial(m),
        phi_d,
        OVector::<f64, M::I>::from_column_slice_generic(m.dim_i(), U1, &phi_i),
    );
    let sr = Part::Sigma.range(&d);
    let (mut at, mut step) = (0.0_f64, 0.125_f64);
    while at < 1.0 {
        let next = (at + step).min(1.0);
        let mut trial = point.clone();
        for (k, r) in sr.clone().enumerate() {
            trial.phi_i[r] = next * sigma[k];
        }
        match graspc_runtime::solve_equilibrium(m, &mut trial, &InnerOptions::default()) {
            Ok(rep) if rep.converged() => {
                point = trial;
                at = next;
                step = (2.0 * step).min(0.125);
            }
            Ok(rep) if step > MIN_STEP => {
                let _ = rep;
                step *= 0.5;
            }
            Ok(rep) => {
                return Err(fail(format!(
                    "the equilibrium solve stopped ({}) at {:.4} of the way",
                    rep.stop.name(),
                    at
                )));
            }
            Err(e) => return Err(fail(e.to_string())),
        }
    }
    let n = m.chart_len();
    Ok(Operating {
        inner: m,
        sigma: sigma.to_vec(),
        phi_d: point.phi_d.as_slice().to_vec(),
        chart: point.chart.as_slice()[..n.min(point.chart.as_slice().len())].to_vec(),
    })
}

impl<M: GraspModel> GraspModel for Operating<'_, M> {
    type D = M::D;
    type I = M::I;
    type U = M::U;

    fn name(&self) -> &str {
        self.inner.name()
    }
    fn dims(&self) -> Dims {
        self.inner.dims()
    }
    fn dim_d(&self) -> Self::D {
        self.inner.dim_d()
    }
    fn dim_i(&self) -> Self::I {
        self.inner.dim_i()
    }
    fn dim_u(&self) -> Self::U {
        self.inner.dim_u()
    }
    fn chart_len(&self) -> usize {
        self.inner.chart_len()
    }
    /// The operating state's chart.
    fn initial_chart(&self, out: &mut [f64]) {
        let n = out.len().min(self.chart.len());
        out[..n].copy_from_slice(&self.chart[..n]);
    }
    fn residual(
        &self,
        chart: &Chart,
        phi_d: &OVector<f64, Self::D>,
        phi_i: &OVector<f64, Self::I>,
        out: &mut OVector<f64, Self::D>,
    ) where
        DefaultAllocator: ModelAllocator<Self::D, Self::I, Self::U>,
    {
        self.inner.residual(chart, phi_d, phi_i, out);
    }
    fn jacobians(
        &self,
        chart: &Chart,
        phi_d: &OVector<f64, Self::D>,
        phi_i: &OVector<f64, Self::I>,
        jac_d: &mut OMatrix<f64, Self::D, Self::D>,
        jac_i: &mut OMatrix<f64, Self::D, Self::I>,
    ) where
        DefaultAllocator: ModelAllocator<Self::D, Self::I, Self::U>,
    {
        self.inner.jacobians(chart, phi_d, phi_i, jac_d, jac_i);
    }
    fn jacobian_pattern(&self) -> Option<JacobianPattern<'_>> {
        self.inner.jacobian_pattern()
    }
    fn evaluate(
        &self,
        chart: &Chart,
        phi_d: &OVector<f64, Self::D>,
        phi_i: &OVector<f64, Self::I>,
        e: &mut OVector<f64, Self::D>,
        jac: Option<JacobiansMut<'_, Self::D, Self::I>>,
    ) where
        DefaultAllocator: ModelAllocator<Self::D, Self::I, Self::U>,
    {
        self.inner.evaluate(chart, phi_d, phi_i, e, jac);
    }
    fn jacobians_directional(
        &self,
        chart: &Chart,
        phi_d: &OVector<f64, Self::D>,
        phi_i: &OVector<f64, Self::I>,
        v_d: &OVector<f64, Self::D>,
        v_i: &OVector<f64, Self::I>,
        djac_d: &mut OMatrix<f64, Self::D, Self::D>,
        djac_i: &mut OMatrix<f64, Self::D, Self::I>,
    ) -> bool
    where
        DefaultAllocator: ModelAllocator<Self::D, Self::I, Self::U>,
    {
        self.inner
            .jacobians_directional(chart, phi_d, phi_i, v_d, v_i, djac_d, djac_i)
    }
    fn residual_scale(&self) -> &[f64] {
        self.inner.residual_scale()
    }
    fn variable_scale(&self) -> &[f64] {
        self.inner.variable_scale()
    }
    /// The operating state's φ_d.
    fn initial_phi_d(&self, out: &mut OVector<f64, Self::D>)
    where
        DefaultAllocator: ModelAllocator<Self::D, Self::I, Self::U>,
    {
        out.as_mut_slice().copy_from_slice(&self.phi_d);
    }
    fn kq0(&self) -> &[f64] {
        self.inner.kq0()
    }
    /// The operating σ.
    fn sigma0(&self) -> &[f64] {
        &self.sigma
    }
    fn kq_min(&self) -> &[f64] {
        self.inner.kq_min()
    }
    fn kq_max(&self) -> &[f64] {
        self.inner.kq_max()
    }
    fn sigma_bounds(&self) -> Option<(&[f64], &[f64])> {
        self.inner.sigma_bounds()
    }
    fn synergy_compliance(&self) -> &[f64] {
        self.inner.synergy_compliance()
    }
    fn locked(&self) -> &[bool] {
        self.inner.locked()
    }
    fn variable_name(&self, i: usize) -> &str {
        self.inner.variable_name(i)
    }
    fn u_is_angle(&self) -> &[bool] {
        self.inner.u_is_angle()
    }
    fn n_contacts(&self) -> usize {
        self.inner.n_contacts()
    }
    fn contact(&self, i: usize) -> Option<ContactSpec<'_>> {
        self.inner.contact(i)
    }
    fn n_unilateral(&self) -> usize {
        self.inner.n_unilateral()
    }
    fn unilateral(&self, i: usize) -> Option<UnilateralSpec> {
        self.inner.unilateral(i)
    }
    fn penetrations(
        &self,
        chart: &Chart,
        phi_d: &OVector<f64, Self::D>,
        phi_i: &OVector<f64, Self::I>,
        out: &mut [f64; MAX_UNILATERAL],
    ) where
        DefaultAllocator: ModelAllocator<Self::D, Self::I, Self::U>,
    {
        self.inner.penetrations(chart, phi_d, phi_i, out);
    }
    fn grasp_centre(
        &self,
        chart: &Chart,
        phi_d: &OVector<f64, Self::D>,
        phi_i: &OVector<f64, Self::I>,
    ) -> Option<[f64; 3]>
    where
        DefaultAllocator: ModelAllocator<Self::D, Self::I, Self::U>,
    {
        self.inner.grasp_centre(chart, phi_d, phi_i)
    }
}

/// Run `job` on `m` at σ = `operating` (reached by continuation) when it is given, else
/// on `m` itself.
pub fn run_at<M: GraspModel, J: crate::api::Job>(
    m: &M,
    operating: Option<&[f64]>,
    ev: crate::api::Evaluation,
    job: J,
) -> Result<J::Output, Error>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    match operating {
        Some(s) => Ok(job.run(&reach(m, s)?, ev)),
        None => Ok(job.run(m, ev)),
    }
}

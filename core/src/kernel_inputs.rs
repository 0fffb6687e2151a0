//! The states a model's kernel is timed at, shared by `graspc bench` and the criterion
//! benchmark's "graspc fused kernel" row (`bench/benches/kernel.rs`), so that both time
//! one code path — [`GraspModel::evaluate`] with Φ_d* and Φ_i* — on the same inputs, in
//! the same chart, with the same output writes.

use graspc_runtime::{
    Chart, GraspModel, InnerOptions, ModelAllocator, ModelPoint, Point, solve_equilibrium,
};
use nalgebra::{DefaultAllocator, OMatrix, OVector, U1};

use crate::errors::Error;

/// Number of states the kernel cycles through, so that no call sees the previous one's
/// arguments.
pub const N_POINTS: usize = 16;

/// One timed state: (φ_d, φ_i).
pub type KernelState<M> = (
    OVector<f64, <M as GraspModel>::D>,
    OVector<f64, <M as GraspModel>::I>,
);

/// The timed states: around the model's start state solved to its equilibrium (σ = the
/// model's own start, [`GraspModel::sigma0`]), every φ_d entry moved by up to
/// ±5·10⁻⁴ of its variable scale and every φ_i entry by up to ±5·10⁻⁴ of itself
/// (a fixed xorshift sequence); for a spatial model at the chart origin ω = 0, where the
/// solvers ask for Jacobians (they re-centre the chart first) and the generated kernel
/// is specialised.
pub struct KernelInputs<M: GraspModel>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    /// The equilibrium's chart, shared by every state.
    pub chart: Chart,
    /// The equilibrium the states are around.
    pub equilibrium: ModelPoint<M>,
    /// The states, [`N_POINTS`] of them.
    pub states: Vec<KernelState<M>>,
}

/// A small deterministic generator of values in [−½, ½) (xorshift).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    }
}

/// The states of [`KernelInputs`] for `m`. Errors: the start has no equilibrium.
pub fn kernel_inputs<M: GraspModel>(m: &M) -> Result<KernelInputs<M>, Error>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let dims = m.dims();
    let (d, i) = (m.dim_d(), m.dim_i());
    let mut phi_d = OVector::<f64, M::D>::zeros_generic(d, U1);
    m.initial_phi_d(&mut phi_d);
    let mut phi_i = OVector::<f64, M::I>::zeros_generic(i, U1);
    let [_, k0, s0] = dims.i_offsets();
    phi_i.as_mut_slice()[k0..s0].copy_from_slice(m.kq0());
    for (x, s) in phi_i.as_mut_slice()[s0..].iter_mut().zip(m.sigma0()) {
        *x = *s;
    }
    let mut point = Point::new(Chart::initial(m), phi_d, phi_i);
    let rep = solve_equilibrium(m, &mut point, &InnerOptions::default()).map_err(Error::from)?;
    if !rep.converged() {
        use crate::stop::StopReason as _;
        return Err(Error::NoEquilibrium {
            reason: rep.stop.name().to_string(),
            detail: crate::stop::inner_stop_detail(rep.stop),
            groups: crate::api::residual_groups(m, &point),
            best: Some(Box::new(crate::api::State::of_point(&dims, &point))),
        });
    }
    let vs = m.variable_scale();
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let states = (0..N_POINTS)
        .map(|_| {
            let mut pd = point.phi_d.clone();
            for (k, x) in pd.iter_mut().enumerate() {
                *x += 1e-3 * vs[k] * rng.next();
            }
            let mut pi = point.phi_i.clone();
            for x in pi.iter_mut() {
                *x *= 1.0 + 1e-3 * rng.next();
            }
            if m.chart_len() > 0 {
                pd.as_mut_slice()[3..6].fill(0.0);
            }
            (pd, pi)
        })
        .collect();
    Ok(KernelInputs {
        chart: point.chart,
        equilibrium: point,
        states,
    })
}

/// Output storage for [`GraspModel::evaluate`] with both Jacobians.
pub type KernelOutputs<M> = (
    OVector<f64, <M as GraspModel>::D>,
    OMatrix<f64, <M as GraspModel>::D, <M as GraspModel>::D>,
    OMatrix<f64, <M as GraspModel>::D, <M as GraspModel>::I>,
);

/// Zeroed outputs for [`GraspModel::evaluate`] of `m`.
pub fn kernel_outputs<M: GraspModel>(m: &M) -> KernelOutputs<M>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let (d, i) = (m.dim_d(), m.dim_i());
    (
        OVector::<f64, M::D>::zeros_generic(d, U1),
        OMatrix::<f64, M::D, M::D>::zeros_generic(d, d),
        OMatrix::<f64, M::D, M::I>::zeros_generic(d, i),
    )
}

/// The timed call: state `at` of `inputs` through [`GraspModel::evaluate`], E and both
/// Jacobians into `out`.
#[inline]
pub fn evaluate_at<M: GraspModel>(
    m: &M,
    inputs: &KernelInputs<M>,
    at: usize,
    out: &mut KernelOutputs<M>,
) where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let (pd, pi) = &inputs.states[at];
    let (e, jd, ji) = out;
    m.evaluate(
        &inputs.chart,
        std::hint::black_box(pd),
        pi,
        e,
        Some((jd, ji)),
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The states are the same in every call (both timings see one input sequence),
    /// distinct, at ω = 0 for a spatial model, near the equilibrium they are built
    /// around (which is one: E ≈ 0 there), and the timed call writes finite outputs.
    #[test]
    fn the_timed_states_are_fixed_distinct_and_near_an_equilibrium() {
        let m = crate::compiled::Pinch3d;
        let (a, b) = (kernel_inputs(&m).unwrap(), kernel_inputs(&m).unwrap());
        assert_eq!(a.states, b.states);
        assert_eq!(a.states.len(), N_POINTS);
        assert_ne!(a.states[0], a.states[1]);
        let mut out = kernel_outputs(&m);
        let (e, _, _) = &mut out;
        m.residual(&a.chart, &a.equilibrium.phi_d, &a.equilibrium.phi_i, e);
        let rs = m.residual_scale();
        assert!(e.iter().zip(rs).all(|(x, s)| (x / s).abs() < 1e-8), "{e}");
        let vs = m.variable_scale();
        for (k, (pd, pi)) in a.states.iter().enumerate() {
            assert!(pd.as_slice()[3..6].iter().all(|&w| w == 0.0));
            for (j, (x, y)) in pd.iter().zip(a.equilibrium.phi_d.iter()).enumerate() {
                if !(3..6).contains(&j) {
                    assert!((x - y).abs() <= 5e-4 * vs[j], "state {k}, φ_d[{j}]");
                }
            }
            for (x, y) in pi.iter().zip(a.equilibrium.phi_i.iter()) {
                assert!((x - y).abs() <= 5e-4 * y.abs());
            }
            evaluate_at(&m, &a, k, &mut out);
            let (e, jd, ji) = &out;
            assert!(
                e.iter()
                    .chain(jd.iter())
                    .chain(ji.iter())
                    .all(|x| x.is_finite())
            );
        }
    }
}

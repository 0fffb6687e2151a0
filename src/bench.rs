//! `graspc bench MODEL`: the speed of a model's kernel (E + Φ_d* + Φ_i* in one
//! evaluation, [`GraspModel::evaluate`], at states near the start; for spatial models
//! at the chart origin ω = 0, where the solvers evaluate it) and of the equilibrium
//! solve on this machine.

use std::time::Instant;

use graspc_runtime::{Chart, GraspModel, InnerOptions, ModelAllocator, Point, solve_equilibrium};
use nalgebra::{DefaultAllocator, OMatrix, OVector, U1};
use serde::Serialize;

use graspc::api::Evaluation;
use graspc::errors::Error;

/// Batches of kernel evaluations timed (min and median over them).
pub const KERNEL_BATCHES: usize = 200;
/// Kernel evaluations per batch.
pub const KERNEL_CALLS_PER_BATCH: usize = 32;
/// Solves timed (median over them).
pub const SOLVES: usize = 21;
/// Input states the kernel cycles through.
const N_POINTS: usize = 16;

/// What `graspc bench` reports.
#[derive(Debug, Clone, Serialize)]
pub struct BenchOutput {
    /// The model's name.
    pub model: String,
    /// `compiled` or `interpreted`.
    pub evaluation: &'static str,
    /// Fastest batch, ns per kernel evaluation.
    pub kernel_ns_min: f64,
    /// Median batch, ns per kernel evaluation.
    pub kernel_ns_median: f64,
    /// Median equilibrium solve (from a perturbed start), µs.
    pub solve_us_median: f64,
    /// Batches timed.
    pub batches: usize,
    /// Kernel evaluations per batch.
    pub calls_per_batch: usize,
    /// Solves timed.
    pub solves: usize,
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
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

/// Times model `m`'s kernel and solve (the `bench` command).
pub fn bench<M: GraspModel>(m: &M, ev: Evaluation) -> Result<BenchOutput, Error>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let dims = m.dims();
    let nd = dims.n_d();
    let (d, i) = (m.dim_d(), m.dim_i());
    let mut phi_d = OVector::<f64, M::D>::zeros_generic(d, U1);
    m.initial_phi_d(&mut phi_d);
    let mut phi_i = OVector::<f64, M::I>::zeros_generic(i, U1);
    let [_, k0, s0] = dims.i_offsets();
    phi_i.as_mut_slice()[k0..s0].copy_from_slice(m.kq0());
    let chart = Chart::initial(m);
    let vs = m.variable_scale().to_vec();
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    // states around the initial equilibrium, so that no call sees the previous arguments
    let points: Vec<Vec<f64>> = (0..N_POINTS)
        .map(|_| {
            (0..nd)
                .map(|k| phi_d[k] + 1e-3 * vs[k] * rng.next())
                .collect()
        })
        .collect();
    // the kernel at the chart origin ω = 0 of a spatial model, where the solvers ask
    // for Jacobians (they re-centre the chart first) and the generated kernel is
    // specialised; the solves start from the perturbed states themselves
    let kernel_points: Vec<OVector<f64, M::D>> = points
        .iter()
        .map(|p| {
            let mut p = OVector::<f64, M::D>::from_column_slice_generic(d, U1, p);
            if m.chart_len() > 0 {
                p.as_mut_slice()[3..6].fill(0.0);
            }
            p
        })
        .collect();
    let mut e = OVector::<f64, M::D>::zeros_generic(d, U1);
    let mut jd = OMatrix::<f64, M::D, M::D>::zeros_generic(d, d);
    let mut ji = OMatrix::<f64, M::D, M::I>::zeros_generic(d, i);
    let mut per_call = Vec::with_capacity(KERNEL_BATCHES);
    let mut at = 0;
    for _ in 0..KERNEL_BATCHES {
        let t = Instant::now();
        for _ in 0..KERNEL_CALLS_PER_BATCH {
            at = (at + 1) % N_POINTS;
            m.evaluate(
                &chart,
                std::hint::black_box(&kernel_points[at]),
                &phi_i,
                &mut e,
                Some((&mut jd, &mut ji)),
            );
        }
        per_call.push(t.elapsed().as_nanos() as f64 / KERNEL_CALLS_PER_BATCH as f64);
    }
    if let Some(index) = e.iter().chain(jd.iter()).position(|x| !x.is_finite()) {
        return Err(Error::Numerical(graspc_runtime::RuntimeError::NonFinite {
            what: "kernel output",
            index,
        }));
    }
    let kernel_ns_min = per_call.iter().copied().fold(f64::INFINITY, f64::min);
    let kernel_ns_median = median(&mut per_call);
    // solves from perturbed starts back to the initial equilibrium
    let mut solve_us = Vec::with_capacity(SOLVES);
    for k in 0..SOLVES {
        let mut p = phi_d.clone();
        p.as_mut_slice().copy_from_slice(&points[k % N_POINTS]);
        let mut point = Point::new(chart, p, phi_i.clone());
        let t = Instant::now();
        use graspc::stop::StopReason as _;
        let rep = solve_equilibrium(m, &mut point, &InnerOptions::default());
        solve_us.push(t.elapsed().as_nanos() as f64 / 1e3);
        let rep = rep.map_err(|e| {
            graspc::api::named(
                m,
                e,
                &point.chart,
                point.phi_d.as_slice(),
                point.phi_i.as_slice(),
            )
        })?;
        // a time is only worth reporting for a solve that found the equilibrium: a model
        // whose solve fails is a failure of the command (exit 3), with the solver's reason
        if !rep.converged() {
            return Err(Error::NoEquilibrium {
                reason: rep.stop.name().to_string(),
                detail: graspc::stop::inner_stop_detail(rep.stop),
                groups: graspc::api::residual_groups(m, &point),
                best: Some(Box::new(graspc::api::State::of_point(&dims, &point))),
            });
        }
    }
    let solve_us_median = median(&mut solve_us);
    Ok(BenchOutput {
        model: m.name().to_string(),
        evaluation: match ev {
            Evaluation::Compiled => "compiled",
            Evaluation::Interpreted => "interpreted",
        },
        kernel_ns_min,
        kernel_ns_median,
        solve_us_median,
        batches: KERNEL_BATCHES,
        calls_per_batch: KERNEL_CALLS_PER_BATCH,
        solves: SOLVES,
    })
}

/// The `bench` command's job for [`graspc::api::with_model`].
pub struct BenchJob;
impl graspc::api::Job for BenchJob {
    type Output = Result<BenchOutput, Error>;
    fn run<M: GraspModel>(self, m: &M, ev: Evaluation) -> Self::Output
    where
        DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        bench(m, ev)
    }
}

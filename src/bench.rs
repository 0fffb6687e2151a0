//! `graspc bench MODEL`: the speed of a model's kernel (E + Φ_d* + Φ_i* in one
//! evaluation, [`GraspModel::evaluate`], at the states of [`graspc::kernel_inputs`]:
//! near the start's equilibrium; for spatial models at the chart origin ω = 0, where
//! the solvers evaluate it) and of the equilibrium solve on this machine. The kernel's
//! figure times what the criterion benchmark's "graspc fused kernel" row times.

use std::time::Instant;

use graspc_runtime::{GraspModel, InnerOptions, ModelAllocator, Point, solve_equilibrium};
use nalgebra::DefaultAllocator;
use serde::Serialize;

use graspc::api::Evaluation;
use graspc::errors::Error;
use graspc::kernel_inputs;

/// Batches of kernel evaluations timed (min and median over them).
pub const KERNEL_BATCHES: usize = 200;
/// Kernel evaluations per batch.
pub const KERNEL_CALLS_PER_BATCH: usize = 32;
/// Solves timed (median over them).
pub const SOLVES: usize = 21;

/// What `graspc bench` reports.
#[derive(Debug, Clone, Serialize)]
pub struct BenchOutput {
    /// The model's name.
    pub model: String,
    /// `compiled`, `jit` or `interpreted`.
    pub evaluation: &'static str,
    /// With `--evaluation jit`: how long compiling the model's tapes took, ms (absent
    /// when they came from this process's cache, and for the other evaluations).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub jit_compile_ms: Option<f64>,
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

/// Times model `m`'s kernel and solve (the `bench` command). The kernel is
/// [`GraspModel::evaluate`] with both Jacobians at the states of
/// [`graspc::kernel_inputs`], the code path and inputs of the criterion benchmark's
/// "graspc fused kernel" row (`bench/benches/kernel.rs`).
pub fn bench<M: GraspModel>(m: &M, ev: Evaluation) -> Result<BenchOutput, Error>
where
    DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
{
    let dims = m.dims();
    let inputs = kernel_inputs::kernel_inputs(m)?;
    let mut out = kernel_inputs::kernel_outputs(m);
    let mut per_call = Vec::with_capacity(KERNEL_BATCHES);
    let mut at = 0;
    for _ in 0..KERNEL_BATCHES {
        let t = Instant::now();
        for _ in 0..KERNEL_CALLS_PER_BATCH {
            at = (at + 1) % kernel_inputs::N_POINTS;
            kernel_inputs::evaluate_at(m, &inputs, at, &mut out);
        }
        per_call.push(t.elapsed().as_nanos() as f64 / KERNEL_CALLS_PER_BATCH as f64);
    }
    let (e, jd, _) = &out;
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
        let (pd, _) = &inputs.states[k % kernel_inputs::N_POINTS];
        let mut point = Point::new(inputs.chart, pd.clone(), inputs.equilibrium.phi_i.clone());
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
        evaluation: ev.name(),
        jit_compile_ms: None,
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

/// The implementation `graspc bench --evaluation` times.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Choice {
    /// The code compiled into this binary.
    Compiled,
    /// The model's files compiled to machine code now.
    Jit,
    /// The model's files on the interpreter's tapes.
    Interpreted,
}

/// The `bench` command: model `arg` through `choice` (`None`: what every command runs).
pub fn bench_with(arg: &str, choice: Option<Choice>) -> Result<BenchOutput, Error> {
    let usage = |message: String| Error::Usage {
        option: "evaluation".into(),
        message,
    };
    let spec = graspc::api::ModelSpec::resolve(arg)?;
    match choice {
        None => crate::models::with_model(arg, BenchJob)?,
        Some(Choice::Compiled) => {
            if !spec.compiled_is_current()? {
                return Err(usage(format!(
                    "`{arg}` is not compiled into this binary, or its files changed since it was"
                )));
            }
            crate::models::with_model(arg, BenchJob)?
        }
        Some(c) => {
            let Some(dir) = spec.files() else {
                return Err(usage(format!("`{arg}`: no model files found to load")));
            };
            let m = graspc::InterpretedModel::load(&dir)?;
            if c == Choice::Interpreted {
                return bench(&m, m.evaluation());
            }
            #[cfg(feature = "jit")]
            {
                let (k, cached) = graspc::jit::GraspKernels::for_model(m.interpreted())
                    .map_err(|e| usage(format!("`{arg}`: {e}")))?;
                let ms = (!cached).then(|| k.compile_time().as_secs_f64() * 1e3);
                let m = m.with_kernels(k);
                let mut out = bench(&m, m.evaluation())?;
                out.jit_compile_ms = ms;
                Ok(out)
            }
            #[cfg(not(feature = "jit"))]
            Err(usage("this build has no JIT (the `jit` feature)".into()))
        }
    }
}

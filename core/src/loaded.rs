//! A model resolved once and kept: the compiled-in code when it is current, the
//! interpreter's tapes otherwise. For programs that ask many questions of one model
//! (the Python bindings, sweeps) without resolving it — and, for a model directory,
//! regenerating it to compare with the compiled code — every time.

use graspc_codegen::{Interpreted, LoadOptions};

use crate::api::{Evaluation, Job, ModelSpec};
use crate::errors::Error;

/// A resolved model (`Send + Sync`: share it between threads; every run gets its own
/// evaluator).
#[derive(Debug, Clone)]
pub struct LoadedModel {
    name: String,
    interpreted: Option<Interpreted>,
    /// The interpreted model's tapes compiled to machine code (`jit` feature).
    #[cfg(feature = "jit")]
    kernels: Option<std::sync::Arc<graspc_jit::GraspKernels>>,
    /// `[operating] sigma` unless loaded `from_unloaded` (reached by continuation at
    /// every [`LoadedModel::run`]).
    operating: Option<Vec<f64>>,
}

impl LoadedModel {
    /// Resolve `arg` as the CLI does: a `models/<name>` directory (compiled code when it
    /// is current, else the interpreter) or the name of a compiled-in model.
    pub fn load(arg: &str) -> Result<Self, Error> {
        Self::load_locked(arg, &[])
    }

    /// [`LoadedModel::load`] with the joints `lock` locked in addition to those the model
    /// file locks (see [`crate::api::with_model_locked`]: with joints to add, the model's
    /// files run in the interpreter).
    pub fn load_locked(arg: &str, lock: &[String]) -> Result<Self, Error> {
        Self::load_with(arg, &LoadOptions::new().with_lock(lock))
    }

    /// [`LoadedModel::load`] with the load options `opts` (see
    /// [`crate::api::with_model_options`]): with anything but the defaults the model's
    /// files are read with them, and run in the interpreter unless the compiled-in code
    /// answers the same.
    pub fn load_with(arg: &str, opts: &LoadOptions) -> Result<Self, Error> {
        let spec = ModelSpec::resolve(arg)?;
        let started = |sys: &graspc_codegen::GraspSystem| {
            (!opts.from_unloaded)
                .then(|| sys.model.operating_sigma.clone())
                .flatten()
        };
        if !opts.clone().with_from_unloaded(false).is_default() {
            let dir = crate::api::files_for_options(&spec, opts)?;
            if !crate::api::compiled_answers(&spec, &dir, opts)? {
                let sys = graspc_codegen::build_system_with(&dir, opts)?;
                return Ok(Self::interpreted(spec.name, started(&sys), sys));
            }
        }
        if spec.compiled_is_current()? {
            // the compiled code keeps the unloaded start; the operating state is the files'
            let operating = match (opts.from_unloaded, spec.files()) {
                (false, Some(dir)) => graspc_codegen::model::load(&dir)?.operating_sigma,
                _ => None,
            };
            return Ok(LoadedModel {
                name: spec.name,
                interpreted: None,
                #[cfg(feature = "jit")]
                kernels: None,
                operating,
            });
        }
        let Some(dir) = spec.dir else {
            return Err(Error::unknown_model(spec.name));
        };
        let sys = graspc_codegen::build_system(&dir)?;
        Ok(Self::interpreted(spec.name, started(&sys), sys))
    }

    /// A model that runs from its tapes: compiled to machine code with the `jit` feature
    /// (the interpreter where the compiler fails).
    fn interpreted(
        name: String,
        operating: Option<Vec<f64>>,
        sys: graspc_codegen::GraspSystem,
    ) -> Self {
        let interp = Interpreted::new(sys);
        LoadedModel {
            name,
            operating,
            #[cfg(feature = "jit")]
            kernels: graspc_jit::GraspKernels::for_model(&interp)
                .ok()
                .map(|(k, _)| k),
            interpreted: Some(interp),
        }
    }

    fn model(&self, interp: &Interpreted) -> crate::InterpretedModel {
        let m = crate::InterpretedModel::from_interpreted(interp.clone());
        #[cfg(feature = "jit")]
        if let Some(k) = &self.kernels {
            return m.with_kernels(std::sync::Arc::clone(k));
        }
        m
    }

    /// The model's name.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Which implementation runs.
    pub fn evaluation(&self) -> Evaluation {
        if self.interpreted.is_some() {
            #[cfg(feature = "jit")]
            if self.kernels.is_some() {
                return Evaluation::Jit;
            }
            Evaluation::Interpreted
        } else {
            Evaluation::Compiled
        }
    }

    /// The model's dimensions.
    pub fn dims(&self) -> Result<graspc_runtime::Dims, Error> {
        self.run(Initial).map(|(d, _)| d)
    }

    /// The model's initial independent variables φ_i = [w, k_q, σ] (eq. 17).
    pub fn initial_phi_i(&self) -> Result<Vec<f64>, Error> {
        self.run(Initial)?.1
    }

    /// Run `job` on the model.
    pub fn run<J: Job>(&self, job: J) -> Result<J::Output, Error> {
        match &self.interpreted {
            Some(interp) => {
                let m = self.model(interp);
                crate::operating::run_at(&m, self.operating.as_deref(), m.evaluation(), job)
            }
            None => {
                let name = self.name.as_str();
                let op = self.operating.as_deref();
                let out: Option<Result<J::Output, Error>> = with_compiled_model!(name, |m| {
                    crate::operating::run_at(&m, op, Evaluation::Compiled, job)
                });
                out.unwrap_or_else(|| Err(Error::unknown_model(self.name.clone())))
            }
        }
    }
}

struct Initial;
impl Job for Initial {
    type Output = (graspc_runtime::Dims, Result<Vec<f64>, Error>);
    fn run<M: graspc_runtime::GraspModel>(self, m: &M, _: Evaluation) -> Self::Output
    where
        nalgebra::DefaultAllocator: graspc_runtime::ModelAllocator<M::D, M::I, M::U>,
    {
        (
            m.dims(),
            crate::api::initial_phi_i(m, &crate::api::Inputs::default()),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn assert_send_sync<T: Send + Sync>() {}

    #[test]
    fn shareable_between_threads() {
        assert_send_sync::<LoadedModel>();
    }
}

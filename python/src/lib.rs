//! The native part of the `graspc` Python package: a loaded model and its questions,
//! answered with the library's output structs converted to Python objects by their
//! `serde` form (`pythonize`: the same keys as the CLI's `--json`, no JSON text in
//! between); the Python layer (`graspc/__init__.py`) turns vectors and matrices into
//! numpy arrays.
#![deny(missing_docs)]

use graspc::api::{ComplianceJob, EvalJob};
use graspc::api::{Inputs, Job};
use graspc::errors::Error;
use graspc::loaded::LoadedModel;
use graspc::regulation::{
    ConfigSpec, RegulateRequest, TargetSpec, TaskSpec, parse_metric, parse_vary,
};
use graspc::runtime::{Dims, GraspModel, ModelAllocator, Part, Side};
use graspc::target::{TargetBlock, Weights};
use nalgebra::{DMatrix, DefaultAllocator};
use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use pythonize::{depythonize, pythonize};

create_exception!(
    _graspc,
    GraspcError,
    PyException,
    "An error of graspc: `kind` names it as the CLI does, `message` is the CLI's sentence, `exit_status` the CLI's exit status (`exit_code`: the same, its former name)."
);

/// The error's kind, as in the CLI's JSON error object ([`Error::kind`]).
fn kind(e: &Error) -> &'static str {
    e.kind()
}

fn to_py(py: Python<'_>, e: Error) -> PyErr {
    let message = e.to_string();
    let err = GraspcError::new_err(message.clone());
    let v = err.value(py);
    let best = match &e {
        Error::NoEquilibrium { best: Some(b), .. } => pythonize(py, b).ok(),
        _ => None,
    };
    let _ = v.setattr("kind", kind(&e));
    let _ = v.setattr("message", message);
    let _ = v.setattr("exit_status", graspc::schema::exit_status(&e));
    let _ = v.setattr("exit_code", graspc::schema::exit_status(&e));
    let _ = v.setattr("best_state", best);
    err
}

/// A result as Python objects (dicts, lists, floats) by its `serde` form.
fn to_object<T: serde::Serialize>(py: Python<'_>, v: &T) -> PyResult<Py<PyAny>> {
    pythonize(py, v)
        .map(Bound::unbind)
        .map_err(|e| to_py(py, usage("result", e.to_string())))
}

/// An argument given as Python objects (a dict, say) as a JSON value.
fn to_value(py: Python<'_>, what: &str, v: &Bound<'_, PyAny>) -> PyResult<serde_json::Value> {
    depythonize(v).map_err(|e| to_py(py, usage(what, e.to_string())))
}

fn usage(option: &str, message: String) -> Error {
    Error::Usage {
        option: option.into(),
        message,
    }
}

/// Dimensions of a model.
struct DimsJob;
impl Job for DimsJob {
    type Output = (usize, usize, usize, usize);
    fn run<M: GraspModel>(self, m: &M, _: graspc::api::Evaluation) -> Self::Output
    where
        DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        let d = m.dims();
        (d.n_u, d.n_c, d.n_q, d.n_s)
    }
}

/// One part of φ as the Python layer reads it: (key, side, offset in its side, length,
/// unit), from the runtime's layout ([`Part`]; docs/design.md, "Variables and units").
type PartRow = (&'static str, &'static str, usize, usize, &'static str);

/// The model's φ layout, part by part in φ's order.
fn layout_rows(d: &Dims) -> Vec<PartRow> {
    Part::ALL
        .into_iter()
        .map(|p| {
            let side = match p.side() {
                Side::Dependent => "dependent",
                Side::Independent => "independent",
            };
            (p.key(), side, p.offset(d), p.len(d), p.unit())
        })
        .collect()
}

struct LayoutJob;
impl Job for LayoutJob {
    type Output = Vec<PartRow>;
    fn run<M: GraspModel>(self, m: &M, _: graspc::api::Evaluation) -> Self::Output
    where
        DefaultAllocator: ModelAllocator<M::D, M::I, M::U>,
    {
        layout_rows(&m.dims())
    }
}

/// A grasp model, resolved once (compiled code when current, the interpreter otherwise).
#[pyclass(frozen, module = "graspc._graspc")]
struct Model {
    inner: LoadedModel,
    /// What `load` was given (the model directory or name), for `fk`.
    arg: String,
    /// Whether `load` accepted a unit mismatch (`allow_units`), for the reads of `fk`.
    allow_units: bool,
}

#[pymethods]
impl Model {
    /// Load a `models/<name>` directory or a compiled-in model by name, with the joints
    /// `lock` locked (infinite stiffness, q equal to its reference; the CLI's `--lock`)
    /// in addition to those the model file locks: a compiled-in model then runs in the
    /// interpreter on its files unless it already locks them. `allow_units` accepts a
    /// hand, contact offsets and object that differ in size by more than a factor of 100
    /// (the CLI's `--allow-units`; refused by default as the signature of a unit mistake).
    /// `from_unloaded` starts every question at σ = 0 even where the model declares an
    /// `[operating] sigma` (the CLI's `--from-unloaded`).
    #[staticmethod]
    #[pyo3(signature = (arg, lock=None, allow_units=false, from_unloaded=false))]
    fn load(
        py: Python<'_>,
        arg: &str,
        lock: Option<Vec<String>>,
        allow_units: bool,
        from_unloaded: bool,
    ) -> PyResult<Self> {
        let arg = arg.to_string();
        let opts = graspc::codegen::LoadOptions::new()
            .with_lock(&lock.unwrap_or_default())
            .with_allow_units(allow_units)
            .with_from_unloaded(from_unloaded);
        py.detach(|| LoadedModel::load_with(&arg, &opts))
            .map(|inner| Model {
                inner,
                arg: arg.clone(),
                allow_units,
            })
            .map_err(|e| to_py(py, e))
    }

    /// The model's name.
    #[getter]
    fn name(&self) -> String {
        self.inner.name().to_string()
    }

    /// `compiled`, `jit` (the model's files compiled to machine code at load time) or
    /// `interpreted`.
    #[getter]
    fn evaluation(&self) -> &'static str {
        self.inner.evaluation().name()
    }

    /// (n_u, n_c, n_q, n_s): object coordinates, contact force components, joints,
    /// synergies.
    fn dims(&self, py: Python<'_>) -> PyResult<(usize, usize, usize, usize)> {
        self.inner.run(DimsJob).map_err(|e| to_py(py, e))
    }

    /// φ's parts in order, each (key, "dependent" or "independent", offset in φ_d or
    /// φ_i, length, unit): the keys of a state's fields.
    fn layout(&self, py: Python<'_>) -> PyResult<Vec<PartRow>> {
        self.inner.run(LayoutJob).map_err(|e| to_py(py, e))
    }

    /// `compliance --json` as a dict.
    #[pyo3(signature = (kq=None, sigma=None, w=None))]
    fn compliance(
        &self,
        py: Python<'_>,
        kq: Option<Vec<f64>>,
        sigma: Option<Vec<f64>>,
        w: Option<Vec<f64>>,
    ) -> PyResult<Py<PyAny>> {
        let out = py
            .detach(|| {
                let (out, _) = self.inner.run(ComplianceJob(Inputs { kq, sigma, w }))??;
                Ok::<_, Error>(out)
            })
            .map_err(|e| to_py(py, e))?;
        to_object(py, &out)
    }

    /// `preload --json` as a dict: the synergy references (and with `vary="kq,sigma"` the
    /// joint stiffness) that hold the object best at the total grip force `grip` (N;
    /// default as the CLI's), under the wrench `w` or every wrench of `wrenches` (lists
    /// of n_u numbers), from the start `kq`, `sigma`. The URDF's joint and effort limits
    /// are read from the model's files (none for a compiled-in model without them).
    #[pyo3(signature = (vary="sigma", grip=None, w=None, wrenches=None, kq=None, sigma=None, max_iter=100))]
    #[allow(clippy::too_many_arguments)]
    fn preload(
        &self,
        py: Python<'_>,
        vary: &str,
        grip: Option<f64>,
        w: Option<Vec<f64>>,
        wrenches: Option<Vec<Vec<f64>>>,
        kq: Option<Vec<f64>>,
        sigma: Option<Vec<f64>>,
        max_iter: usize,
    ) -> PyResult<Py<PyAny>> {
        use graspc::preload::{PreloadJob, PreloadOptions, Wrench};
        let vary = parse_vary(vary).map_err(|e| to_py(py, e))?;
        if w.is_some() && wrenches.is_some() {
            return Err(to_py(
                py,
                usage("wrenches", "give w or wrenches, not both".into()),
            ));
        }
        if max_iter == 0 || max_iter > 10_000 {
            return Err(to_py(
                py,
                usage("max_iter", format!("{max_iter} is outside 1..=10000")),
            ));
        }
        let wrenches: Vec<Wrench> = match (w, wrenches) {
            (Some(w), _) => vec![Wrench {
                name: "w".into(),
                w,
            }],
            (None, Some(set)) => set
                .into_iter()
                .enumerate()
                .map(|(k, w)| Wrench {
                    name: format!("wrench_{}", k + 1),
                    w,
                })
                .collect(),
            (None, None) => Vec::new(),
        };
        let opts = graspc::codegen::LoadOptions::new().with_allow_units(self.allow_units);
        let limits = graspc::fk::load_model_with(&self.arg, &opts)
            .map(|m| graspc::preload::limits_of(&m))
            .unwrap_or_default();
        let job = PreloadJob(PreloadOptions {
            vary,
            grip,
            wrenches,
            start: Inputs { kq, sigma, w: None },
            max_iter,
            limits,
        });
        let out = py
            .detach(|| self.inner.run(job)?)
            .map_err(|e| to_py(py, e))?;
        to_object(py, &out)
    }

    /// `regulate --json` as a dict; `target` is the n_u × n_u matrix, `None` at a free
    /// entry; `target_block` as `--target-block`, `target_stiffness` as
    /// `--target-stiffness`; `weights` is `"scaled"`, `"identity"`
    /// or an n_u × n_u matrix of per-entry weights (as `--weights-file` holds them);
    /// `metric` as `--metric`; `task` (a list of terms) as `--task`, with `target` then
    /// optional (`None`: the task alone).
    #[pyo3(signature = (target, vary, tol=None, max_iter=None, kq_start=None, sigma_start=None, weights=None, contact_constraints=None, config_target=None, force=false, target_block="full", target_stiffness=false, metric="frobenius", task=None))]
    #[allow(clippy::too_many_arguments)]
    fn regulate(
        &self,
        py: Python<'_>,
        target: Option<Vec<Vec<Option<f64>>>>,
        vary: &str,
        tol: Option<f64>,
        max_iter: Option<usize>,
        kq_start: Option<Vec<f64>>,
        sigma_start: Option<Vec<f64>>,
        weights: Option<Bound<'_, PyAny>>,
        contact_constraints: Option<bool>,
        config_target: Option<Bound<'_, PyAny>>,
        force: bool,
        target_block: &str,
        target_stiffness: bool,
        metric: &str,
        task: Option<Bound<'_, PyAny>>,
    ) -> PyResult<Py<PyAny>> {
        let vary = parse_vary(vary).map_err(|e| to_py(py, e))?;
        let metric = parse_metric(metric).map_err(|e| to_py(py, e))?;
        let block = TargetBlock::parse(target_block).map_err(|e| to_py(py, e))?;
        let weights = match weights {
            None => Weights::Scaled,
            Some(w) => match w.extract::<String>() {
                Ok(name) => Weights::parse(&name).map_err(|e| to_py(py, e))?,
                Err(_) => {
                    let rows: Vec<Vec<f64>> = w.extract()?;
                    let n = rows.len();
                    if rows.iter().any(|r| r.len() != n) {
                        return Err(to_py(
                            py,
                            Error::Usage {
                                option: "weights".into(),
                                message: "the weights must be a square matrix".into(),
                            },
                        ));
                    }
                    let w = DMatrix::from_fn(n, n, |r, c| rows[r][c]);
                    // n_u × n_u per entry, or a full W_c over the unique entries
                    let n_u = self.inner.run(DimsJob).map_err(|e| to_py(py, e))?.0;
                    let w = if n == n_u && n_u > 1 {
                        Weights::Entries(w)
                    } else {
                        Weights::Full(w)
                    };
                    w.checked().map_err(|message| {
                        to_py(
                            py,
                            Error::Usage {
                                option: "weights".into(),
                                message,
                            },
                        )
                    })?
                }
            },
        };
        let config = match config_target {
            None => None,
            Some(c) => Some(ConfigSpec::Value(to_value(py, "config_target", &c)?)),
        };
        let spec = match target {
            None => TargetSpec::Free,
            Some(target) => {
                let n = target.len();
                if target.iter().any(|r| r.len() != n) {
                    return Err(to_py(
                        py,
                        Error::Usage {
                            option: "target".into(),
                            message: "the target must be a square matrix".into(),
                        },
                    ));
                }
                let entries = DMatrix::from_fn(n, n, |r, c| target[r][c]);
                if entries.iter().all(Option::is_some) {
                    TargetSpec::Matrix(entries.map(|x| x.unwrap_or_default()))
                } else {
                    TargetSpec::Entries(entries)
                }
            }
        };
        let mut req = RegulateRequest::new(spec, vary);
        req.tol = tol;
        req.max_iter = max_iter;
        req.start = Inputs {
            kq: kq_start,
            sigma: sigma_start,
            w: None,
        };
        req.config = config;
        req.force = force;
        req.weights = weights;
        req.block = block;
        req.stiffness = target_stiffness;
        req.constraints = contact_constraints;
        req.metric = metric;
        req.task = match task {
            None => None,
            Some(t) => Some(TaskSpec::Value(to_value(py, "task", &t)?)),
        };
        let out = py
            .detach(|| self.inner.run(req)?)
            .map_err(|e| to_py(py, e))?;
        to_object(py, &out)
    }

    /// `graspc sweep` on cases given as dicts: one answer (a dict) per case, in order (a
    /// failed case's carries `error`). Error messages number the cases as lines from
    /// `first_line`. Ctrl-C (any pending Python signal whose handler raises) is
    /// checked after every chunk of answers and at least every 50 ms: the workers stop
    /// between their cases and the exception is raised.
    #[pyo3(signature = (cases, jobs=None, continuation=true, first_line=1))]
    fn sweep(
        &self,
        py: Python<'_>,
        cases: Vec<Bound<'_, PyAny>>,
        jobs: Option<usize>,
        continuation: bool,
        first_line: usize,
    ) -> PyResult<Vec<Py<PyAny>>> {
        let values = cases
            .iter()
            .map(|c| to_value(py, "cases", c))
            .collect::<PyResult<Vec<_>>>()?;
        let mut sink = PySweepSink {
            out: Vec::with_capacity(values.len()),
            raised: None,
        };
        let source =
            graspc::sweep::ValueCases::new(values, std::path::Path::new("cases"), first_line);
        let r = py.detach(|| {
            graspc::sweep::run_stream(
                &self.inner,
                source,
                jobs.unwrap_or(0),
                continuation,
                &mut sink,
            )
        });
        if let Some(e) = sink.raised {
            return Err(e);
        }
        r.map_err(|e| to_py(py, e))?;
        sink.out.iter().map(|v| to_object(py, v)).collect()
    }

    /// `analyze --json` as a dict: at the equilibrium solved for `kq`, `sigma`, `w`, or
    /// at `state` (a dict read by the rules of `eval`), with the options of
    /// `graspc::analysis::AnalyzeOptions::new`.
    #[pyo3(signature = (state=None, kq=None, sigma=None, w=None, vary="kq,sigma", cone_edges=8, rank_tol=1e-9, linf_max_points=1000))]
    #[allow(clippy::too_many_arguments)]
    fn analyze(
        &self,
        py: Python<'_>,
        state: Option<Bound<'_, PyAny>>,
        kq: Option<Vec<f64>>,
        sigma: Option<Vec<f64>>,
        w: Option<Vec<f64>>,
        vary: &str,
        cone_edges: usize,
        rank_tol: f64,
        linf_max_points: usize,
    ) -> PyResult<Py<PyAny>> {
        use graspc::analysis::{AnalyzeJob, AnalyzeOptions, Source};
        let opts = AnalyzeOptions::new(vary, cone_edges, rank_tol, linf_max_points)
            .map_err(|e| to_py(py, e))?;
        let source = match state {
            Some(s) => {
                if kq.is_some() || sigma.is_some() || w.is_some() {
                    return Err(to_py(
                        py,
                        usage(
                            "state",
                            "a given state excludes kq, sigma and w (they are the state's)".into(),
                        ),
                    ));
                }
                let label = std::path::PathBuf::from("state");
                let v = to_value(py, "state", &s)?;
                let st = graspc::api::state_from_value(v, &label).map_err(|e| to_py(py, e))?;
                Source::State(st, label)
            }
            None => Source::Solve(Inputs { kq, sigma, w }),
        };
        let out = py
            .detach(|| self.inner.run(AnalyzeJob(source, opts))?)
            .map_err(|e| to_py(py, e))?;
        to_object(py, &out)
    }

    /// `eval --json` at a state given as a dict (the fields of a state file, or a
    /// `compliance`/`regulate` answer with its `state`), as a dict: read by
    /// `graspc::api::state_from_value`, the rules of `eval --state`.
    fn eval(&self, py: Python<'_>, state: Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        let label = std::path::PathBuf::from("state");
        let v = to_value(py, "state", &state)?;
        let st = graspc::api::state_from_value(v, &label).map_err(|e| to_py(py, e))?;
        let out = py
            .detach(|| self.inner.run(EvalJob(st, label))?)
            .map_err(|e| to_py(py, e))?;
        to_object(py, &out)
    }

    /// `fk --json` at the start or at a state given as a dict (`u`, `q` and, for spatial
    /// models, optionally `rotation`), as a dict. Reads the model's files (a compiled-in
    /// name resolves to `models/<name>`).
    #[pyo3(signature = (state=None))]
    fn fk(&self, py: Python<'_>, state: Option<Bound<'_, PyAny>>) -> PyResult<Py<PyAny>> {
        let label = std::path::PathBuf::from("state");
        let st: Option<graspc::api::State> = match state {
            None => None,
            Some(s) => {
                let v = to_value(py, "state", &s)?;
                Some(graspc::api::state_from_value(v, &label).map_err(|e| to_py(py, e))?)
            }
        };
        let out = py.detach(|| {
            let m = graspc::fk::load_model_with(
                &self.arg,
                &graspc::codegen::LoadOptions::new().with_allow_units(self.allow_units),
            )?;
            let (u, chart, q) = match &st {
                None => {
                    let (u, chart) = graspc::fk::start(&m);
                    (u, chart, vec![0.0; m.n_q()])
                }
                Some(st) => {
                    if st.u.len() != m.n_u() || st.q.len() != m.n_q() {
                        return Err(Error::InputFile {
                            file: label.clone(),
                            message: format!("`u` needs {} values and `q` {}", m.n_u(), m.n_q()),
                        });
                    }
                    let (u, chart) = graspc::fk::state_pose(&m, st);
                    (u, chart, st.q.clone())
                }
            };
            Ok(graspc::fk::forward(&m, &q, &u, &chart))
        });
        to_object(py, &out.map_err(|e| to_py(py, e))?)
    }

    /// `export mjcf`: the MJCF text (MuJoCo) of the model at the start or at a state
    /// given as a dict (the fields of a state file), with `contacts` `springs` or
    /// `contacts` and `gravity` in {A}, m/s² (docs/mujoco.md). Reads the model's files.
    #[pyo3(signature = (state=None, contacts="springs", gravity=None))]
    fn export_mjcf(
        &self,
        py: Python<'_>,
        state: Option<Bound<'_, PyAny>>,
        contacts: &str,
        gravity: Option<Vec<f64>>,
    ) -> PyResult<String> {
        let label = std::path::PathBuf::from("state");
        let st: Option<graspc::api::State> = match state {
            None => None,
            Some(s) => {
                let v = to_value(py, "state", &s)?;
                Some(graspc::api::state_from_value(v, &label).map_err(|e| to_py(py, e))?)
            }
        };
        let out = py.detach(|| {
            let mut opts = graspc::mjcf::Options {
                contacts: graspc::mjcf::ContactMode::parse(contacts)?,
                ..Default::default()
            };
            if let Some(g) = gravity {
                opts.gravity = g.as_slice().try_into().map_err(|_| {
                    usage("gravity", format!("expected 3 values, found {}", g.len()))
                })?;
            }
            let m = graspc::fk::load_model_with(
                &self.arg,
                &graspc::codegen::LoadOptions::new().with_allow_units(self.allow_units),
            )?;
            let es = match &st {
                None => graspc::mjcf::ExportState::start(&m),
                Some(st) => graspc::mjcf::ExportState::of_state(&m, st, &label)?,
            };
            graspc::mjcf::export(&m, &es, &opts)
        });
        out.map_err(|e| to_py(py, e))
    }

    /// `graspc view`: the self-contained interactive 3D page (HTML text) of the solved
    /// start at `kq`, `sigma`, `w`, of a `state` (a dict, evaluated, not solved) or of a
    /// `history` (a list of states or answers, or a `regulate` answer: its iterations,
    /// re-solved), the URDF's meshes resolved in `package_path` too; with the visuals
    /// not drawn (missing meshes, …), one sentence each. Reads the model's files.
    #[pyo3(signature = (state=None, history=None, kq=None, sigma=None, w=None, package_path=None))]
    #[allow(clippy::too_many_arguments)]
    fn view(
        &self,
        py: Python<'_>,
        state: Option<Bound<'_, PyAny>>,
        history: Option<Bound<'_, PyAny>>,
        kq: Option<Vec<f64>>,
        sigma: Option<Vec<f64>>,
        w: Option<Vec<f64>>,
        package_path: Option<Vec<std::path::PathBuf>>,
    ) -> PyResult<(String, Vec<String>)> {
        use graspc::scene::{FrameInput, HistoryEntry};
        let label = std::path::PathBuf::from("state");
        let st = match state {
            None => None,
            Some(s) => {
                let v = to_value(py, "state", &s)?;
                Some(graspc::api::state_from_value(v, &label).map_err(|e| to_py(py, e))?)
            }
        };
        let hist = match history {
            None => None,
            Some(h) => Some(to_value(py, "history", &h)?.to_string()),
        };
        let out = py.detach(|| -> Result<(String, Vec<String>), Error> {
            let m = graspc::fk::load_model_with(
                &self.arg,
                &graspc::codegen::LoadOptions::new().with_allow_units(self.allow_units),
            )?;
            let roots = graspc::geometry::PackageRoots::new(
                &m.urdf_file,
                package_path.as_deref().unwrap_or(&[]),
            );
            let visuals = graspc::visuals::read_in(&m, &roots)?;
            let solve = |inputs: Inputs, label: String| -> Result<FrameInput, Error> {
                let (o, _) = self.inner.run(ComplianceJob(inputs))??;
                Ok(FrameInput {
                    label,
                    state: o.state,
                    physics: o.physics,
                    compliance: o.compliance,
                })
            };
            let eval = |st: graspc::api::State, label: String| -> Result<FrameInput, Error> {
                let o = self
                    .inner
                    .run(EvalJob(st.clone(), std::path::PathBuf::from("state")))??;
                Ok(FrameInput {
                    label,
                    state: st,
                    physics: o.physics,
                    compliance: o.compliance,
                })
            };
            let mut warnings = visuals.warnings.clone();
            let (frames, what) = match (st, hist) {
                (Some(st), _) => (vec![eval(st, "state".into())?], "state".to_string()),
                (None, Some(text)) => {
                    let (entries, w) =
                        graspc::scene::read_history(&text, std::path::Path::new("history"))?;
                    warnings.extend(w);
                    let frames = entries
                        .into_iter()
                        .map(|e| match e {
                            HistoryEntry::State { label, state } => eval(state, label),
                            HistoryEntry::Solve { label, inputs } => solve(inputs, label),
                        })
                        .collect::<Result<Vec<_>, Error>>()?;
                    (frames, "history".to_string())
                }
                (None, None) => (
                    vec![solve(Inputs { kq, sigma, w }, "equilibrium".into())?],
                    "equilibrium".to_string(),
                ),
            };
            let scene =
                graspc::scene::build(&m, &visuals, &frames, &format!("{}: {what}", m.name))?;
            Ok((graspc::view::html(&scene), warnings))
        });
        out.map_err(|e| to_py(py, e))
    }
}

/// A sweep's answers, with a look for Python signals between chunks.
struct PySweepSink {
    out: Vec<serde_json::Value>,
    /// The exception a signal handler raised (KeyboardInterrupt for Ctrl-C).
    raised: Option<PyErr>,
}

impl graspc::sweep::SweepSink for PySweepSink {
    fn case(&mut self, r: graspc::sweep::CaseResult) -> Result<std::ops::ControlFlow<()>, Error> {
        self.out.push(r.json);
        Ok(std::ops::ControlFlow::Continue(()))
    }

    fn between_chunks(&mut self) -> Result<std::ops::ControlFlow<()>, Error> {
        // signal handlers run on the main thread, with the GIL: take it for a moment
        match Python::attach(|py| py.check_signals()) {
            Ok(()) => Ok(std::ops::ControlFlow::Continue(())),
            Err(e) => {
                self.raised = Some(e);
                Ok(std::ops::ControlFlow::Break(()))
            }
        }
    }
}

/// The keys of a state's parts in φ's order (u, f, tau, q, eta, w, kq, sigma), from the
/// runtime's layout ([`Part::key`]), for any model.
#[pyfunction]
fn state_keys() -> Vec<&'static str> {
    Part::ALL.iter().map(|p| p.key()).collect()
}

/// The native module `graspc._graspc`.
#[pymodule]
fn _graspc(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Model>()?;
    m.add_function(wrap_pyfunction!(state_keys, m)?)?;
    m.add("GraspcError", m.py().get_type::<GraspcError>())?;
    Ok(())
}

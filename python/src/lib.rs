//! The native part of the `graspc` Python package: a loaded model and its questions,
//! answered with the library's output structs serialized to JSON (the same keys as the
//! CLI's `--json`); the Python layer (`graspc/__init__.py`) turns vectors and matrices
//! into numpy arrays.
#![deny(missing_docs)]

use graspc::api::{ComplianceJob, EvalJob};
use graspc::api::{Inputs, Job};
use graspc::errors::Error;
use graspc::loaded::LoadedModel;
use graspc::regulation::{ConfigSpec, RegulateRequest, TargetSpec, parse_vary};
use graspc::runtime::{Dims, GraspModel, ModelAllocator, Part, Side};
use nalgebra::{DMatrix, DefaultAllocator};
use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;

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
        Error::NoEquilibrium { best: Some(b), .. } => serde_json::to_string(b).ok(),
        _ => None,
    };
    let _ = v.setattr("kind", kind(&e));
    let _ = v.setattr("message", message);
    let _ = v.setattr("exit_status", e.exit_code());
    let _ = v.setattr("exit_code", e.exit_code());
    let _ = v.setattr("best_state_json", best);
    err
}

fn json<T: serde::Serialize>(v: &T) -> Result<String, Error> {
    serde_json::to_string(v).map_err(|e| Error::Usage {
        option: "json".into(),
        message: e.to_string(),
    })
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
}

#[pymethods]
impl Model {
    /// Load a `models/<name>` directory or a compiled-in model by name.
    #[staticmethod]
    fn load(py: Python<'_>, arg: &str) -> PyResult<Self> {
        let arg = arg.to_string();
        py.detach(|| LoadedModel::load(&arg))
            .map(|inner| Model {
                inner,
                arg: arg.clone(),
            })
            .map_err(|e| to_py(py, e))
    }

    /// The model's name.
    #[getter]
    fn name(&self) -> String {
        self.inner.name().to_string()
    }

    /// `compiled` or `interpreted`.
    #[getter]
    fn evaluation(&self) -> &'static str {
        match self.inner.evaluation() {
            graspc::api::Evaluation::Compiled => "compiled",
            _ => "interpreted",
        }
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

    /// `compliance --json` as a JSON string.
    #[pyo3(signature = (kq=None, sigma=None, w=None))]
    fn compliance_json(
        &self,
        py: Python<'_>,
        kq: Option<Vec<f64>>,
        sigma: Option<Vec<f64>>,
        w: Option<Vec<f64>>,
    ) -> PyResult<String> {
        py.detach(|| {
            let (out, _) = self.inner.run(ComplianceJob(Inputs { kq, sigma, w }))??;
            json(&out)
        })
        .map_err(|e| to_py(py, e))
    }

    /// `regulate --json` as a JSON string; `target` is the full n_u × n_u matrix.
    #[pyo3(signature = (target, vary, tol=None, max_iter=None, kq_start=None, sigma_start=None, weights="scaled", contact_constraints=None, config_target=None, force=false))]
    #[allow(clippy::too_many_arguments)]
    fn regulate_json(
        &self,
        py: Python<'_>,
        target: Vec<Vec<f64>>,
        vary: &str,
        tol: Option<f64>,
        max_iter: Option<usize>,
        kq_start: Option<Vec<f64>>,
        sigma_start: Option<Vec<f64>>,
        weights: &str,
        contact_constraints: Option<bool>,
        config_target: Option<String>,
        force: bool,
    ) -> PyResult<String> {
        let vary = parse_vary(vary).map_err(|e| to_py(py, e))?;
        let identity_weights = match weights {
            "scaled" => false,
            "identity" => true,
            other => {
                return Err(to_py(
                    py,
                    Error::Usage {
                        option: "weights".into(),
                        message: format!("`{other}` is not one of scaled, identity"),
                    },
                ));
            }
        };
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
        let config = match config_target {
            None => None,
            Some(s) => Some(ConfigSpec::Value(serde_json::from_str(&s).map_err(
                |e| {
                    to_py(
                        py,
                        Error::Usage {
                            option: "config_target".into(),
                            message: e.to_string(),
                        },
                    )
                },
            )?)),
        };
        let mut req = RegulateRequest::new(
            TargetSpec::Matrix(DMatrix::from_fn(n, n, |r, c| target[r][c])),
            vary,
        );
        req.tol = tol;
        req.max_iter = max_iter;
        req.start = Inputs {
            kq: kq_start,
            sigma: sigma_start,
            w: None,
        };
        req.config = config;
        req.force = force;
        req.identity_weights = identity_weights;
        req.constraints = contact_constraints;
        py.detach(|| json(&self.inner.run(req)??))
            .map_err(|e| to_py(py, e))
    }

    /// `graspc sweep` on JSON-object cases (one string each): one JSON line per case, in
    /// order (a failed case's line carries `error`). Error messages number the lines
    /// from `first_line`. Ctrl-C (any pending Python signal whose handler raises) is
    /// checked after every chunk of answers and at least every 50 ms: the workers stop
    /// between their cases and the exception is raised.
    #[pyo3(signature = (cases, jobs=None, continuation=true, first_line=1))]
    fn sweep_json(
        &self,
        py: Python<'_>,
        cases: Vec<String>,
        jobs: Option<usize>,
        continuation: bool,
        first_line: usize,
    ) -> PyResult<Vec<String>> {
        let mut sink = PySweepSink {
            out: Vec::with_capacity(cases.len()),
            raised: None,
        };
        let source =
            graspc::sweep::StringCases::new(cases, std::path::Path::new("cases"), first_line);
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
        Ok(sink.out)
    }

    /// `eval --json` at a state given as a JSON object (the fields of a state file, or a
    /// `compliance`/`regulate` answer with its `state`), as a JSON string: read by
    /// `graspc::api::parse_state`, the parser of `eval --state`.
    fn eval_json(&self, py: Python<'_>, state: &str) -> PyResult<String> {
        let label = std::path::PathBuf::from("state");
        let st = graspc::api::parse_state(state, &label).map_err(|e| to_py(py, e))?;
        py.detach(|| json(&self.inner.run(EvalJob(st, label))??))
            .map_err(|e| to_py(py, e))
    }

    /// `fk --json` at the start or at a state given as a JSON object (`u`, `q` and, for
    /// spatial models, optionally `rotation`), as a JSON string. Reads the model's files
    /// (a compiled-in name resolves to `models/<name>`).
    #[pyo3(signature = (state=None))]
    fn fk_json(&self, py: Python<'_>, state: Option<&str>) -> PyResult<String> {
        let label = std::path::PathBuf::from("state");
        let st: Option<graspc::api::State> = match state {
            None => None,
            Some(s) => Some(serde_json::from_str(s).map_err(|e| {
                to_py(
                    py,
                    Error::InputFile {
                        file: label.clone(),
                        message: format!("not a state: {e}"),
                    },
                )
            })?),
        };
        py.detach(|| {
            let m = graspc::fk::load_model(&self.arg)?;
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
            json(&graspc::fk::forward(&m, &q, &u, &chart))
        })
        .map_err(|e| to_py(py, e))
    }
}

/// A sweep's answers as JSON lines, with a look for Python signals between chunks.
struct PySweepSink {
    out: Vec<String>,
    /// The exception a signal handler raised (KeyboardInterrupt for Ctrl-C).
    raised: Option<PyErr>,
}

impl graspc::sweep::SweepSink for PySweepSink {
    fn case(&mut self, r: graspc::sweep::CaseResult) -> Result<std::ops::ControlFlow<()>, Error> {
        self.out.push(json(&r.json)?);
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

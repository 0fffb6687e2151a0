//! The JSON schema the `graspc` command line prints and the Python package's dicts
//! carry, where it is not a `Serialize` derive of a result type: the error object and
//! the exit statuses it names (docs/cli.md, "Exit status and errors"). One definition,
//! used by the CLI, the sweep's JSON lines and the Python bindings.

use crate::errors::Error;

/// Exit status for bad usage, bad model files and bad input files.
pub const EXIT_INPUT: i32 = 2;
/// Exit status for numerical failure: no valid answer (singular grasp, no equilibrium,
/// a solver that did not converge).
pub const EXIT_NUMERICAL: i32 = 3;
/// Exit status of `regulate` when the target is not reachable: the answer is the best
/// reachable compliance (a local minimum, possibly on the bounds), not the target.
pub const EXIT_UNREACHED: i32 = 4;
/// Exit status under `--strict` when the answer is not a valid grasp (a contact pulls
/// or slips, or the equilibrium is unstable); the answer is printed all the same.
pub const EXIT_INVALID: i32 = 5;

/// The exit status of a command that failed with `e`: [`EXIT_NUMERICAL`] when there is
/// no valid answer for numerical reasons, [`EXIT_INPUT`] otherwise.
pub fn exit_status(e: &Error) -> i32 {
    match e {
        Error::Numerical(_)
        | Error::NoEquilibrium { .. }
        | Error::Singular { .. }
        | Error::NonFinite { .. }
        | Error::Placement { .. } => EXIT_NUMERICAL,
        _ => EXIT_INPUT,
    }
}

/// The JSON error object printed on stdout under `--json`: `{"error": {"kind",
/// "message", "exit_status"}}`, plus `converged`, `stop_reason` and `state` (the best
/// state reached) when the failure has one.
pub fn error_json(e: &Error) -> serde_json::Value {
    let mut v =
        serde_json::json!({ "error": error_object(e.kind(), &e.to_string(), exit_status(e)) });
    if let Error::NoEquilibrium {
        reason,
        best: Some(state),
        ..
    } = e
    {
        v["converged"] = false.into();
        v["stop_reason"] = reason.clone().into();
        v["state"] = serde_json::to_value(state).unwrap_or_default();
    }
    if let Error::Placement { stop_reason, .. } = e {
        v["stop_reason"] = (*stop_reason).into();
    }
    v
}

/// The `error` member of a JSON failure: `{"kind", "message", "exit_status"}`.
pub fn error_object(kind: &str, message: &str, exit_status: i32) -> serde_json::Value {
    serde_json::json!({ "kind": kind, "message": message, "exit_status": exit_status })
}

/// A matrix in the JSON schema: its rows, as nested arrays (`[[C11, C12, …], …]`).
/// `#[serde(serialize_with = "crate::schema::rows")]` on a `DMatrix<f64>` field.
pub fn rows<S: serde::Serializer>(m: &nalgebra::DMatrix<f64>, s: S) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeSeq as _;
    let mut seq = s.serialize_seq(Some(m.nrows()))?;
    for r in m.row_iter() {
        let row: Vec<f64> = r.iter().copied().collect();
        seq.serialize_element(&row)?;
    }
    seq.end()
}

/// An optional matrix in the JSON schema: [`rows`], or `null`.
pub fn rows_opt<S: serde::Serializer>(
    m: &Option<nalgebra::DMatrix<f64>>,
    s: S,
) -> Result<S::Ok, S::Error> {
    match m {
        Some(m) => rows(m, s),
        None => s.serialize_none(),
    }
}

/// Named matrices in the JSON schema: an object of [`rows`].
pub fn rows_map<S: serde::Serializer>(
    m: &std::collections::BTreeMap<String, nalgebra::DMatrix<f64>>,
    s: S,
) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeMap as _;
    struct Rows<'a>(&'a nalgebra::DMatrix<f64>);
    impl serde::Serialize for Rows<'_> {
        fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
            rows(self.0, s)
        }
    }
    let mut map = s.serialize_map(Some(m.len()))?;
    for (k, v) in m {
        map.serialize_entry(k, &Rows(v))?;
    }
    map.end()
}

//! The library names its arguments as its API does (`kq`, `kq_start`, `max_iter`); the
//! command line names them by their flags (`--kq`, `--kq-start`, `--max-iter`). This is
//! the one translation, applied to an error before the command line reports it. Inside a
//! message the library quotes an argument as `` `kq_start` ``; the command line writes
//! `--kq-start` there.

use graspc::errors::Error;

/// The library's argument names that are command-line flags of the same meaning.
const FLAGS: &[&str] = &[
    "kq",
    "kq_start",
    "sigma",
    "sigma_start",
    "w",
    "target",
    "vary",
    "tol",
    "max_iter",
    "grid",
    "jobs",
    "force",
    "center",
    "from_zero",
    "max_evaluations",
    "time_limit",
    "target_block",
    "weights",
    "weights_file",
    "cone_edges",
    "rank_tol",
    "linf_max_points",
    "contacts",
    "gravity",
    "metric",
    "lock",
];

/// The flag of a library argument name (`kq_start` → `--kq-start`); any other name as
/// it is.
pub fn flag(option: &str) -> String {
    if FLAGS.contains(&option) {
        format!("--{}", option.replace('_', "-"))
    } else {
        option.to_string()
    }
}

/// The library's arguments its messages quote as advice (`` `force` ``); only these are
/// rewritten inside a message, since a quoted `kq` or `sigma` there is a value (`--vary`
/// takes `kq,sigma`), not an argument.
const QUOTED: &[&str] = &[
    "force",
    "center",
    "from_zero",
    "max_evaluations",
    "time_limit",
];

/// `message` with every quoted library argument of [`QUOTED`] (`` `max_evaluations` ``)
/// written as its flag (`--max-evaluations`); other quoted text as it is.
pub fn in_message(message: &str) -> String {
    let mut out = message.to_string();
    for name in QUOTED {
        out = out.replace(&format!("`{name}`"), &flag(name));
    }
    out
}

/// `e` as the command line reports it: a bad argument named by its flag, in the option
/// and in the message.
pub fn with_flags(e: Error) -> Error {
    match e {
        Error::Usage { option, message } => Error::Usage {
            option: flag(&option),
            message: in_message(&message),
        },
        Error::Placement {
            contact,
            stop_reason,
            message,
        } => Error::Placement {
            contact,
            stop_reason,
            message: in_message(&message),
        },
        other => other,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn library_names_become_flags_and_others_stay() {
        assert_eq!(flag("kq_start"), "--kq-start");
        assert_eq!(flag("max_iter"), "--max-iter");
        assert_eq!(flag("MODEL"), "MODEL");
        assert_eq!(flag("--plot"), "--plot");
        let e = with_flags(Error::Usage {
            option: "kq".into(),
            message: "expected 6 values".into(),
        });
        assert_eq!(e.to_string(), "--kq: expected 6 values");
    }

    #[test]
    fn quoted_arguments_in_messages_become_flags() {
        assert_eq!(
            in_message("stopped at its budget (5 evaluations; `max_evaluations`); try `center`"),
            "stopped at its budget (5 evaluations; --max-evaluations); try --center"
        );
        assert_eq!(in_message("the `ball` shape"), "the `ball` shape");
        // a quoted value stays a value
        assert_eq!(
            in_message("`kq` is given twice in `kq,kq`"),
            "`kq` is given twice in `kq,kq`"
        );
        let e = with_flags(Error::Usage {
            option: "target".into(),
            message: "too large (set `force` to regulate towards it anyway)".into(),
        });
        assert_eq!(
            e.to_string(),
            "--target: too large (set --force to regulate towards it anyway)"
        );
    }
}

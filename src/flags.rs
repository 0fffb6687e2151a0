//! The library names its arguments as its API does (`kq`, `kq_start`, `max_iter`); the
//! command line names them by their flags (`--kq`, `--kq-start`, `--max-iter`). This is
//! the one translation, applied to an error before the command line reports it.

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
    "contacts",
    "gravity",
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

/// `e` as the command line reports it: a bad argument named by its flag.
pub fn with_flags(e: Error) -> Error {
    match e {
        Error::Usage { option, message } => Error::Usage {
            option: flag(&option),
            message,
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
}

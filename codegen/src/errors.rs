//! Errors of model loading and code generation.

use std::path::PathBuf;

/// Where in a file something is: a 1-based line and column, when known.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Location {
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub column: usize,
}

impl Location {
    /// The location of byte offset `offset` in `source`.
    pub fn of_offset(source: &str, offset: usize) -> Self {
        let offset = offset.min(source.len());
        let before = &source.as_bytes()[..offset];
        let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
        let line_start = before
            .iter()
            .rposition(|&b| b == b'\n')
            .map_or(0, |p| p + 1);
        let column = source
            .get(line_start..offset)
            .map_or(offset - line_start, |s| s.chars().count())
            + 1;
        Location { line, column }
    }
}

impl std::fmt::Display for Location {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "line {}, column {}", self.line, self.column)
    }
}

/// Formats an optional location as ` (line L, column C)`.
fn at(loc: &Option<Location>) -> String {
    loc.map(|l| format!(" ({l})")).unwrap_or_default()
}

/// An error in a model directory: its `model.toml`, its URDF, or their consistency.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ModelError {
    /// A file could not be read.
    #[error("cannot read {}: {source}", file.display())]
    Io {
        /// The file.
        file: PathBuf,
        /// The operating-system error.
        source: std::io::Error,
    },
    /// A path that must be a regular file is a FIFO, a device, a directory...
    #[error("{}: {what}, not a regular file; graspc reads model and input files only from regular files", file.display())]
    NotRegular {
        /// The path.
        file: PathBuf,
        /// What it is ("a FIFO", "a device", "a directory").
        what: String,
    },
    /// The model exceeds one of graspc's resource limits (see `limits`).
    #[error("{}{}: the model exceeds graspc's limit on the {limit}: {found} > {max}", file.display(), at(location))]
    Limit {
        /// The file.
        file: PathBuf,
        /// Where the check stopped (the element or token that went over), when known.
        location: Option<Location>,
        /// Which limit ("number of contacts", "XML nesting depth", ...).
        limit: &'static str,
        /// The value found (or reached when the check stopped).
        found: u64,
        /// The limit.
        max: u64,
    },
    /// `model.toml` is not valid TOML or does not have the expected shape (a missing
    /// field, a wrong type, an unknown field).
    #[error("{}{}: {message}", file.display(), at(location))]
    Toml {
        /// The file.
        file: PathBuf,
        /// Where the parser stopped.
        location: Option<Location>,
        /// The parser's message.
        message: String,
    },
    /// The URDF is not valid URDF XML.
    #[error("{}: invalid URDF: {message}", file.display())]
    Urdf {
        /// The file.
        file: PathBuf,
        /// The reader's message.
        message: String,
    },
    /// A field has an invalid value.
    #[error("{}{}: field `{field}`: {message}", file.display(), at(location))]
    InvalidField {
        /// The file.
        file: PathBuf,
        /// The field, as a TOML path (`contact[1].stiffness`).
        field: String,
        /// Where the value is.
        location: Option<Location>,
        /// What is wrong with it.
        message: String,
    },
    /// A list or matrix has the wrong size.
    #[error("{}{}: field `{field}` has {found} {what}, expected {expected}", file.display(), at(location))]
    Dimension {
        /// The file.
        file: PathBuf,
        /// The field.
        field: String,
        /// Where the value is.
        location: Option<Location>,
        /// What is counted ("values", "rows", "columns").
        what: &'static str,
        /// The expected count.
        expected: usize,
        /// The count found.
        found: usize,
    },
    /// A stiffness (or bound) that must be finite and positive is not.
    #[error("{}{}: field `{field}`: value {} must be finite and positive", file.display(), at(location), crate::num::Num(*value))]
    NonPositive {
        /// The file.
        file: PathBuf,
        /// The field (with index).
        field: String,
        /// Where the value is.
        location: Option<Location>,
        /// The offending value.
        value: f64,
    },
    /// A lower bound above its upper bound, or an initial value outside its bounds.
    #[error("{}{}: field `{field}`: {message}", file.display(), at(location))]
    Bounds {
        /// The file.
        file: PathBuf,
        /// The field (with index).
        field: String,
        /// Where the value is.
        location: Option<Location>,
        /// What is wrong.
        message: String,
    },
    /// A link named in the model does not exist in the URDF.
    #[error("{}{}: field `{field}`: unknown link `{name}` (not in {})", file.display(), at(location), urdf.display())]
    UnknownLink {
        /// The link name.
        name: String,
        /// The model file.
        file: PathBuf,
        /// The URDF file.
        urdf: PathBuf,
        /// The field naming it.
        field: String,
        /// Where the name is.
        location: Option<Location>,
    },
    /// A joint named in the model (or as a mimic leader) does not exist in the URDF.
    #[error("{}{}: field `{field}`: unknown joint `{name}`", file.display(), at(location))]
    UnknownJoint {
        /// The joint name.
        name: String,
        /// The file naming it (model or URDF).
        file: PathBuf,
        /// The field or element naming it.
        field: String,
        /// Where the name is.
        location: Option<Location>,
    },
    /// A joint to lock (`[hand] locked`, `--lock`) is not one of the model's actuated
    /// joints.
    #[error("{}: `{field}`: unknown joint `{name}` to lock (the model's joints: {joints})", file.display())]
    UnknownLockedJoint {
        /// The joint name.
        name: String,
        /// The model file.
        file: PathBuf,
        /// The field or flag naming it.
        field: String,
        /// The model's actuated joints, comma-separated.
        joints: String,
    },
    /// A name appears twice where names must be unique.
    #[error("{}{}: `{field}`: duplicate {what} `{name}`", file.display(), at(location))]
    Duplicate {
        /// The file.
        file: PathBuf,
        /// The field or element.
        field: String,
        /// What kind of thing ("joint", "link", "contact").
        what: &'static str,
        /// The duplicated name.
        name: String,
        /// Where.
        location: Option<Location>,
    },
    /// A contact point of the start state is not on the declared object shape.
    #[error("{}{}: {message}", file.display(), at(location))]
    OffSurface {
        /// The model file.
        file: PathBuf,
        /// The contact's name.
        contact: String,
        /// Where the contact is declared.
        location: Option<Location>,
        /// Signed distance from the surface, mm (positive: outside).
        distance: f64,
        /// The tolerance that was exceeded, mm.
        tolerance: f64,
        /// The full message.
        message: String,
    },
    /// The hand, the contact offsets and the object disagree in size by more than a
    /// factor of 100: the signature of a wrong `urdf_length_unit` or of lengths given in
    /// metres (refused unless the load allows it, [`crate::model::LoadOptions::allow_units`]).
    #[error("{}: {message}", file.display())]
    UnitMismatch {
        /// The model file.
        file: PathBuf,
        /// The URDF's hand size, mm (the largest distance of a link origin from {A} at q0).
        hand: f64,
        /// The largest contact offset `xyz`, mm (0 when every contact is at its link's origin).
        offsets: f64,
        /// The object's size, mm (the declared shape's extent; 0 without a shape).
        object: f64,
        /// The full sentence, naming the three sizes and the likely mistake.
        message: String,
    },
    /// The URDF's joints do not connect the root link to a contact link, or connect it
    /// through a joint graspc cannot treat.
    #[error("{}: {message}", file.display())]
    Chain {
        /// The URDF or model file.
        file: PathBuf,
        /// What is wrong, naming the link and joint.
        message: String,
    },
    /// A planar model has a joint that moves out of the x-y plane.
    #[error("{}: joint `{joint}` moves out of the x-y plane ({message}); planar models need revolute joints about z and prismatic joints in the plane", file.display())]
    OutOfPlane {
        /// The URDF file.
        file: PathBuf,
        /// The joint.
        joint: String,
        /// Its axis in {A}.
        message: String,
    },
    /// The synergy matrix does not have full column rank.
    #[error("{}{}: field `synergy.matrix` has rank {rank}, expected {expected} (every synergy must move the joints independently)", file.display(), at(location))]
    RankDeficient {
        /// The file.
        file: PathBuf,
        /// Where.
        location: Option<Location>,
        /// Numerical rank found.
        rank: usize,
        /// Number of synergies.
        expected: usize,
    },
}

/// Errors of code generation (beyond model errors).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum CodegenError {
    /// The model is invalid.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The emitted code did not parse (a bug of the emitter).
    #[error("internal error: emitted code for model `{model}` does not parse: {message}")]
    Emit {
        /// The model.
        model: String,
        /// The parser's message.
        message: String,
    },
    /// Writing an output file failed.
    #[error("cannot write {}: {source}", file.display())]
    Write {
        /// The file.
        file: PathBuf,
        /// The operating-system error.
        source: std::io::Error,
    },
    /// [`crate::Builder`] has no output directory: none was given and `OUT_DIR` is not
    /// set (it is for a build script).
    #[error(
        "no output directory: OUT_DIR is not set (run from a build script, or give Builder::out_dir)"
    )]
    NoOutDir,
    /// Two models given to [`crate::Builder`] have the same Rust identifier, so their
    /// generated modules and files would collide.
    #[error("models {first:?} and {second:?} both have the Rust identifier `{id}`: rename one")]
    SameIdentifier {
        /// The model added first.
        first: String,
        /// The model added later.
        second: String,
        /// Their identifier ([`crate::names::rust_identifier`]).
        id: String,
    },
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn locations_are_one_based() {
        let s = "a = 1\nbb = 2\n";
        assert_eq!(Location::of_offset(s, 0), Location { line: 1, column: 1 });
        assert_eq!(Location::of_offset(s, 6), Location { line: 2, column: 1 });
        assert_eq!(Location::of_offset(s, 11), Location { line: 2, column: 6 });
    }
}

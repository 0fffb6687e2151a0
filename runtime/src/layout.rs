//! The grasp's layout, defined once: the parts of φ (docs/design.md, "Variables and
//! units", eq. 17) with their offsets, lengths, JSON keys, units and entry names; the row
//! groups of E (docs/design.md, the table of E's rows); the record of one contact's
//! frames; the contact kind and its encodings; and the factors of the local rotation
//! chart (docs/design.md, "Orientation without chart singularities").
//!
//! The code generator, the solvers, the facade and its CLI, the Python package and the
//! firmware read these definitions instead of spelling them out, so a part's place, name
//! or unit cannot differ between them. Everything here is `no_std` and allocation-free.

use core::fmt;
use core::ops::Range;

use crate::model::Dims;

/// Which half of φ = [φ_d, φ_i] a part lives in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Side {
    /// φ_d = [u, f, τ, q, η], the variables the equilibrium determines.
    Dependent,
    /// φ_i = [w, k_q, σ], the inputs.
    Independent,
}

/// A part of φ = [u, f, τ, q, η, w, k_q, σ] (eq. 17), in φ's order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Part {
    /// u, the object's pose (n_u): planar (x, y, θ), spatial (x, y, z, ω_x, ω_y, ω_z).
    U,
    /// f, the contact force components (n_c).
    F,
    /// τ, the joint torques (#q).
    Tau,
    /// q, the joint displacements relative to q_0 (#q).
    Q,
    /// η = Sᵀ τ, the synergy forces (#σ).
    Eta,
    /// w, the external generalized force on the object (n_u).
    W,
    /// k_q, the joint stiffness (#q).
    Kq,
    /// σ, the synergy references relative to q_0 (#σ).
    Sigma,
}

/// Labels of u's (and w's) entries, planar models: (x, y, θ).
pub const U_LABELS_PLANAR: [&str; 3] = ["x", "y", "theta"];
/// The same coordinates as [`U_LABELS_PLANAR`] in the tables' notation (the CLI's
/// compliance table): (x, y, θ).
pub const U_SYMBOLS_PLANAR: [&str; 3] = ["x", "y", "θ"];
/// Labels of u's (and w's) entries, spatial models: (x, y, z, ω_x, ω_y, ω_z), rotations
/// about the axes of {A}; the tables use them too.
pub const U_LABELS_SPATIAL: [&str; 6] = ["x", "y", "z", "rx", "ry", "rz"];
/// Labels of the six strain directions of a contact in {O} (forces along x, y, z, then
/// moments about x, y, z), the labels of f's entries after the contact's name.
pub const DIRECTION_LABELS: [&str; 6] = ["x", "y", "z", "rx", "ry", "rz"];

impl Part {
    /// Every part, in φ's order.
    pub const ALL: [Part; 8] = [
        Part::U,
        Part::F,
        Part::Tau,
        Part::Q,
        Part::Eta,
        Part::W,
        Part::Kq,
        Part::Sigma,
    ];
    /// The parts of φ_d, in order.
    pub const DEPENDENT: [Part; 5] = [Part::U, Part::F, Part::Tau, Part::Q, Part::Eta];
    /// The parts of φ_i, in order.
    pub const INDEPENDENT: [Part; 3] = [Part::W, Part::Kq, Part::Sigma];

    /// Whether the part is in φ_d or in φ_i.
    pub const fn side(self) -> Side {
        match self {
            Part::U | Part::F | Part::Tau | Part::Q | Part::Eta => Side::Dependent,
            Part::W | Part::Kq | Part::Sigma => Side::Independent,
        }
    }

    /// Its number of entries for a model of sizes `d`.
    pub const fn len(self, d: &Dims) -> usize {
        match self {
            Part::U | Part::W => d.n_u,
            Part::F => d.n_c,
            Part::Tau | Part::Q | Part::Kq => d.n_q,
            Part::Eta | Part::Sigma => d.n_s,
        }
    }

    /// Its first entry in its side (φ_d or φ_i, see [`Part::side`]).
    pub const fn offset(self, d: &Dims) -> usize {
        match self {
            Part::U | Part::W => 0,
            Part::F => d.n_u,
            Part::Tau => d.n_u + d.n_c,
            Part::Q => d.n_u + d.n_c + d.n_q,
            Part::Eta => d.n_u + d.n_c + 2 * d.n_q,
            Part::Kq => d.n_u,
            Part::Sigma => d.n_u + d.n_q,
        }
    }

    /// Its entries in its side: `offset..offset + len`.
    pub const fn range(self, d: &Dims) -> Range<usize> {
        let o = self.offset(d);
        o..o + self.len(d)
    }

    /// The index in φ = [φ_d, φ_i] of its entry `k`.
    pub const fn phi_index(self, d: &Dims, k: usize) -> usize {
        match self.side() {
            Side::Dependent => self.offset(d) + k,
            Side::Independent => d.n_d() + self.offset(d) + k,
        }
    }

    /// The part and the index within it of entry `i` of φ = [φ_d, φ_i]; `None` past
    /// φ's end.
    pub fn of_phi(d: &Dims, i: usize) -> Option<(Part, usize)> {
        let (side, j) = if i < d.n_d() {
            (Side::Dependent, i)
        } else {
            (Side::Independent, i - d.n_d())
        };
        Part::of_side(d, side, j)
    }

    /// The part and the index within it of entry `j` of φ_d or φ_i; `None` past its end.
    /// An empty part never holds an entry.
    pub fn of_side(d: &Dims, side: Side, j: usize) -> Option<(Part, usize)> {
        let parts: &[Part] = match side {
            Side::Dependent => &Part::DEPENDENT,
            Side::Independent => &Part::INDEPENDENT,
        };
        parts
            .iter()
            .find(|p| p.range(d).contains(&j))
            .map(|&p| (p, j - p.offset(d)))
    }

    /// Its key in the CLI's JSON (the state's fields) and the stem of its entries'
    /// names: `u`, `f`, `tau`, `q`, `eta`, `w`, `kq`, `sigma`.
    pub const fn key(self) -> &'static str {
        match self {
            Part::U => "u",
            Part::F => "f",
            Part::Tau => "tau",
            Part::Q => "q",
            Part::Eta => "eta",
            Part::W => "w",
            Part::Kq => "kq",
            Part::Sigma => "sigma",
        }
    }

    /// The part whose [`Part::key`] is `key`.
    pub fn from_key(key: &str) -> Option<Part> {
        Part::ALL.into_iter().find(|p| p.key() == key)
    }

    /// Its symbol in the paper's notation: u, f, τ, q, η, w, k_q, σ.
    pub const fn symbol(self) -> &'static str {
        match self {
            Part::U => "u",
            Part::F => "f",
            Part::Tau => "τ",
            Part::Q => "q",
            Part::Eta => "η",
            Part::W => "w",
            Part::Kq => "k_q",
            Part::Sigma => "σ",
        }
    }

    /// The units of its entries, as one line for tables (docs/design.md, "Variables and
    /// units"); one entry's own unit is [`Part::entry_unit`].
    pub const fn unit(self) -> &'static str {
        match self {
            Part::U => "mm, rad",
            Part::F => "N (N·mm)",
            Part::Tau | Part::Eta => "N·mm",
            Part::Q | Part::Sigma => "rad, relative to q0",
            Part::W => "N, N·mm",
            Part::Kq => "N·mm/rad",
        }
    }

    /// The unit of one entry. `rotational`: for u, whether the coordinate is an angle;
    /// for w, whether the entry is a moment; for f, whether the component is a moment;
    /// for τ, q and k_q, whether the joint is revolute (not prismatic); ignored for η
    /// (N·mm) and σ (rad).
    pub const fn entry_unit(self, rotational: bool) -> &'static str {
        match (self, rotational) {
            (Part::U, true) => "rad",
            (Part::U, false) => "mm",
            (Part::F | Part::W | Part::Tau, true) | (Part::Eta, _) => "N·mm",
            (Part::F | Part::W | Part::Tau, false) => "N",
            (Part::Q, true) | (Part::Sigma, _) => "rad",
            (Part::Q, false) => "mm",
            (Part::Kq, true) => "N·mm/rad",
            (Part::Kq, false) => "N/mm",
        }
    }

    /// The name of one of its entries, in the one naming scheme of φ's entries (see
    /// [`EntryName`]): `label` is the entry's label (a coordinate of
    /// [`U_LABELS_PLANAR`]/[`U_LABELS_SPATIAL`], `<contact>_<direction>`, a joint or a
    /// synergy name) or its index in the part.
    pub const fn entry<'a>(self, label: Label<'a>, style: Style) -> EntryName<'a> {
        EntryName {
            part: self,
            label,
            style,
        }
    }

    /// The label of a variable name of this part (`kq_j1` → `j1`): the inverse of
    /// [`Style::Variable`]; `None` when `name` is not one of its variable names.
    pub fn variable_label(self, name: &str) -> Option<&str> {
        name.strip_prefix(self.key())?
            .strip_prefix('_')
            .filter(|s| !s.is_empty())
    }

    /// Parse a grid name of an input ([`Style::Grid`]: `kq`, `kq3`, `sigma1`, `w2`,
    /// entries from 1): the part and the entry index (from 0), `None` for a part-wide
    /// name such as `kq`. `Err` names what is wrong: not an input's key, or a suffix that
    /// is not an entry number ≥ 1.
    pub fn parse_grid(name: &str) -> Result<(Part, Option<usize>), GridNameError> {
        let (part, rest) = Part::INDEPENDENT
            .into_iter()
            .find_map(|p| name.strip_prefix(p.key()).map(|r| (p, r)))
            .ok_or(GridNameError::UnknownPart)?;
        if rest.is_empty() {
            return Ok((part, None));
        }
        match rest.parse::<usize>() {
            Ok(0) => Err(GridNameError::FromOne),
            Ok(k) => Ok((part, Some(k - 1))),
            Err(_) => Err(GridNameError::BadNumber),
        }
    }
}

/// What is wrong with a grid name ([`Part::parse_grid`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GridNameError {
    /// It does not start with the key of an input (w, kq, sigma).
    UnknownPart,
    /// Its entry number is not a number.
    BadNumber,
    /// Its entry number is 0 (entries count from 1).
    FromOne,
}

/// The label of one entry of a part: its name or its index (from 0) in the part.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Label<'a> {
    /// A name: a coordinate, `<contact>_<direction>`, a joint or a synergy.
    Name(&'a str),
    /// The entry's index in its part, from 0.
    Index(usize),
}

impl fmt::Display for Label<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Label::Name(s) => f.write_str(s),
            Label::Index(k) => write!(f, "{k}"),
        }
    }
}

/// How an entry's name is written. One scheme, key then label, in the three spellings
/// the outputs and inputs use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// `<key>_<label>`: the generated `PHI_NAMES` and [`crate::GraspModel::variable_name`]
    /// (`kq_j1`, `f_c1_x`, `u_theta`), in messages about φ's variables.
    Variable,
    /// `<key>[<label>]`: an element of the JSON value `key` (`kq[2]`, `sigma[syn1]`), in
    /// the regulation's active bounds and in messages about given inputs.
    Element,
    /// `<key><index + 1>`: the CLI's grid axes (`kq3`, `sigma1`), entries from 1; a
    /// [`Label::Name`] is written as it is after the key.
    Grid,
}

/// An entry's name, written by its [`fmt::Display`] ([`Part::entry`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EntryName<'a> {
    /// The part.
    pub part: Part,
    /// The entry's label.
    pub label: Label<'a>,
    /// The spelling.
    pub style: Style,
}

impl fmt::Display for EntryName<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let key = self.part.key();
        match (self.style, self.label) {
            (Style::Variable, l) => write!(f, "{key}_{l}"),
            (Style::Element, l) => write!(f, "{key}[{l}]"),
            (Style::Grid, Label::Index(k)) => write!(f, "{key}{}", k + 1),
            (Style::Grid, Label::Name(s)) => write!(f, "{key}{s}"),
        }
    }
}

/// A row group of E (eq. 17), in E's row order (docs/design.md, the table of E's rows).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum RowGroup {
    /// w + ᵛG f = 0, the wrench balance on the object (n_u rows).
    Wrench,
    /// τ − Jᵀ f = 0, the torque balance at the joints (#q rows).
    Torque,
    /// f − K_c p_oh = 0, the contact springs (eq. 13; n_c rows).
    Contact,
    /// τ − K_q (S σ − q) = 0, the joint impedance (#q rows).
    Impedance,
    /// η − Sᵀ τ = 0, the synergy forces (#σ rows).
    Synergy,
}

impl RowGroup {
    /// Every group, in E's order.
    pub const ALL: [RowGroup; 5] = [
        RowGroup::Wrench,
        RowGroup::Torque,
        RowGroup::Contact,
        RowGroup::Impedance,
        RowGroup::Synergy,
    ];

    /// Its number of rows for a model of sizes `d`.
    pub const fn len(self, d: &Dims) -> usize {
        match self {
            RowGroup::Wrench => d.n_u,
            RowGroup::Torque | RowGroup::Impedance => d.n_q,
            RowGroup::Contact => d.n_c,
            RowGroup::Synergy => d.n_s,
        }
    }

    /// Its first row in E.
    pub const fn offset(self, d: &Dims) -> usize {
        match self {
            RowGroup::Wrench => 0,
            RowGroup::Torque => d.n_u,
            RowGroup::Contact => d.n_u + d.n_q,
            RowGroup::Impedance => d.n_u + d.n_q + d.n_c,
            RowGroup::Synergy => d.n_u + 2 * d.n_q + d.n_c,
        }
    }

    /// Its rows in E: `offset..offset + len`.
    pub const fn range(self, d: &Dims) -> Range<usize> {
        let o = self.offset(d);
        o..o + self.len(d)
    }

    /// The group and the index within it of row `r` of E; `None` past E's end.
    pub fn of_row(d: &Dims, r: usize) -> Option<(RowGroup, usize)> {
        RowGroup::ALL
            .into_iter()
            .find(|g| g.range(d).contains(&r))
            .map(|g| (g, r - g.offset(d)))
    }

    /// Its name in messages: its left-hand side, `w + G f`, `τ − Jᵀf`, `f − K_c p`,
    /// `τ − K_q(Sσ − q)`, `η − Sᵀτ`.
    pub const fn name(self) -> &'static str {
        match self {
            RowGroup::Wrench => "w + G f",
            RowGroup::Torque => "τ − Jᵀf",
            RowGroup::Contact => "f − K_c p",
            RowGroup::Impedance => "τ − K_q(Sσ − q)",
            RowGroup::Synergy => "η − Sᵀτ",
        }
    }

    /// The units of its rows: forces and moments (wrench, contact), torques (N·mm, or N
    /// for prismatic joints).
    pub const fn unit(self) -> &'static str {
        match self {
            RowGroup::Wrench | RowGroup::Contact => "N, N·mm",
            RowGroup::Torque | RowGroup::Impedance | RowGroup::Synergy => "N·mm",
        }
    }
}

/// A frame in {A}: its origin (mm) and its rotation (rows of the rotation matrix whose
/// columns are the frame's axes in {A}). With the feature `serde`, it serializes as
/// `{"position": [..], "rotation": [[..], [..], [..]]}` (the CLI's `fk` frames).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Pose {
    /// Origin in {A}, mm.
    pub position: [f64; 3],
    /// Rotation, row-major.
    pub rotation: [[f64; 3]; 3],
}

impl Pose {
    /// Number of floats of its flat record: position (3) then rotation row-major (9).
    pub const LEN: usize = 12;

    /// Read a flat record (at least [`Pose::LEN`] values; `None` if shorter).
    pub fn from_slice(s: &[f64]) -> Option<Pose> {
        let s = s.get(..Pose::LEN)?;
        let mut rotation = [[0.0; 3]; 3];
        for (i, row) in rotation.iter_mut().enumerate() {
            row.copy_from_slice(&s[3 + 3 * i..6 + 3 * i]);
        }
        Some(Pose {
            position: [s[0], s[1], s[2]],
            rotation,
        })
    }

    /// Write its flat record into `out[..Pose::LEN]`.
    pub fn write(&self, out: &mut [f64]) {
        out[..3].copy_from_slice(&self.position);
        for (i, row) in self.rotation.iter().enumerate() {
            out[3 + 3 * i..6 + 3 * i].copy_from_slice(row);
        }
    }
}

/// One contact's two frames in {A} (docs/design.md, "Variables and units"): {H_i} on the
/// hand link and {O_i} on the object. The generated `contact_frames` writes them as a
/// flat record of [`ContactFrame::LEN`] floats per contact ({H_i}'s [`Pose`] record,
/// then {O_i}'s), its allocation-free form; read it with [`ContactFrame::from_slice`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactFrame {
    /// {H_i}, the hand-side frame.
    pub hand: Pose,
    /// {O_i}, the object-side frame.
    pub object: Pose,
}

impl ContactFrame {
    /// Number of floats of the flat record: {H_i} then {O_i}, [`Pose::LEN`] each.
    pub const LEN: usize = 2 * Pose::LEN;
    /// Where {H_i}'s record starts.
    pub const HAND: usize = 0;
    /// Where {O_i}'s record starts.
    pub const OBJECT: usize = Pose::LEN;

    /// Read a flat record (at least [`ContactFrame::LEN`] values; `None` if shorter).
    pub fn from_slice(s: &[f64]) -> Option<ContactFrame> {
        Some(ContactFrame {
            hand: Pose::from_slice(s.get(ContactFrame::HAND..)?)?,
            object: Pose::from_slice(s.get(ContactFrame::OBJECT..)?)?,
        })
    }

    /// Write its flat record into `out[..ContactFrame::LEN]`.
    pub fn write(&self, out: &mut [f64]) {
        self.hand.write(&mut out[ContactFrame::HAND..]);
        self.object.write(&mut out[ContactFrame::OBJECT..]);
    }
}

/// The kind of a contact (paper Sec. II; docs/design.md, "Variables and units"). Its
/// encodings: [`ContactKind::name`] in model files and the CLI's JSON, and
/// [`ContactKind::code`] in the generated code's `CONTACT_TYPES` (a plain `u8` table,
/// readable from C).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum ContactKind {
    /// Hard finger: forces only.
    Hard,
    /// Soft finger: forces and the moment about the normal (z of {O}).
    Soft,
    /// Complete (bonded): every force and moment; no friction cone.
    Complete,
}

impl ContactKind {
    /// Every kind, in code order.
    pub const ALL: [ContactKind; 3] = [ContactKind::Hard, ContactKind::Soft, ContactKind::Complete];

    /// Its name in model files and in the CLI's JSON: `hard`, `soft`, `complete`.
    pub const fn name(self) -> &'static str {
        match self {
            ContactKind::Hard => "hard",
            ContactKind::Soft => "soft",
            ContactKind::Complete => "complete",
        }
    }

    /// The kind of a name ([`ContactKind::name`]).
    pub fn from_name(name: &str) -> Option<ContactKind> {
        ContactKind::ALL.into_iter().find(|k| k.name() == name)
    }

    /// Its code in the generated `CONTACT_TYPES`: 0 hard, 1 soft, 2 complete.
    pub const fn code(self) -> u8 {
        match self {
            ContactKind::Hard => 0,
            ContactKind::Soft => 1,
            ContactKind::Complete => 2,
        }
    }

    /// The kind of a code ([`ContactKind::code`]); `None` for an unknown code.
    pub const fn from_code(code: u8) -> Option<ContactKind> {
        match code {
            0 => Some(ContactKind::Hard),
            1 => Some(ContactKind::Soft),
            2 => Some(ContactKind::Complete),
            _ => None,
        }
    }
}

/// The local rotation chart's factors in order, as (axis, fraction of ω_axis):
/// R(ω) = Rz(ω_z/2) · Ry(ω_y/2) · Rx(ω_x) · Ry(ω_y/2) · Rz(ω_z/2) (docs/design.md,
/// "Orientation without chart singularities"). The runtime's [`crate::chart`] and the
/// generator's symbolic object pose both multiply these factors, left to right.
pub const CHART_FACTORS: [(usize, f64); 5] = [(2, 0.5), (1, 0.5), (0, 1.0), (1, 0.5), (2, 0.5)];

#[cfg(test)]
mod tests {
    extern crate std;
    use std::format;
    use std::string::ToString;
    use std::vec::Vec;

    use super::*;

    const D: Dims = Dims {
        n_u: 3,
        n_c: 4,
        n_q: 6,
        n_s: 2,
    };

    #[test]
    fn parts_tile_phi_d_and_phi_i_in_order() {
        for side in [Side::Dependent, Side::Independent] {
            let parts: Vec<Part> = Part::ALL.into_iter().filter(|p| p.side() == side).collect();
            let mut next = 0;
            for p in &parts {
                assert_eq!(p.offset(&D), next, "{p:?}");
                next += p.len(&D);
            }
            let n = if side == Side::Dependent {
                D.n_d()
            } else {
                D.n_i()
            };
            assert_eq!(next, n);
        }
        assert_eq!(Part::Sigma.range(&D), 9..11);
        assert_eq!(Part::Eta.range(&D), 19..21);
    }

    #[test]
    fn phi_index_and_of_phi_are_inverse() {
        let mut i = 0;
        for p in Part::ALL {
            for k in 0..p.len(&D) {
                assert_eq!(p.phi_index(&D, k), i);
                assert_eq!(Part::of_phi(&D, i), Some((p, k)));
                i += 1;
            }
        }
        assert_eq!(i, D.n_d() + D.n_i());
        assert_eq!(Part::of_phi(&D, i), None);
        // an empty part holds nothing: with no synergies, the last entry is k_q's
        let d = Dims { n_s: 0, ..D };
        assert_eq!(Part::of_phi(&d, d.n_d() + d.n_i() - 1), Some((Part::Kq, 5)));
    }

    #[test]
    fn keys_are_the_json_fields_and_round_trip() {
        let keys: Vec<&str> = Part::ALL.iter().map(|p| p.key()).collect();
        assert_eq!(keys, ["u", "f", "tau", "q", "eta", "w", "kq", "sigma"]);
        for p in Part::ALL {
            assert_eq!(Part::from_key(p.key()), Some(p));
        }
        assert_eq!(Part::from_key("k_q"), None);
    }

    #[test]
    fn entry_names_in_the_three_spellings() {
        let name = |p: Part, l, s| p.entry(l, s).to_string();
        assert_eq!(name(Part::Kq, Label::Name("j1"), Style::Variable), "kq_j1");
        assert_eq!(name(Part::Kq, Label::Index(2), Style::Element), "kq[2]");
        assert_eq!(
            name(Part::Sigma, Label::Name("s"), Style::Element),
            "sigma[s]"
        );
        assert_eq!(name(Part::Sigma, Label::Index(0), Style::Grid), "sigma1");
        assert_eq!(Part::Kq.variable_label("kq_j1"), Some("j1"));
        assert_eq!(Part::Kq.variable_label("kq_"), None);
        assert_eq!(Part::W.variable_label("kq_j1"), None);
        let v = format!("{}", Part::F.entry(Label::Name("c1_x"), Style::Variable));
        assert_eq!(Part::F.variable_label(&v), Some("c1_x"));
    }

    #[test]
    fn grid_names_parse_from_one() {
        assert_eq!(Part::parse_grid("kq"), Ok((Part::Kq, None)));
        assert_eq!(Part::parse_grid("kq3"), Ok((Part::Kq, Some(2))));
        assert_eq!(Part::parse_grid("sigma1"), Ok((Part::Sigma, Some(0))));
        assert_eq!(Part::parse_grid("w6"), Ok((Part::W, Some(5))));
        assert_eq!(Part::parse_grid("q1"), Err(GridNameError::UnknownPart));
        assert_eq!(Part::parse_grid("kq0"), Err(GridNameError::FromOne));
        assert_eq!(Part::parse_grid("kqx"), Err(GridNameError::BadNumber));
        for k in 0..4 {
            let n = Part::Sigma.entry(Label::Index(k), Style::Grid).to_string();
            assert_eq!(Part::parse_grid(&n), Ok((Part::Sigma, Some(k))));
        }
    }

    #[test]
    fn entry_units_follow_the_unit_system() {
        assert_eq!(Part::U.entry_unit(true), "rad");
        assert_eq!(Part::W.entry_unit(true), "N·mm");
        assert_eq!(Part::W.entry_unit(false), "N");
        assert_eq!(Part::Tau.entry_unit(false), "N");
        assert_eq!(Part::Kq.entry_unit(true), "N·mm/rad");
        assert_eq!(Part::Kq.entry_unit(false), "N/mm");
        assert_eq!(Part::Eta.entry_unit(false), "N·mm");
        assert_eq!(Part::Sigma.entry_unit(false), "rad");
    }

    #[test]
    fn row_groups_tile_e_in_order() {
        let mut next = 0;
        for g in RowGroup::ALL {
            assert_eq!(g.offset(&D), next);
            next += g.len(&D);
        }
        assert_eq!(next, D.n_d());
        assert_eq!(RowGroup::of_row(&D, 9), Some((RowGroup::Contact, 0)));
        assert_eq!(
            RowGroup::of_row(&D, D.n_d() - 1),
            Some((RowGroup::Synergy, 1))
        );
        assert_eq!(RowGroup::of_row(&D, D.n_d()), None);
    }

    #[test]
    fn contact_frame_record_round_trips() {
        let rec: Vec<f64> = (0..ContactFrame::LEN).map(|k| k as f64).collect();
        let f = ContactFrame::from_slice(&rec).unwrap();
        assert_eq!(f.hand.position, [0.0, 1.0, 2.0]);
        assert_eq!(f.hand.rotation[1], [6.0, 7.0, 8.0]);
        assert_eq!(f.object.position, [12.0, 13.0, 14.0]);
        assert_eq!(f.object.rotation[2], [21.0, 22.0, 23.0]);
        let mut out = [0.0; ContactFrame::LEN];
        f.write(&mut out);
        assert_eq!(&out[..], &rec[..]);
        assert_eq!(ContactFrame::from_slice(&rec[..23]), None);
    }

    #[test]
    fn contact_kind_encodings_round_trip() {
        for k in ContactKind::ALL {
            assert_eq!(ContactKind::from_code(k.code()), Some(k));
            assert_eq!(ContactKind::from_name(k.name()), Some(k));
        }
        assert_eq!(ContactKind::from_code(3), None);
        assert_eq!(ContactKind::from_name("Hard"), None);
    }
}

//! Regulation targets a task states (docs/design.md, "Targets a task states"): a
//! compliance target whose entries may be free, restricted to a block of C_g, and the
//! weighting W_c of the distance (42) over the entries that are stated.
//!
//! A free entry carries no weight in W_c: the residual, the tolerance from printed digits
//! and the convergence test of the regulation cover the stated entries only.

use std::path::{Path, PathBuf};

use graspc_runtime::GraspModel;
use graspc_runtime::regulate::{TargetForm, TaskAxis, TaskKind, TaskTerm};
use nalgebra::DMatrix;
use serde::Serialize;
use serde::ser::{SerializeSeq, Serializer};

use crate::errors::Error;
use crate::num::Num;

/// The part of C_g a target states (`target_block`): the whole matrix, the block of the
/// object's translations, or the block of its rotations (for a spatial model the 3×3
/// blocks in {A}; for a planar one the x, y block and the θ entry). Coordinates are
/// translational or rotational by [`GraspModel::u_is_angle`].
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum TargetBlock {
    /// Every entry of C_g.
    #[default]
    Full,
    /// The rows and columns of u's lengths.
    Translational,
    /// The rows and columns of u's angles.
    Rotational,
}

impl TargetBlock {
    /// The block named `s` (`full`, `translational`, `rotational`).
    pub fn parse(s: &str) -> Result<TargetBlock, Error> {
        match s {
            "full" => Ok(TargetBlock::Full),
            "translational" => Ok(TargetBlock::Translational),
            "rotational" => Ok(TargetBlock::Rotational),
            other => Err(Error::Usage {
                option: "target_block".into(),
                message: format!("`{other}` is not one of full, translational, rotational"),
            }),
        }
    }

    /// For each of u's `n_u` coordinates, whether the block contains it.
    pub fn coordinates<M: GraspModel + ?Sized>(self, m: &M) -> Vec<bool> {
        m.u_is_angle()
            .iter()
            .map(|&angle| match self {
                TargetBlock::Full => true,
                TargetBlock::Translational => !angle,
                TargetBlock::Rotational => angle,
            })
            .collect()
    }
}

/// The weighting W_c of the distance (42), diagonal over vec(C).
#[derive(Debug, Clone, Default, PartialEq)]
pub enum Weights {
    /// Rotational entries scaled by the model's length so every entry counts alike in
    /// mm/N, the distance relative to the target's norm (the default).
    #[default]
    Scaled,
    /// The paper's plain vec(C) distance, W_c = I.
    Identity,
    /// One weight per entry of C (≥ 0, symmetric), as `weights_file` gives them.
    Entries(DMatrix<f64>),
    /// A full W_c over the unique entries of C in the flattening's order (diagonal, then
    /// the upper triangle by rows: n_u(n_u + 1)/2 of them), symmetric positive
    /// semi-definite.
    Full(DMatrix<f64>),
}

/// The n_u(n_u + 1)/2 unique entries of an n_u × n_u symmetric matrix in the
/// flattening's order: the diagonal, then the upper triangle by rows.
pub fn unique_entries(n: usize) -> Vec<(usize, usize)> {
    (0..n)
        .map(|i| (i, i))
        .chain((0..n).flat_map(|i| (i + 1..n).map(move |j| (i, j))))
        .collect()
}

impl Weights {
    /// The weighting named `s` (`scaled`, `identity`).
    pub fn parse(s: &str) -> Result<Weights, Error> {
        match s {
            "scaled" => Ok(Weights::Scaled),
            "identity" => Ok(Weights::Identity),
            other => Err(Error::Usage {
                option: "weights".into(),
                message: format!("`{other}` is not one of scaled, identity"),
            }),
        }
    }

    /// Weights from a JSON file of nested rows: n_u × n_u per-entry weights (≥ 0,
    /// symmetric; W_c = diag(vec W)), or the full m × m W_c over the unique entries
    /// (m = n_u(n_u + 1)/2, symmetric positive semi-definite).
    pub fn read(file: &Path, n: usize) -> Result<Weights, Error> {
        let bad = |message: String| Error::InputFile {
            file: file.to_path_buf(),
            message,
        };
        let v = crate::input::read_json(file)?;
        let rows: Vec<Vec<f64>> = serde_json::from_value(v).map_err(|e| {
            bad(format!(
                "expected the weights as nested rows of numbers ({n}×{n}): {e}"
            ))
        })?;
        let m = n * (n + 1) / 2;
        let size = rows.len();
        if !(size == n || size == m) || rows.iter().any(|r| r.len() != size) {
            return Err(bad(format!(
                "the weights must be {n}×{n} (one per entry of C) or {m}×{m} (a full W_c over the unique entries) for n_u = {n}"
            )));
        }
        let w = DMatrix::from_fn(size, size, |r, c| rows[r][c]);
        let w = if size == n && n != m {
            Weights::Entries(w)
        } else {
            Weights::Full(w)
        };
        w.checked().map_err(bad)
    }

    /// The same weights, checked: per-entry weights finite, ≥ 0 and symmetric; a full
    /// W_c finite, symmetric and positive semi-definite (its smallest eigenvalue ≥
    /// −1e-12 of its largest).
    pub fn checked(self) -> Result<Weights, String> {
        if let Weights::Full(w) = &self {
            if w.iter().any(|x| !x.is_finite()) {
                return Err("the full W_c has non-finite entries".into());
            }
            let scale = w.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
            let asym = (w - w.transpose())
                .iter()
                .fold(0.0_f64, |a, x| a.max(x.abs()));
            if asym > 1e-12 * scale {
                return Err(format!(
                    "the full W_c is not symmetric (max |W − Wᵀ| = {})",
                    Num(asym)
                ));
            }
            let e = nalgebra::SymmetricEigen::new(w.clone()).eigenvalues;
            let (lo, hi) = e.iter().fold((f64::INFINITY, 0.0_f64), |(l, h), &x| {
                (l.min(x), h.max(x.abs()))
            });
            if lo < -1e-12 * hi {
                return Err(format!(
                    "the full W_c is not positive semi-definite (an eigenvalue {})",
                    Num(lo)
                ));
            }
            return Ok(self);
        }
        if let Weights::Entries(w) = &self {
            if let Some((k, x)) = w
                .iter()
                .enumerate()
                .find(|(_, x)| !(x.is_finite() && **x >= 0.0))
            {
                let n = w.nrows();
                return Err(format!(
                    "weight [{}][{}] = {} is not a finite number ≥ 0",
                    k % n,
                    k / n,
                    Num(*x)
                ));
            }
            let scale = w.iter().fold(0.0_f64, |a, x| a.max(*x));
            let asym = (w - w.transpose())
                .iter()
                .fold(0.0_f64, |a, x| a.max(x.abs()));
            if asym > 1e-12 * scale {
                return Err(format!(
                    "the weights are not symmetric (max |W − Wᵀ| = {}): C_ij and C_ji are one entry of a compliance",
                    Num(asym)
                ));
            }
        }
        Ok(self)
    }
}

/// A compliance target with free entries: `values` holds the stated entries (a free
/// entry holds 0), `stated` which they are. The pattern is symmetric (stating C_ij
/// states C_ji: a compliance is symmetric).
#[derive(Debug, Clone, PartialEq)]
pub struct Target {
    /// The stated entries, 0 where free.
    pub values: DMatrix<f64>,
    /// Whether each entry is stated.
    pub stated: DMatrix<bool>,
}

impl Target {
    /// A target stating every entry of `m`.
    pub fn full(m: DMatrix<f64>) -> Target {
        let n = m.nrows();
        Target {
            stated: DMatrix::from_element(n, n, true),
            values: m,
        }
    }

    /// n_u.
    pub fn dim(&self) -> usize {
        self.values.nrows()
    }

    /// Whether every entry is stated.
    pub fn is_full(&self) -> bool {
        self.stated.iter().all(|&s| s)
    }

    /// The number of stated entries of the upper triangle (each a condition on C_g).
    pub fn n_stated(&self) -> usize {
        let n = self.dim();
        (0..n)
            .flat_map(|c| (0..=c).map(move |r| (r, c)))
            .filter(|&(r, c)| self.stated[(r, c)])
            .count()
    }

    /// A target from entries that may be free (`None`); the pattern is made symmetric
    /// (an entry stated on one side only is mirrored; both sides stated keep their values,
    /// which [`Target::check`] compares). Errors: a non-finite entry.
    pub fn from_entries(e: &DMatrix<Option<f64>>) -> Result<Target, String> {
        let n = e.nrows();
        let mut t = Target {
            values: DMatrix::zeros(n, n),
            stated: DMatrix::from_element(n, n, false),
        };
        for c in 0..n {
            for r in 0..n {
                if let Some(v) = e[(r, c)].or(e[(c, r)]) {
                    if !v.is_finite() {
                        return Err(format!("the target's entry [{r}][{c}] is not finite"));
                    }
                    t.values[(r, c)] = v;
                    t.stated[(r, c)] = true;
                }
            }
        }
        Ok(t)
    }

    /// Check that the stated entries can be a compliance: for a full target, symmetric
    /// positive definite ([`crate::regulation::check_target`]); with free entries,
    /// symmetric where stated and [`Target::check_definite`].
    pub fn check(&self) -> Result<(), String> {
        if self.is_full() {
            return crate::regulation::check_target(&self.values);
        }
        let scale = self.values.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
        let asym = (&self.values - self.values.transpose())
            .iter()
            .fold(0.0_f64, |a, x| a.max(x.abs()));
        if asym > 1e-9 * scale {
            return Err(format!(
                "the target is not symmetric (max |C − Cᵀ| = {} over the stated entries); a compliance always is",
                Num(asym)
            ));
        }
        self.check_definite()
    }

    /// The target restricted to the coordinates `inside`: entries with a row or column
    /// outside become free.
    pub fn restricted(mut self, inside: &[bool]) -> Target {
        let n = self.dim();
        for c in 0..n {
            for r in 0..n {
                if !(inside[r] && inside[c]) {
                    self.stated[(r, c)] = false;
                    self.values[(r, c)] = 0.0;
                }
            }
        }
        self
    }

    /// Check what the stated entries say about a compliance: at least one is stated, the
    /// stated diagonal is positive, and every principal block whose entries are all
    /// stated is positive definite (a stable grasp's compliance is, and every principal
    /// block of a positive definite matrix is; free entries decide nothing else).
    pub fn check_definite(&self) -> Result<(), String> {
        let n = self.dim();
        if self.n_stated() == 0 {
            return Err("every entry of the target is free: nothing to regulate towards".into());
        }
        if let Some(i) = (0..n).find(|&i| self.stated[(i, i)] && self.values[(i, i)] <= 0.0) {
            return Err(format!(
                "the target's diagonal entry [{i}][{i}] = {} is not positive; a stable grasp's compliance has a positive diagonal",
                Num(self.values[(i, i)])
            ));
        }
        // every principal block whose entries are all stated (n_u ≤ 6: at most 63; the
        // enumeration is bounded for any other size)
        let diag: Vec<usize> = (0..n).filter(|&i| self.stated[(i, i)]).take(16).collect();
        for mask in 1u32..(1 << diag.len()) {
            let block: Vec<usize> = (0..diag.len())
                .filter(|&k| mask & (1 << k) != 0)
                .map(|k| diag[k])
                .collect();
            if block.len() < 2
                || block
                    .iter()
                    .any(|&i| block.iter().any(|&j| !self.stated[(i, j)]))
            {
                continue;
            }
            let sub = DMatrix::from_fn(block.len(), block.len(), |r, c| {
                self.values[(block[r], block[c])]
            });
            if nalgebra::Cholesky::new(sub).is_none() {
                return Err(format!(
                    "the target's stated block over coordinates {block:?} is not positive definite; a stable grasp's compliance always is"
                ));
            }
        }
        Ok(())
    }

    /// The diagonal of W_c over vec(C) (column-major, n_u² entries) for `weights`, zero on
    /// the free entries. `Scaled` weighs entry (i, j) by (s_i s_j)² / ‖S C_des S‖² over the
    /// stated entries, S = diag(s), s_i the model's length scale for angle coordinates and
    /// 1 for lengths (a stiffness target: S⁻¹ K_des S⁻¹, so that K's entries count in
    /// N/mm alike). Errors: a target of zero W-norm.
    pub fn compliance_weights<M: GraspModel + ?Sized>(
        &self,
        m: &M,
        weights: &Weights,
        form: TargetForm,
    ) -> Result<Vec<f64>, String> {
        let n = self.dim();
        if let Weights::Full(_) = weights {
            return Err("a full W_c has no diagonal; see Target::weight_factor".into());
        }
        if let Weights::Entries(e) = weights
            && (e.nrows() != n || e.ncols() != n)
        {
            return Err(format!(
                "the per-entry weights must be {n}×{n} (n_u = {n}), found {}×{}",
                e.nrows(),
                e.ncols()
            ));
        }
        let s = |i: usize| {
            if m.u_is_angle()[i] {
                m.residual_scale()[i]
            } else {
                1.0
            }
        };
        let mut w: Vec<f64> = (0..n * n)
            .map(|k| {
                let (r, c) = (k % n, k / n);
                if !self.stated[(r, c)] {
                    return 0.0;
                }
                match weights {
                    Weights::Scaled if form == TargetForm::Stiffness => (s(r) * s(c)).powi(-2),
                    Weights::Scaled => (s(r) * s(c)).powi(2),
                    Weights::Identity => 1.0,
                    Weights::Entries(e) => e[(r, c)],
                    Weights::Full(_) => 0.0,
                }
            })
            .collect();
        let norm2: f64 = w
            .iter()
            .zip(self.values.iter())
            .map(|(w, c)| w * c * c)
            .sum();
        if !(norm2 > 0.0 && norm2.is_finite()) {
            return Err(format!(
                "the target's stated entries have zero norm in the weighting W_c ({} entries stated); nothing would be regulated",
                self.n_stated()
            ));
        }
        if *weights == Weights::Scaled {
            w.iter_mut().for_each(|x| *x /= norm2);
        }
        Ok(w)
    }
}

impl Target {
    /// The factor R of a full W_c = RᵀR over vec(C) (n_u² × n_u², column-major; the
    /// runtime's `compliance_weight_factor`): with W' the given W_c over the unique
    /// entries with the free ones' rows and columns zeroed, W' = V Λ Vᵀ and R's first m
    /// rows are Λ^{1/2} Vᵀ P, P picking each unique entry's (upper-triangle) position of
    /// vec(C), so ‖R vec E‖² = uᵀ W' u for the unique entries u of E. Also returns |R|
    /// applied to the half-units of the printed digits where known (for the default
    /// tolerance: |e| ≤ δ entry-wise gives ‖R e‖ ≤ ‖|R| δ‖). Errors: the wrong size, or a
    /// target of zero norm in W'.
    pub fn weight_factor(
        &self,
        w: &DMatrix<f64>,
        halves: Option<&PrintedHalves>,
    ) -> Result<(Vec<f64>, Option<f64>), String> {
        let n = self.dim();
        let n2 = n * n;
        let pos = unique_entries(n);
        let m = pos.len();
        if w.nrows() != m || w.ncols() != m {
            return Err(format!(
                "the full W_c must be {m}×{m} (the unique entries of an {n}×{n} compliance), found {}×{}",
                w.nrows(),
                w.ncols()
            ));
        }
        let stated: Vec<bool> = pos.iter().map(|&(i, j)| self.stated[(i, j)]).collect();
        let wp = DMatrix::from_fn(m, m, |a, b| {
            if stated[a] && stated[b] {
                w[(a, b)]
            } else {
                0.0
            }
        });
        let eig = nalgebra::SymmetricEigen::new(wp);
        let mut r = vec![0.0; n2 * n2];
        for k in 0..m {
            let l = eig.eigenvalues[k].max(0.0).sqrt();
            for (a, &(i, j)) in pos.iter().enumerate() {
                r[k + (i + j * n) * n2] = l * eig.eigenvectors[(a, k)];
            }
        }
        let apply = |v: &dyn Fn(usize) -> f64, abs: bool| -> f64 {
            (0..n2)
                .map(|k| {
                    (0..n2)
                        .map(|l| {
                            let x = r[k + l * n2];
                            if abs { x.abs() * v(l) } else { x * v(l) }
                        })
                        .sum::<f64>()
                        .powi(2)
                })
                .sum::<f64>()
                .sqrt()
        };
        let norm = apply(&|l| self.values[l], false);
        if !(norm > 0.0 && norm.is_finite()) {
            return Err(format!(
                "the target's stated entries have zero norm in the weighting W_c ({} entries stated); nothing would be regulated",
                self.n_stated()
            ));
        }
        let tol = halves.and_then(|h| {
            let known = (0..n2).all(|l| !self.stated[l] || h[l].is_some());
            known.then(|| apply(&|l| h[l].unwrap_or(0.0), true) / norm)
        });
        Ok((r, tol))
    }
}

/// Serialized as nested rows with `null` at the free entries.
impl Serialize for Target {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let n = self.dim();
        let mut seq = s.serialize_seq(Some(n))?;
        for r in 0..n {
            let row: Vec<Option<f64>> = (0..n)
                .map(|c| self.stated[(r, c)].then_some(self.values[(r, c)]))
                .collect();
            seq.serialize_element(&row)?;
        }
        seq.end()
    }
}

/// Half a unit of the last printed digit of every entry of a typed target (`None` where
/// not known or free), for [`printed_tolerance`].
pub type PrintedHalves = DMatrix<Option<f64>>;

/// One entry of a typed target: its value (`None`: free) and half a unit of its last
/// printed digit (`None`: not a decimal number, or free).
type Typed = (Option<f64>, Option<f64>);

/// Parse a target as `target` takes it: a JSON file of nested rows (numbers or `null`
/// for a free entry), or the flattening C11,C22,..,C12,C13,.. (diagonal, then the upper
/// triangle by rows; `null` for a free entry). Either covers all n_u coordinates, or,
/// with `block`, the block's coordinates only. Returns the target and the half-units of
/// its printed digits (for the default tolerance).
pub fn parse_typed_target<M: GraspModel + ?Sized>(
    m: &M,
    arg: &str,
    block: TargetBlock,
) -> Result<(Target, PrintedHalves), Error> {
    let n = m.dims().n_u;
    let inside = block.coordinates(m);
    let idx: Vec<usize> = (0..n).filter(|&i| inside[i]).collect();
    let k = idx.len();
    let p = Path::new(arg);
    let (entries, is_file): (DMatrix<Typed>, bool) = if p.exists() {
        (read_rows(p, n, k)?, true)
    } else {
        (flat_entries(arg, n, k)?, false)
    };
    // the entries in the model's n_u coordinates
    let full = entries.nrows() == n;
    let at = |r: usize, c: usize| -> Typed {
        if full {
            entries[(r, c)]
        } else {
            match (
                idx.iter().position(|&i| i == r),
                idx.iter().position(|&i| i == c),
            ) {
                (Some(a), Some(b)) => entries[(a, b)],
                _ => (None, None),
            }
        }
    };
    let values = DMatrix::from_fn(n, n, |r, c| at(r, c).0);
    let halves = DMatrix::from_fn(n, n, |r, c| at(r, c).1);
    let t = Target::from_entries(&values).map_err(|message| {
        if is_file {
            Error::InputFile {
                file: PathBuf::from(arg),
                message,
            }
        } else {
            Error::Usage {
                option: "target".into(),
                message,
            }
        }
    })?;
    Ok((t.restricted(&inside), halves))
}

fn typed(token: &str) -> Option<Typed> {
    let t = token.trim();
    if t == "null" {
        return Some((None, None));
    }
    let v: f64 = t.parse().ok()?;
    Some((Some(v), crate::regulation::half_unit(t)))
}

/// The nested rows of a JSON file, n × n or k × k (the block), as typed tokens.
fn read_rows(p: &Path, n: usize, k: usize) -> Result<DMatrix<Typed>, Error> {
    let bad = |message: String| Error::InputFile {
        file: p.to_path_buf(),
        message,
    };
    // parsed as JSON first (for its error messages), then read again as text for the
    // printed digits of every number
    let v = crate::input::read_json(p)?;
    let rows: Vec<Vec<Option<f64>>> = serde_json::from_value(v).map_err(|e| {
        bad(format!(
            "expected the target matrix as nested rows of numbers (or null for a free entry): {e}"
        ))
    })?;
    let size = rows.len();
    if !(size == n || size == k) || rows.iter().any(|r| r.len() != size) {
        let sizes = if k == n {
            format!("{n}×{n}")
        } else {
            format!("{n}×{n}, or {k}×{k} for the block")
        };
        return Err(bad(format!("the target must be {sizes} (n_u = {n})")));
    }
    let text = std::fs::read_to_string(p).map_err(|e| bad(e.to_string()))?;
    let tokens: Vec<Typed> = text
        .split(|c: char| c.is_whitespace() || "[],".contains(c))
        .filter(|t| !t.is_empty())
        .map(typed)
        .collect::<Option<_>>()
        .unwrap_or_default();
    Ok(DMatrix::from_fn(size, size, |r, c| {
        let value = rows[r][c];
        // the token's half-unit only when the text has exactly the parsed numbers
        let half = if tokens.len() == size * size {
            tokens[r * size + c].1
        } else {
            None
        };
        (value, half.filter(|_| value.is_some()))
    }))
}

/// The flattening (diagonal, then the upper triangle by rows) of an n × n or (block)
/// k × k target.
fn flat_entries(arg: &str, n: usize, k: usize) -> Result<DMatrix<Typed>, Error> {
    let vals: Vec<Typed> = arg
        .split(',')
        .map(|t| {
            typed(t).ok_or_else(|| Error::Usage {
                option: "target".into(),
                message: format!(
                    "`{arg}` is neither a file nor a comma list of numbers (`{}` is not a number or null)",
                    t.trim()
                ),
            })
        })
        .collect::<Result<_, _>>()?;
    let size = if vals.len() == n * (n + 1) / 2 {
        n
    } else if vals.len() == k * (k + 1) / 2 {
        k
    } else {
        let block = if k == n {
            String::new()
        } else {
            format!(", or {} for the block's {k} coordinates", k * (k + 1) / 2)
        };
        return Err(Error::Usage {
            option: "target".into(),
            message: format!(
                "expected {} values (diagonal, then upper triangle by rows) for n_u = {n}{block}, found {}",
                n * (n + 1) / 2,
                vals.len()
            ),
        });
    };
    let mut e = DMatrix::from_element(size, size, (None, None));
    for i in 0..size {
        e[(i, i)] = vals[i];
    }
    let mut j = size;
    for r in 0..size {
        for c in r + 1..size {
            e[(r, c)] = vals[j];
            e[(c, r)] = vals[j];
            j += 1;
        }
    }
    Ok(e)
}

/// The relative compliance residual the target's printed precision cannot resolve, in
/// the weighting `w` (the diagonal of W_c, see [`Target::compliance_weights`]): with δ the
/// half-units of the last printed digit of the stated entries, the true compliance the
/// target was rounded from lies within ‖W^{1/2} vec δ‖ / ‖W^{1/2} vec C_des‖ of it
/// (|e_ij| ≤ δ_ij implies ‖e‖ ≤ ‖δ‖ in any diagonal weighting). `None` when a stated
/// entry's printed digits are not known.
pub fn printed_tolerance(target: &Target, halves: &PrintedHalves, w: &[f64]) -> Option<f64> {
    let (mut num, mut den) = (0.0, 0.0);
    for (k, wk) in w.iter().enumerate() {
        if *wk == 0.0 {
            continue;
        }
        let h = halves[k]?;
        num += wk * h * h;
        den += wk * target.values[k].powi(2);
    }
    (den > 0.0).then(|| (num / den).sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_one_sided_entry_is_mirrored_and_a_conflict_is_found() {
        let mut e = DMatrix::from_element(2, 2, None);
        e[(0, 0)] = Some(2.0);
        e[(0, 1)] = Some(0.5);
        let t = Target::from_entries(&e).expect("target");
        assert!(t.stated[(1, 0)] && t.values[(1, 0)] == 0.5);
        assert!(!t.stated[(1, 1)]);
        assert_eq!(t.n_stated(), 2);
        e[(1, 0)] = Some(0.6);
        let t = Target::from_entries(&e).expect("target");
        assert!(t.check().expect_err("asymmetric").contains("not symmetric"));
    }

    #[test]
    fn the_definite_check_uses_the_fully_stated_block() {
        // [[1, 2, ?], [2, 1, ?], [?, ?, 1]]: the stated 2×2 block is indefinite
        let mut e = DMatrix::from_element(3, 3, None);
        for (r, c, v) in [(0, 0, 1.0), (1, 1, 1.0), (0, 1, 2.0), (2, 2, 1.0)] {
            e[(r, c)] = Some(v);
        }
        let t = Target::from_entries(&e).expect("target");
        assert!(t.check_definite().is_err());
        e[(0, 1)] = Some(0.5);
        let t = Target::from_entries(&e).expect("target");
        assert!(t.check_definite().is_ok());
        let free = Target::from_entries(&DMatrix::from_element(3, 3, None)).expect("target");
        assert!(free.check_definite().is_err());
    }

    #[test]
    fn serialized_free_entries_are_null() {
        let mut e = DMatrix::from_element(2, 2, None);
        e[(0, 0)] = Some(2.0);
        let t = Target::from_entries(&e).expect("target");
        assert_eq!(
            serde_json::to_string(&t).expect("json"),
            "[[2.0,null],[null,null]]"
        );
    }
}

/// A task's directional terms (`--task FILE`, docs/cli.md "Directions and bounds"): a
/// JSON list of objects, each with one of `direction` (`[x, y, z]`, any non-zero vector,
/// normalised; or `"x"`, `"y"`, `"z"`) and `plane_normal` (the same forms), one of
/// `compliance` (an equality), `max` and `min` (bounds; `plane_normal` takes `max` or
/// `min` only), a value V > 0 in the block's compliance unit (mm/N, or rad/(N·mm) for the
/// rotational block), and optionally `"rotational": true` (the rotational block instead
/// of the translational one). Coordinates are those of {A} (u's own).
pub fn read_task<M: GraspModel + ?Sized>(m: &M, file: &Path) -> Result<Vec<TaskTerm>, Error> {
    let v = crate::input::read_json(file)?;
    task_from_value(m, &v, file)
}

/// [`read_task`] on a parsed value; `file` names it in errors.
pub fn task_from_value<M: GraspModel + ?Sized>(
    m: &M,
    v: &serde_json::Value,
    file: &Path,
) -> Result<Vec<TaskTerm>, Error> {
    let bad = |message: String| Error::InputFile {
        file: file.to_path_buf(),
        message,
    };
    let terms = v
        .as_array()
        .ok_or_else(|| bad("expected the task as a JSON list of terms".into()))?;
    if terms.is_empty() {
        return Err(bad("the task has no terms".into()));
    }
    let mut out = Vec::with_capacity(terms.len());
    for (k, t) in terms.iter().enumerate() {
        out.push(task_term(m, t).map_err(|e| bad(format!("term {k}: {e}")))?);
    }
    Ok(out)
}

/// One term of a task ([`read_task`]).
fn task_term<M: GraspModel + ?Sized>(m: &M, t: &serde_json::Value) -> Result<TaskTerm, String> {
    let obj = t
        .as_object()
        .ok_or("expected an object such as {\"direction\": \"z\", \"compliance\": 2.0}")?;
    const KEYS: [&str; 6] = [
        "direction",
        "plane_normal",
        "compliance",
        "max",
        "min",
        "rotational",
    ];
    if let Some(key) = obj.keys().find(|k| !KEYS.contains(&k.as_str())) {
        return Err(format!(
            "unknown key `{key}` (expected direction or plane_normal, compliance, max or min, rotational)"
        ));
    }
    let rotational = match obj.get("rotational") {
        None => false,
        Some(serde_json::Value::Bool(b)) => *b,
        Some(_) => return Err("`rotational` must be true or false".into()),
    };
    let block = if rotational {
        TargetBlock::Rotational
    } else {
        TargetBlock::Translational
    };
    let idx: Vec<usize> = block
        .coordinates(m)
        .iter()
        .enumerate()
        .filter(|&(_, &b)| b)
        .map(|(i, _)| i)
        .collect();
    let k = idx.len();
    if !(1..=3).contains(&k) {
        return Err(format!(
            "the model's {} block has {k} coordinates (1 to 3 needed)",
            if rotational {
                "rotational"
            } else {
                "translational"
            }
        ));
    }
    let (name, axis) = match (obj.get("direction"), obj.get("plane_normal")) {
        (Some(d), None) => ("direction", d),
        (None, Some(n)) => ("plane_normal", n),
        _ => return Err("needs exactly one of `direction` and `plane_normal`".into()),
    };
    let v = task_vector(axis, k).map_err(|e| format!("`{name}`: {e}"))?;
    let bounds: Vec<(&str, &serde_json::Value)> = ["compliance", "max", "min"]
        .iter()
        .filter_map(|&key| obj.get(key).map(|x| (key, x)))
        .collect();
    let [(key, value)] = bounds[..] else {
        return Err("needs exactly one of `compliance`, `max` and `min`".into());
    };
    let value = value
        .as_f64()
        .filter(|x| x.is_finite() && *x > 0.0)
        .ok_or_else(|| format!("`{key}` must be a number > 0 (a compliance)"))?;
    let kind = match key {
        "compliance" => TaskKind::Equal(value),
        "max" => TaskKind::Max(value),
        _ => TaskKind::Min(value),
    };
    let axis = if name == "direction" {
        TaskAxis::Direction(v)
    } else {
        if k != 3 {
            return Err(format!(
                "`plane_normal` needs a 3×3 block (this one is {k}×{k}): use a direction"
            ));
        }
        if key == "compliance" {
            return Err(
                "`plane_normal` takes a bound (`max` or `min`): the largest compliance in a plane is no least-squares term"
                    .into(),
            );
        }
        TaskAxis::PlaneNormal(v)
    };
    let mut b = [0; 3];
    b[..k].copy_from_slice(&idx);
    Ok(TaskTerm {
        block: b,
        block_len: k,
        axis,
        kind,
    })
}

/// A direction of a `k`-coordinate block: `"x"`, `"y"`, `"z"` (the block's first, second,
/// third coordinate) or `k` finite numbers, not all zero; normalised.
fn task_vector(v: &serde_json::Value, k: usize) -> Result<[f64; 3], String> {
    let mut out = [0.0; 3];
    if let Some(s) = v.as_str() {
        let i = ["x", "y", "z"]
            .iter()
            .position(|&a| a == s)
            .filter(|&i| i < k)
            .ok_or_else(|| format!("`{s}` is not one of {}", ["x", "y", "z"][..k].join(", ")))?;
        out[i] = 1.0;
        return Ok(out);
    }
    let a = v
        .as_array()
        .ok_or("expected \"x\", \"y\", \"z\" or a list of numbers")?;
    if a.len() != k {
        return Err(format!(
            "expected {k} numbers (the block's coordinates), found {}",
            a.len()
        ));
    }
    for (i, x) in a.iter().enumerate() {
        out[i] = x
            .as_f64()
            .filter(|x| x.is_finite())
            .ok_or("the entries must be finite numbers")?;
    }
    let l = out.iter().map(|x| x * x).sum::<f64>().sqrt();
    if !(l > 0.0 && l.is_finite()) {
        return Err("the vector is zero".into());
    }
    Ok(out.map(|x| x / l))
}

/// One term of a task at the answer (the `task` list of `regulate --json`, in the task
/// file's order).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TaskOutput {
    /// `compliance` (an equality), `max` or `min` (bounds).
    pub kind: &'static str,
    /// Whether the term is on the rotational block (else the translational one).
    pub rotational: bool,
    /// The unit direction d (block coordinates), for a directional term.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub direction: Option<Vec<f64>>,
    /// The unit plane normal n, for a plane term.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub plane_normal: Option<Vec<f64>>,
    /// An equality's V.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub target: Option<f64>,
    /// A bound's V.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bound: Option<f64>,
    /// dᵀ C_g d, or the plane's largest compliance, at the answer.
    pub achieved: f64,
    /// For a bound: whether it is active (the answer on it, relative slack
    /// (V − value)/V for `max` at most [`TASK_ACTIVE`], or violated).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub active: Option<bool>,
}

/// A bound counts as active when its relative slack is at most this: the relative size
/// at which the regulation itself counts a constraint as active (1e-6 of the bound), far
/// above the accuracy of C_g (≈ 1e-10 relative) and below any compliance a task states.
pub const TASK_ACTIVE: f64 = 1e-6;

/// The terms of `task` evaluated at C_g = `c` (n_u × n_u) of `m`.
pub fn task_output<M: GraspModel + ?Sized>(
    m: &M,
    task: &[TaskTerm],
    c: &DMatrix<f64>,
) -> Vec<TaskOutput> {
    let n = c.nrows();
    task.iter()
        .map(|t| {
            let achieved = t.value(c.as_slice(), n);
            let k = t.block_len;
            let (direction, plane_normal) = match t.axis {
                TaskAxis::Direction(d) => (Some(d[..k].to_vec()), None),
                TaskAxis::PlaneNormal(p) => (None, Some(p[..k].to_vec())),
            };
            let v = t.kind.value();
            // the block's coordinates are all angles or all lengths
            let rotational = m.u_is_angle()[t.block[0]];
            TaskOutput {
                kind: t.kind.name(),
                rotational,
                direction,
                plane_normal,
                target: (!t.is_bound()).then_some(v),
                bound: t.is_bound().then_some(v),
                achieved,
                active: t.is_bound().then(|| t.scaled(achieved) <= TASK_ACTIVE),
            }
        })
        .collect()
}

//! `graspc place` on the command line: its arguments, the shape they name, the budget,
//! the run (search, then the placed model directory written and solved) and the text
//! report. The search itself is [`graspc::place`].

use std::path::{Path, PathBuf};
use std::time::Duration;

use graspc::codegen::Model;
use graspc::codegen::model::Kind;
use graspc::codegen::shape::Shape;
use graspc::errors::Error;
use graspc::place::search::{Search, SearchOptions, search};
use graspc::place::{
    Budget, EXTRA_STARTS, MAX_EVALUATIONS, PLACED_HEADER, PlaceStop, Placement,
    default_evaluations, place, placed_model, planar_dims,
};

/// The command line of `place`.
#[derive(Debug, Clone)]
pub struct PlaceArgs {
    /// Model directory (or a name under models/).
    pub model: String,
    /// `sphere`, `box` or `cylinder`.
    pub object: String,
    /// Sphere/cylinder radius, mm.
    pub radius: Option<f64>,
    /// Box edge lengths, mm.
    pub size: Option<Vec<f64>>,
    /// Cylinder length, mm.
    pub length: Option<f64>,
    /// Object centre in {A}, mm; default: the model's u0 position.
    pub center: Option<Vec<f64>>,
    /// Start from q = 0 (absolute) instead of the model's q0.
    pub from_zero: bool,
    /// Start from these absolute joint values instead of the model's q0.
    pub start: Option<Vec<f64>>,
    /// Output model directory.
    pub out: Option<PathBuf>,
    /// `--free-object`: the object's centre is an unknown too (from `center`).
    pub free_object: bool,
    /// `--max-evaluations`: the evaluation budget (default [`default_evaluations`]).
    pub max_evaluations: Option<usize>,
    /// `--time-limit`: a wall-clock cap on the search, seconds.
    pub time_limit: Option<f64>,
    /// `--top K`: the grasp search, its K best solutions.
    pub top: Option<usize>,
    /// `--pick N`: the solution `-o` writes.
    pub pick: Option<usize>,
    /// `--normal-tolerance RAD`: a pad axis's largest angle from the surface normal.
    pub normal_tolerance: Option<f64>,
    /// `--package-path`: where `package://` mesh names resolve.
    pub package_path: Vec<PathBuf>,
}

/// What `place` answers: the placement (the written one under `--top`), and with `--top`
/// the search's list.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Placed {
    /// The placement.
    #[serde(flatten)]
    pub placement: Placement,
    /// The search, with `--top`.
    #[serde(flatten, skip_serializing_if = "Option::is_none")]
    pub search: Option<Search>,
}

impl Placed {
    /// Whether the answer is a placement: always without `--top` (a failed search is an
    /// error), with it whether the picked solution meets every hard requirement.
    pub fn accepted(&self) -> bool {
        self.search
            .as_ref()
            .is_none_or(|f| f.solutions.first().is_some_and(|s| s.accepted))
    }
}

/// Most solutions `--top` lists (the starts are fewer).
pub const MAX_TOP: usize = 1 + EXTRA_STARTS;

/// Build the shape from the command line.
pub fn shape_from_args(kind: Kind, a: &PlaceArgs) -> Result<Shape, Error> {
    let usage = |m: String| Error::Usage {
        option: "--object".into(),
        message: m,
    };
    let pos = |name: &str, v: Option<f64>| -> Result<f64, Error> {
        match v {
            Some(x) if x.is_finite() && x > 0.0 => Ok(x),
            Some(x) => Err(usage(format!(
                "--{name} must be positive and finite, got {}",
                graspc::num::Num(x)
            ))),
            None => Err(usage(format!("a {} needs --{name} (mm)", a.object))),
        }
    };
    match a.object.as_str() {
        "sphere" => Ok(Shape::Sphere {
            radius: pos("radius", a.radius)?,
        }),
        "cylinder" => Ok(Shape::Cylinder {
            radius: pos("radius", a.radius)?,
            length: match kind {
                Kind::Planar => a
                    .length
                    .map_or(Ok(f64::INFINITY), |l| pos("length", Some(l)))?,
                Kind::Spatial => pos("length", a.length)?,
            },
        }),
        "box" => {
            let want = if kind == Kind::Planar { 2 } else { 3 };
            let s = a
                .size
                .as_ref()
                .ok_or_else(|| usage("a box needs --size a,b[,c] (edge lengths, mm)".into()))?;
            if s.len() != want {
                return Err(usage(format!(
                    "--size needs {want} values for this model, got {}",
                    s.len()
                )));
            }
            let mut size = [f64::INFINITY; 3];
            for (i, x) in s.iter().enumerate() {
                size[i] = pos("size", Some(*x))?;
            }
            Ok(Shape::Box { size })
        }
        other => Err(usage(format!(
            "unknown object `{other}`; use sphere, box or cylinder"
        ))),
    }
}

/// Write the placed model directory `out` ([`graspc::place::placed_model`]) whole:
/// every file goes into a temporary directory beside `out`, which then takes `out`'s
/// place, so a failure on the way leaves the old `out` (or none).
pub fn write_model(
    model: &Model,
    shape: Shape,
    p: &Placement,
    roots: &graspc::geometry::PackageRoots,
    out: &Path,
) -> Result<(), Error> {
    // read before anything is written: OUT_DIR may be the model's own directory
    let files = placed_model(model, shape, p, roots)?;
    write_model_files(&files, out)
}

/// Write a model directory's files ([`graspc::place::PlacedModel`], from `place`,
/// `design-synergy` or `preload`) into `out` whole: every file goes into a temporary
/// directory beside `out`, which then takes `out`'s place, so a failure on the way
/// leaves the old `out` (or none). `out` is checked by [`check_out_dir`].
pub fn write_model_files(files: &graspc::place::PlacedModel, out: &Path) -> Result<(), Error> {
    let mut meshes = Vec::new();
    for (name, from) in &files.copies {
        use std::io::Read;
        let limit = graspc::geometry::mesh::MAX_MESH_BYTES;
        let mut bytes = Vec::new();
        std::fs::File::open(from)
            .and_then(|f| f.take(limit + 1).read_to_end(&mut bytes))
            .map_err(|e| Error::InputFile {
                file: from.clone(),
                message: format!("cannot read the file to copy: {e}"),
            })?;
        if bytes.len() as u64 > limit {
            return Err(Error::InputFile {
                file: from.clone(),
                message: format!("the file to copy is larger than {} MiB", limit >> 20),
            });
        }
        meshes.push((name, bytes));
    }
    check_out_dir(out)?;
    let w = crate::output::write_error;
    let dir = crate::output::AtomicDir::create(out).map_err(w)?;
    dir.write_file("model.toml", files.model_toml.as_bytes())
        .map_err(w)?;
    dir.write_file(&files.urdf_name, files.urdf.as_bytes())
        .map_err(w)?;
    for (name, bytes) in &meshes {
        dir.write_file(name, bytes).map_err(w)?;
    }
    dir.commit().map_err(w)
}

/// Check `-o OUT_DIR` before any work: `-` is a usage error; a path that is (or links
/// to) anything but a directory is an `output` error; an existing directory is replaced
/// whole only when it is empty or is an earlier `place` output (its `model.toml` begins
/// with the placed header), so that `place` never deletes a model directory or any
/// other files it did not write.
pub fn check_out_dir(out: &Path) -> Result<(), Error> {
    if crate::output::is_stdout(out) {
        return Err(Error::Usage {
            option: "-o".into(),
            message: "`-` (standard output) cannot take the placed model, a directory: give a directory path".into(),
        });
    }
    let (dir, exists) = crate::output::directory_target(out).map_err(crate::output::write_error)?;
    if !exists {
        return Ok(());
    }
    let refuse = |why: String| {
        crate::output::write_error(crate::output::WriteError {
            file: out.to_path_buf(),
            source: std::io::Error::new(std::io::ErrorKind::InvalidInput, why),
        })
    };
    let mut entries = std::fs::read_dir(&dir).map_err(|source| {
        crate::output::write_error(crate::output::WriteError {
            file: out.to_path_buf(),
            source,
        })
    })?;
    if entries.next().is_none() {
        return Ok(());
    }
    let first_line = std::fs::File::open(dir.join("model.toml"))
        .ok()
        .and_then(|f| {
            use std::io::{BufRead as _, Read as _};
            let mut line = String::new();
            // one line, at most 256 bytes: the header is shorter
            std::io::BufReader::new(f)
                .take(256)
                .read_line(&mut line)
                .ok()?;
            Some(line)
        });
    if first_line.is_some_and(|l| {
        l.starts_with(PLACED_HEADER) || l.starts_with(graspc::place::WRITTEN_HEADER)
    }) {
        Ok(())
    } else {
        Err(refuse(
            "the directory exists and is not an earlier graspc output (no model.toml beginning `# Placed by` or `# Written by`); it would be replaced whole, so give a new or empty directory".into(),
        ))
    }
}

/// The search's budget from `--max-evaluations` and `--time-limit`.
pub fn budget_from_args(model: &Model, a: &PlaceArgs) -> Result<Budget, Error> {
    let evaluations = match a.max_evaluations {
        None => default_evaluations(model),
        Some(n) if (1..=MAX_EVALUATIONS).contains(&n) => n,
        Some(n) => {
            return Err(Error::Usage {
                option: "--max-evaluations".into(),
                message: format!("{n} is outside 1 to {MAX_EVALUATIONS}"),
            });
        }
    };
    // at most a day: Duration::from_secs_f64 refuses what does not fit, and a batch job
    // has its own wall-clock limit far below
    const MAX_SECONDS: f64 = 86_400.0;
    let time_limit = match a.time_limit {
        None => None,
        Some(t) if t > 0.0 && t <= MAX_SECONDS => Some(Duration::from_secs_f64(t)),
        Some(t) => {
            return Err(Error::Usage {
                option: "--time-limit".into(),
                message: format!("{t} s is not a time limit: give seconds in (0, {MAX_SECONDS}]"),
            });
        }
    };
    Ok(Budget {
        evaluations,
        time_limit,
    })
}

/// Refuse, before any search, an object more than [`UNIT_RATIO`] times smaller or larger
/// than the hand (`--allow-units` accepts it): the signature of a length in metres
/// (`--radius 0.03` for a 30 mm ball), which no placement can fix.
///
/// [`UNIT_RATIO`]: graspc_codegen::model::UNIT_RATIO
fn check_object_size(model: &Model, shape: &Shape, a: &PlaceArgs) -> Result<(), Error> {
    use graspc_codegen::model::UNIT_RATIO;
    let hand = model.hand_size();
    let object = shape.extent(model.kind);
    let off = object * UNIT_RATIO < hand || object > UNIT_RATIO * hand;
    if hand <= 1e-9 || !off || crate::models::options().allow_units {
        return Ok(());
    }
    Err(Error::Usage {
        option: if a.radius.is_some() {
            "--radius"
        } else {
            "--size"
        }
        .into(),
        message: format!(
            "the object measures {} mm from its centre and the hand {} mm from {{A}}: they differ by more than a factor of {UNIT_RATIO}, the signature of a unit mistake (place's lengths are mm: a 30 mm ball is `--radius 30`; --allow-units accepts it)",
            graspc::num::Num(round_sig4(object)),
            graspc::num::Num(round_sig4(hand)),
        ),
    })
}

/// Run `place` from the command line.
pub fn run(a: &PlaceArgs) -> Result<Placed, Error> {
    let model = crate::models::load_model(&a.model)?;
    let shape = shape_from_args(model.kind, a)?;
    check_object_size(&model, &shape, a)?;
    let nd = planar_dims(model.kind);
    let center = match &a.center {
        Some(c) if c.len() == nd && c.iter().all(|x| x.is_finite()) => c.clone(),
        Some(c) => {
            return Err(Error::Usage {
                option: "--center".into(),
                message: format!(
                    "needs {nd} finite values (mm), got {}",
                    graspc::num::Nums(c)
                ),
            });
        }
        None => model.u0[..nd].to_vec(),
    };
    let start = match (&a.start, a.from_zero) {
        (Some(s), _) if s.len() == model.n_q() && s.iter().all(|x| x.is_finite()) => s.clone(),
        (Some(s), _) => {
            return Err(Error::Usage {
                option: "--start".into(),
                message: format!(
                    "needs {} finite joint values (rad, mm), got {}",
                    model.n_q(),
                    s.len()
                ),
            });
        }
        (None, true) => vec![0.0; model.n_q()],
        (None, false) => model.q0.clone(),
    };
    // the output directory is checked before the (long) placement
    if let Some(out) = &a.out {
        check_out_dir(out)?;
        let name = out.file_name().and_then(|n| n.to_str()).unwrap_or_default();
        if !graspc_codegen::model::is_model_name(name) {
            return Err(Error::Usage {
                option: "-o".into(),
                message: format!(
                    "the output directory's name {name:?} names the model: it must not be empty nor contain control characters"
                ),
            });
        }
    }
    let budget = budget_from_args(&model, a)?;
    let (mut p, found) = match a.top {
        None => (
            place(&model, shape, &center, &start, a.free_object, budget)?,
            None,
        ),
        Some(k) => {
            let usage = |option: &str, message: String| Error::Usage {
                option: option.into(),
                message,
            };
            if !(1..=MAX_TOP).contains(&k) {
                return Err(usage(
                    "--top",
                    format!("{k} is outside 1 to {MAX_TOP} (the search has {MAX_TOP} starts)"),
                ));
            }
            let pick = a.pick.unwrap_or(1);
            if !(1..=k).contains(&pick) {
                return Err(usage("--pick", format!("{pick} is outside 1 to --top {k}")));
            }
            let roots = graspc::geometry::PackageRoots::new(&model.urdf_file, &a.package_path);
            let geometry =
                graspc::geometry::read(&model, &roots, graspc::geometry::Elements::Collision)?;
            let normal_tolerance = match a.normal_tolerance {
                None => graspc::place::search::DEFAULT_NORMAL_TOLERANCE,
                Some(t) if t.is_finite() && t > 0.0 && t < std::f64::consts::FRAC_PI_2 => t,
                Some(t) => {
                    return Err(usage(
                        "--normal-tolerance",
                        format!("{t} is not an angle in (0, π/2) rad"),
                    ));
                }
            };
            let opts = SearchOptions {
                top: k,
                geometry: (!geometry.shapes.is_empty()).then_some(geometry),
                normal_tolerance,
            };
            let found = search(&model, shape, &center, &start, a.free_object, budget, &opts)?;
            for w in &found.warnings {
                crate::note!("graspc: warning: {w}");
            }
            let Some(chosen) = found.solutions.get(pick - 1) else {
                return Err(Error::Placement {
                    contact: String::new(),
                    stop_reason: found.stop.as_str(),
                    message: format!(
                        "no placement found from {} starts ({} distinct solutions, {} listed): ask for fewer with --pick",
                        found.starts,
                        found.distinct,
                        found.solutions.len()
                    ),
                });
            };
            // without -o the list is the answer, accepted or not (the exit status says
            // which); a model is written only from an accepted solution
            if !chosen.accepted && a.out.is_some() {
                return Err(Error::Placement {
                    contact: String::new(),
                    stop_reason: found.stop.as_str(),
                    message: format!(
                        "no accepted placement from {} starts ({} distinct solutions): solution {pick}: {}",
                        found.starts,
                        found.distinct,
                        chosen.rejected_because.join("; ")
                    ),
                });
            }
            (chosen.placement.clone(), Some(found))
        }
    };
    if let Some(out) = &a.out {
        let roots = graspc::geometry::PackageRoots::new(&model.urdf_file, &a.package_path);
        write_model(&model, shape, &p, &roots, out)?;
        p.out_dir = Some(out.display().to_string());
        let job = graspc::api::ComplianceJob(graspc::api::Inputs {
            kq: None,
            sigma: None,
            w: None,
        });
        let solved = crate::models::with_model(&out.display().to_string(), job)?;
        p.solves = Some(solved.is_ok());
    }
    Ok(Placed {
        placement: p,
        search: found,
    })
}

/// A text report.
pub fn table(placed: &Placed) -> String {
    use std::fmt::Write as _;
    let p = &placed.placement;
    let mut s = String::new();
    if let Some(f) = &placed.search {
        let _ = writeln!(
            s,
            "search: {} distinct solutions from {} starts ({} link pairs checked); the best {}:",
            f.distinct,
            f.starts,
            f.checked_link_pairs,
            f.solutions.len()
        );
        let _ = writeln!(
            s,
            "  rank  accepted  score     ε        posture  margin  min clearance (mm)"
        );
        for x in &f.solutions {
            let _ = writeln!(
                s,
                "  {:<4}  {:<8}  {:+.4}  {:.4}  {:.4}   {:.4}  {}",
                x.rank,
                if x.accepted { "yes" } else { "no" },
                x.score,
                x.score_terms.epsilon,
                x.score_terms.posture,
                x.score_terms.limit_margin,
                x.min_clearance.map_or("-".into(), |c| format!("{c:.3}"))
            );
            for r in &x.rejected_because {
                let _ = writeln!(s, "        {r}");
            }
        }
    }
    let _ = writeln!(
        s,
        "placed: largest surface distance {:.3e} mm, largest normal error {:.3e} rad ({} evaluations, {})",
        p.max_surface_distance, p.max_normal_error, p.evaluations, p.termination
    );
    if p.stop != PlaceStop::Finished {
        let budget = Budget {
            evaluations: p.max_evaluations,
            time_limit: p.time_limit.map(Duration::from_secs_f64),
        };
        let _ = writeln!(
            s,
            "stopped: {} (stop: {})",
            crate::flags::in_message(&p.stop.describe(&budget)),
            p.stop.as_str()
        );
    }
    let _ = writeln!(s, "q0 = {:?}", p.q0);
    let _ = writeln!(s, "u0 = {:?}", p.u0);
    for c in &p.contacts {
        let _ = writeln!(
            s,
            "  {:<12} surface distance {:+.3e} mm  normal error {}  penetration {:.3e} mm",
            c.name,
            c.surface_distance,
            c.normal_error
                .map_or("-".into(), |e| format!("{e:.3e} rad")),
            c.penetration
        );
    }
    if let Some(d) = &p.out_dir {
        let _ = writeln!(
            s,
            "wrote {d} (its equilibrium {})",
            if p.solves == Some(true) {
                "solves"
            } else {
                "does NOT solve"
            }
        );
    }
    s
}

/// A length for a message, rounded to 0.1 µm (as the model's messages show lengths).
fn round_sig4(x: f64) -> f64 {
    (x * 1e4).round() / 1e4
}

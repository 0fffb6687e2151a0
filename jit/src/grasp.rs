//! A grasp model's kernels, compiled once per process and shared.

use std::collections::VecDeque;
use std::sync::{Arc, Mutex, OnceLock};
use std::time::Duration;

use graspc_codegen::Interpreted;
use graspc_codegen::expr::{Operand, Tape, TapeOp};
use sha2::{Digest, Sha256};

use crate::JitError;
use crate::program::{Function, Program, Segments};

// the functions of a model's program, in this order
const RESIDUAL: usize = 0;
const KERNEL: usize = 1;
const DIRECTIONAL: usize = 2;
const RESIDUAL_ORIGIN: usize = 3;
const KERNEL_ORIGIN: usize = 4;

/// How many compiled models a process keeps ([`GraspKernels::for_model`]); the oldest is
/// dropped from the cache first (models still in use keep their code alive).
pub const CACHE_CAPACITY: usize = 32;

/// A model's E (eq. 17), fused kernel (E with Φ_d*, Φ_i*: eqs. 29, 32) and directional
/// derivative of Φ*, as native code: the [`graspc_codegen::Interpreted`] tapes compiled
/// by Cranelift. Dense matrices are column-major (nalgebra's storage: entry (r, c) at
/// `c·n_d + r`); only the structural non-zeros ([`GraspKernels::pattern`]) are written,
/// the storage rule of the generated `evaluate`.
#[derive(Debug)]
pub struct GraspKernels {
    program: Program,
    n_d: usize,
    n_i: usize,
    chart_len: usize,
    /// φ_d's indices of ω (spatial models): the chart-origin copies run where all are 0.
    omega: Option<[usize; 3]>,
    d_rows: Vec<u16>,
    d_cols: Vec<u16>,
    i_rows: Vec<u16>,
    i_cols: Vec<u16>,
    hash: String,
}

type Cache = Mutex<VecDeque<(String, Arc<GraspKernels>)>>;

fn cache() -> &'static Cache {
    static CACHE: OnceLock<Cache> = OnceLock::new();
    CACHE.get_or_init(|| Mutex::new(VecDeque::new()))
}

impl GraspKernels {
    /// The compiled kernels of `interp`'s model: from this process's cache when tapes
    /// with the same hash were compiled before (`true`), else compiled now (`false`;
    /// [`GraspKernels::compile_time`] says how long it took).
    pub fn for_model(interp: &Interpreted) -> Result<(Arc<GraspKernels>, bool), JitError> {
        let tapes = Tapes::new(interp);
        let hash = tapes.hash();
        if let Some(k) = cache()
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .iter()
            .find(|(h, _)| *h == hash)
            .map(|(_, k)| Arc::clone(k))
        {
            return Ok((k, true));
        }
        let k = Arc::new(Self::compile(interp, &tapes, hash.clone())?);
        let mut c = cache().lock().unwrap_or_else(|e| e.into_inner());
        if c.len() >= CACHE_CAPACITY {
            c.pop_front();
        }
        c.push_back((hash, Arc::clone(&k)));
        Ok((k, false))
    }

    /// Compile `interp`'s kernels without the cache.
    pub fn new(interp: &Interpreted) -> Result<GraspKernels, JitError> {
        let tapes = Tapes::new(interp);
        let hash = tapes.hash();
        Self::compile(interp, &tapes, hash)
    }

    fn compile(interp: &Interpreted, t: &Tapes, hash: String) -> Result<GraspKernels, JitError> {
        let sys = &interp.system;
        let (n_d, n_i) = (sys.sizes.n_d(), sys.sizes.n_i());
        let chart_len = sys.chart_len();
        if n_d.max(n_i) > usize::from(u16::MAX) {
            return Err(JitError::Layout {
                function: "kernel".into(),
                reason: format!("n_d = {n_d}, n_i = {n_i}: the pattern's indices are 16-bit"),
            });
        }
        let phi = Segments(vec![n_d, n_i, chart_len]);
        let dir_in = Segments(vec![n_d, n_i, chart_len, n_d, n_i]);
        let e_out = Segments(vec![n_d]);
        let kernel_out = Segments(vec![n_d, n_d * n_d, n_d * n_i]);
        let jac_out = Segments(vec![n_d * n_d, n_d * n_i]);
        let res_dest: Vec<(usize, usize)> = (0..n_d).map(|r| (0, r)).collect();
        let jac = |first: usize| -> Vec<(usize, usize)> {
            let d = sys.phi_d_star.iter().map(|&(r, c, _)| (first, c * n_d + r));
            let i = sys
                .phi_i_star
                .iter()
                .map(|&(r, c, _)| (first + 1, c * n_d + r));
            d.chain(i).collect()
        };
        let mut kernel_dest = res_dest.clone();
        kernel_dest.extend(jac(1));
        let dir_dest = jac(0);
        let mut functions = vec![
            Function {
                name: "residual",
                tape: &t.residual,
                inputs: &phi,
                outputs: &e_out,
                dest: &res_dest,
            },
            Function {
                name: "kernel",
                tape: &t.kernel,
                inputs: &phi,
                outputs: &kernel_out,
                dest: &kernel_dest,
            },
            Function {
                name: "kernel_directional",
                tape: interp.directional_tape(),
                inputs: &dir_in,
                outputs: &jac_out,
                dest: &dir_dest,
            },
        ];
        if let Some((res, ker)) = &t.origin {
            functions.push(Function {
                name: "residual_origin",
                tape: res,
                inputs: &phi,
                outputs: &e_out,
                dest: &res_dest,
            });
            functions.push(Function {
                name: "kernel_origin",
                tape: ker,
                inputs: &phi,
                outputs: &kernel_out,
                dest: &kernel_dest,
            });
        }
        let program = Program::compile(&functions)?;
        // below u16::MAX: checked above
        let narrow = |v: usize| v as u16;
        Ok(GraspKernels {
            program,
            n_d,
            n_i,
            chart_len,
            omega: sys.at_origin.as_ref().map(|o| o.omega),
            d_rows: sys.phi_d_star.iter().map(|x| narrow(x.0)).collect(),
            d_cols: sys.phi_d_star.iter().map(|x| narrow(x.1)).collect(),
            i_rows: sys.phi_i_star.iter().map(|x| narrow(x.0)).collect(),
            i_cols: sys.phi_i_star.iter().map(|x| narrow(x.1)).collect(),
            hash,
        })
    }

    /// How long compiling took (the first [`GraspKernels::for_model`] of these tapes).
    pub fn compile_time(&self) -> Duration {
        self.program.compile_time()
    }

    /// The SHA-256 of the tapes compiled (hex): the cache's key.
    pub fn hash(&self) -> &str {
        &self.hash
    }

    /// The structural non-zeros (rows of E, columns of φ_d) of Φ_d*, then (rows,
    /// columns of φ_i) of Φ_i*: the entries the kernels write.
    pub fn pattern(&self) -> [&[u16]; 4] {
        [&self.d_rows, &self.d_cols, &self.i_rows, &self.i_cols]
    }

    fn at_origin(&self, phi_d: &[f64]) -> bool {
        self.omega
            .is_some_and(|w| w.iter().all(|&k| phi_d[k] == 0.0))
    }

    /// E(φ) into `e` (n_d), at the chart `chart` (its first
    /// [`graspc_codegen::GraspSystem::chart_len`] parameters).
    pub fn residual(&self, phi_d: &[f64], phi_i: &[f64], chart: &[f64], e: &mut [f64]) {
        let f = if self.at_origin(phi_d) {
            RESIDUAL_ORIGIN
        } else {
            RESIDUAL
        };
        self.program
            .call(f, [phi_d, phi_i, &chart[..self.chart_len]], [e])
    }

    /// E into `e` and the non-zeros of Φ_d* (n_d × n_d) and Φ_i* (n_d × n_i) into the
    /// dense column-major `jd` and `ji`, one evaluation (the generated `kernel`); at the
    /// chart origin of a spatial model, its copy with ω = 0 substituted.
    pub fn kernel(
        &self,
        phi_d: &[f64],
        phi_i: &[f64],
        chart: &[f64],
        e: &mut [f64],
        jd: &mut [f64],
        ji: &mut [f64],
    ) {
        let f = if self.at_origin(phi_d) {
            KERNEL_ORIGIN
        } else {
            KERNEL
        };
        self.program
            .call(f, [phi_d, phi_i, &chart[..self.chart_len]], [e, jd, ji])
    }

    /// The directional derivatives DΦ_d*[v] and DΦ_i*[v] along v = (v_d, v_i), the
    /// non-zeros into the dense column-major `jd` and `ji` (the generated
    /// `kernel_directional`).
    #[allow(clippy::too_many_arguments)]
    pub fn directional(
        &self,
        phi_d: &[f64],
        phi_i: &[f64],
        chart: &[f64],
        v_d: &[f64],
        v_i: &[f64],
        jd: &mut [f64],
        ji: &mut [f64],
    ) {
        let c = &chart[..self.chart_len];
        self.program
            .call(DIRECTIONAL, [phi_d, phi_i, c, v_d, v_i], [jd, ji])
    }

    /// n_d and n_i.
    pub fn sizes(&self) -> (usize, usize) {
        (self.n_d, self.n_i)
    }
}

/// The tapes compiled for a model (the directional one is the interpreter's own).
struct Tapes<'a> {
    interp: &'a Interpreted,
    residual: Tape,
    kernel: Tape,
    /// E and the fused kernel at ω = 0 (spatial models).
    origin: Option<(Tape, Tape)>,
}

impl<'a> Tapes<'a> {
    fn new(interp: &'a Interpreted) -> Self {
        let sys = &interp.system;
        let g = &sys.graph;
        let fused = |res: &[graspc_codegen::expr::Id],
                     d: &mut dyn Iterator<Item = graspc_codegen::expr::Id>,
                     i: &mut dyn Iterator<Item = graspc_codegen::expr::Id>| {
            let mut ids = res.to_vec();
            ids.extend(d);
            ids.extend(i);
            g.tape(&ids)
        };
        let kernel = fused(
            &sys.residual,
            &mut sys.phi_d_star.iter().map(|x| x.2),
            &mut sys.phi_i_star.iter().map(|x| x.2),
        );
        let origin = sys.at_origin.as_ref().map(|o| {
            (
                g.tape(&o.residual),
                fused(
                    &o.residual,
                    &mut o.phi_d_star.iter().copied(),
                    &mut o.phi_i_star.iter().copied(),
                ),
            )
        });
        Tapes {
            interp,
            residual: g.tape(&sys.residual),
            kernel,
            origin,
        }
    }

    /// SHA-256 over every tape and the model's sizes and patterns (what the compiled
    /// code depends on).
    fn hash(&self) -> String {
        let mut h = Sha256::new();
        let sys = &self.interp.system;
        for n in [sys.sizes.n_d(), sys.sizes.n_i(), sys.chart_len()] {
            h.update((n as u64).to_le_bytes());
        }
        for &(r, c, _) in sys.phi_d_star.iter().chain(&sys.phi_i_star) {
            h.update((r as u64).to_le_bytes());
            h.update((c as u64).to_le_bytes());
        }
        let mut tapes = vec![&self.residual, &self.kernel, self.interp.directional_tape()];
        if let Some((a, b)) = &self.origin {
            tapes.extend([a, b]);
        }
        for t in tapes {
            hash_tape(&mut h, t);
        }
        h.finalize().iter().map(|b| format!("{b:02x}")).collect()
    }
}

fn hash_tape(h: &mut Sha256, t: &Tape) {
    let operand = |h: &mut Sha256, o: Operand| match o {
        Operand::Const(c) => {
            h.update([0]);
            h.update(c.to_bits().to_le_bytes());
        }
        Operand::Var(i) => {
            h.update([1]);
            h.update((i as u64).to_le_bytes());
        }
        Operand::Slot(s) => {
            h.update([2]);
            h.update((s as u64).to_le_bytes());
        }
    };
    h.update((t.n_vars() as u64).to_le_bytes());
    h.update((t.ops().len() as u64).to_le_bytes());
    for op in t.ops() {
        match *op {
            TapeOp::Add(a, b) => {
                h.update([10]);
                operand(h, a);
                operand(h, b);
            }
            TapeOp::Mul(a, b) => {
                h.update([11]);
                operand(h, a);
                operand(h, b);
            }
            TapeOp::Neg(a) => {
                h.update([12]);
                operand(h, a);
            }
            TapeOp::Sin(a) => {
                h.update([13]);
                operand(h, a);
            }
            TapeOp::Cos(a) => {
                h.update([14]);
                operand(h, a);
            }
        }
    }
    h.update((t.outputs().len() as u64).to_le_bytes());
    for &o in t.outputs() {
        operand(h, o);
    }
}

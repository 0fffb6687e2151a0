//! CasADi's generated C for the shipped models, callable from Rust for the benchmarks
//! (`benches/kernel.rs`): each model's E, Φ_d*, Φ_i* as three functions, as one fused
//! function, and as one fused function at the chart origin ω = 0 (spatial models: the
//! rotation coordinates replaced by 0 after the differentiation, graspc's kernel's
//! specialisation), compiled by this crate's build script with `-O3 -march=native`.
#![deny(missing_docs)]

/// A CasADi-generated C function: its entry points.
#[derive(Clone, Copy)]
pub struct Raw {
    /// The C name.
    pub name: &'static str,
    /// `int f(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem)`.
    pub eval: unsafe extern "C" fn(
        *const *const f64,
        *const *mut f64,
        *mut i64,
        *mut f64,
        core::ffi::c_int,
    ) -> core::ffi::c_int,
    /// `int f_work(casadi_int* sz_arg, casadi_int* sz_res, casadi_int* sz_iw, casadi_int* sz_w)`.
    pub work: unsafe extern "C" fn(*mut i64, *mut i64, *mut i64, *mut i64) -> core::ffi::c_int,
    /// `const casadi_int* f_sparsity_out(casadi_int i)`.
    pub sparsity_out: unsafe extern "C" fn(i64) -> *const i64,
    /// `casadi_int f_n_out(void)`.
    pub n_out: unsafe extern "C" fn() -> i64,
}

include!(concat!(env!("OUT_DIR"), "/casadi.rs"));

/// A CasADi function with its work arrays and output buffers allocated once, so that a
/// call allocates nothing.
pub struct Function {
    raw: Raw,
    arg: Vec<*const f64>,
    res: Vec<*mut f64>,
    iw: Vec<i64>,
    w: Vec<f64>,
    outputs: Vec<Vec<f64>>,
}

impl Function {
    /// Prepares `raw` (sizes from its `_work` and `_sparsity_out` functions).
    pub fn new(raw: Raw) -> Self {
        let (mut sa, mut sr, mut si, mut sw) = (0i64, 0i64, 0i64, 0i64);
        // SAFETY: CasADi's generated `_work` writes four integers through valid pointers.
        let rc = unsafe { (raw.work)(&mut sa, &mut sr, &mut si, &mut sw) };
        assert_eq!(rc, 0, "{}_work failed", raw.name);
        // SAFETY: `_n_out` takes nothing; `_sparsity_out(i)` for i < n_out returns a
        // pointer to the static [nrow, ncol, colind[ncol + 1], row[nnz]] array.
        let n_out = unsafe { (raw.n_out)() } as usize;
        let outputs: Vec<Vec<f64>> = (0..n_out)
            .map(|i| {
                // CasADi's compact form: [nrow, ncol, 1] for a dense matrix (colind[0]
                // of a sparse one is 0)
                let nnz = unsafe {
                    let sp = (raw.sparsity_out)(i as i64);
                    let (nrow, ncol) = (*sp as usize, *sp.add(1) as usize);
                    if *sp.add(2) == 1 {
                        nrow * ncol
                    } else {
                        *sp.add(2 + ncol) as usize
                    }
                };
                vec![0.0; nnz]
            })
            .collect();
        Function {
            raw,
            arg: vec![core::ptr::null(); sa.max(3) as usize],
            res: vec![core::ptr::null_mut(); sr.max(n_out as i64) as usize],
            iw: vec![0; si.max(1) as usize],
            w: vec![0.0; sw.max(1) as usize],
            outputs,
        }
    }

    /// Evaluates at (φ_d, φ_i, chart); the outputs' structural non-zeros (CasADi's
    /// column-compressed order) are then in [`Function::outputs`].
    pub fn call(&mut self, phi_d: &[f64], phi_i: &[f64], chart: &[f64]) {
        self.arg[0] = phi_d.as_ptr();
        self.arg[1] = phi_i.as_ptr();
        self.arg[2] = chart.as_ptr();
        for (r, o) in self.res.iter_mut().zip(self.outputs.iter_mut()) {
            *r = o.as_mut_ptr();
        }
        // SAFETY: the argument, result and work arrays have the sizes the function's
        // `_work` asked for; inputs have the model's sizes (the caller's contract) and the
        // output buffers the sizes of its sparsity patterns.
        let rc = unsafe {
            (self.raw.eval)(
                self.arg.as_ptr(),
                self.res.as_ptr(),
                self.iw.as_mut_ptr(),
                self.w.as_mut_ptr(),
                0,
            )
        };
        debug_assert_eq!(rc, 0);
    }

    /// The outputs of the last call (structural non-zeros).
    pub fn outputs(&self) -> &[Vec<f64>] {
        &self.outputs
    }
}

/// The CasADi C of model `name`: E, Φ_d*, Φ_i* as three functions and the fused one, or
/// `None` when its C was not found at build time (see [`MISSING`]).
pub fn model(name: &str) -> Option<([Function; 3], Function)> {
    let (_, raw) = AVAILABLE.iter().find(|(n, _)| *n == name)?;
    Some((
        [
            Function::new(raw[0]),
            Function::new(raw[1]),
            Function::new(raw[2]),
        ],
        Function::new(raw[3]),
    ))
}

/// CasADi's fused function of model `name` at the chart origin ω = 0 (for planar models
/// the fused function itself), or `None` when its C was not found at build time.
pub fn fused_at_origin(name: &str) -> Option<Function> {
    let (_, raw) = AVAILABLE.iter().find(|(n, _)| *n == name)?;
    Some(Function::new(raw[4]))
}

//! Models that were not compiled in: the codegen interpreter evaluates the same graph the
//! generator would emit, behind the same [`GraspModel`] trait (dynamic sizes). With the
//! `jit` feature, [`InterpretedModel::with_jit`] compiles the tapes to machine code
//! (`graspc-jit`, docs/design.md "The just-in-time path"): E, the fused kernel and the
//! directional derivative then run natively, everything else stays on the tapes.

use std::cell::RefCell;
use std::path::Path;

use graspc_codegen::{Interpreted, ModelError};
use graspc_runtime::chart::MAX_UNILATERAL;
use graspc_runtime::{Chart, Dims, GraspModel};

use crate::api::Evaluation;
use nalgebra::{DMatrix, DVector, Dyn};

/// A model evaluated by the interpreter.
#[derive(Debug)]
pub struct InterpretedModel {
    interp: Interpreted,
    phi: RefCell<Vec<f64>>,
    work: RefCell<Vec<f64>>,
    /// φ, the chart and a direction: the input of the directional derivative.
    dir_vars: RefCell<Vec<f64>>,
    u_is_angle: Vec<bool>,
    /// Per contact: offset in f, and the directions of all components (f order).
    offsets: Vec<usize>,
    directions: Vec<u8>,
    /// The compiled kernels, when attached ([`InterpretedModel::with_jit`]).
    #[cfg(feature = "jit")]
    jit: Option<std::sync::Arc<graspc_jit::GraspKernels>>,
}

impl InterpretedModel {
    /// Load the model directory `dir` and compile its tapes.
    pub fn load(dir: &Path) -> Result<Self, ModelError> {
        let sys = graspc_codegen::build_system(dir)?;
        Ok(Self::from_interpreted(Interpreted::new(sys)))
    }

    /// Wrap compiled tapes.
    pub fn from_interpreted(interp: Interpreted) -> Self {
        let sz = interp.system.sizes;
        let kind = interp.system.model.kind;
        let mut offsets = Vec::new();
        let mut directions = Vec::new();
        for c in &interp.system.model.contacts {
            offsets.push(directions.len());
            directions.extend(c.selection.iter().map(|&d| d as u8));
        }
        InterpretedModel {
            offsets,
            directions,
            phi: RefCell::new(vec![0.0; sz.n_phi() + interp.system.chart_len()]),
            work: RefCell::new(Vec::new()),
            dir_vars: RefCell::new(Vec::new()),
            u_is_angle: (0..sz.n_u).map(|i| kind.u_is_angle(i)).collect(),
            interp,
            #[cfg(feature = "jit")]
            jit: None,
        }
    }

    /// This model with its tapes compiled to machine code (from this process's cache
    /// when the same tapes were compiled before: [`graspc_jit::GraspKernels::for_model`]).
    /// An error leaves the caller the interpreter (`self` is consumed; reload or keep a
    /// clone to fall back).
    #[cfg(feature = "jit")]
    pub fn with_jit(self) -> Result<Self, graspc_jit::JitError> {
        let (k, _) = graspc_jit::GraspKernels::for_model(&self.interp)?;
        Ok(self.with_kernels(k))
    }

    /// This model with the compiled kernels `k` attached (compiled from this model's
    /// tapes: [`graspc_jit::GraspKernels::for_model`] of [`InterpretedModel::interpreted`]).
    #[cfg(feature = "jit")]
    pub fn with_kernels(mut self, k: std::sync::Arc<graspc_jit::GraspKernels>) -> Self {
        self.jit = Some(k);
        self
    }

    /// The compiled kernels, when attached.
    #[cfg(feature = "jit")]
    pub fn kernels(&self) -> Option<&graspc_jit::GraspKernels> {
        self.jit.as_deref()
    }

    /// Which implementation runs the kernels: [`Evaluation::Jit`] with compiled kernels
    /// attached, else [`Evaluation::Interpreted`].
    pub fn evaluation(&self) -> Evaluation {
        #[cfg(feature = "jit")]
        if self.jit.is_some() {
            return Evaluation::Jit;
        }
        Evaluation::Interpreted
    }

    /// The model for a directory loaded at run time: compiled to machine code with the
    /// `jit` feature (a compiler failure is passed to `warn`, and the interpreter runs),
    /// else the interpreter.
    pub fn fastest(self, warn: &mut dyn FnMut(&str)) -> Self {
        #[cfg(feature = "jit")]
        {
            match graspc_jit::GraspKernels::for_model(&self.interp) {
                Ok((k, _)) => return self.with_kernels(k),
                Err(e) => warn(&format!("{e}; the model runs in the interpreter")),
            }
        }
        #[cfg(not(feature = "jit"))]
        let _ = warn;
        self
    }

    /// The interpreter (graph, model, tapes).
    pub fn interpreted(&self) -> &Interpreted {
        &self.interp
    }

    fn with_phi<R>(
        &self,
        chart: &Chart,
        phi_d: &DVector<f64>,
        phi_i: &DVector<f64>,
        f: impl FnOnce(&[f64], &mut Vec<f64>) -> R,
    ) -> R {
        let mut phi = self.phi.borrow_mut();
        phi.clear();
        phi.extend_from_slice(phi_d.as_slice());
        phi.extend_from_slice(phi_i.as_slice());
        // the model's chart parameters, at the offsets of the generated code's
        phi.extend_from_slice(&chart.params()[..self.interp.system.chart_len()]);
        let mut work = self.work.borrow_mut();
        f(&phi, &mut work)
    }
}

impl GraspModel for InterpretedModel {
    type D = Dyn;
    type I = Dyn;
    type U = Dyn;

    fn name(&self) -> &str {
        &self.interp.system.model.name
    }
    fn dims(&self) -> Dims {
        self.interp.system.sizes
    }
    fn dim_d(&self) -> Dyn {
        Dyn(self.interp.system.sizes.n_d())
    }
    fn dim_i(&self) -> Dyn {
        Dyn(self.interp.system.sizes.n_i())
    }
    fn dim_u(&self) -> Dyn {
        Dyn(self.interp.system.sizes.n_u)
    }
    fn chart_len(&self) -> usize {
        self.interp.system.chart_len()
    }
    fn initial_chart(&self, out: &mut [f64]) {
        out.copy_from_slice(&self.interp.system.chart0);
    }
    fn residual(
        &self,
        chart: &Chart,
        phi_d: &DVector<f64>,
        phi_i: &DVector<f64>,
        out: &mut DVector<f64>,
    ) {
        #[cfg(feature = "jit")]
        if let Some(k) = &self.jit {
            let (d, i) = (phi_d.as_slice(), phi_i.as_slice());
            return k.residual(d, i, chart.params(), out.as_mut_slice());
        }
        self.with_phi(chart, phi_d, phi_i, |phi, work| {
            self.interp.residual(phi, work, out.as_mut_slice())
        });
    }
    fn jacobians(
        &self,
        chart: &Chart,
        phi_d: &DVector<f64>,
        phi_i: &DVector<f64>,
        jac_d: &mut DMatrix<f64>,
        jac_i: &mut DMatrix<f64>,
    ) {
        #[cfg(feature = "jit")]
        if let Some(k) = &self.jit {
            // every entry: the structural zeros too
            jac_d.fill(0.0);
            jac_i.fill(0.0);
            let mut e = self.work.borrow_mut();
            e.resize(self.interp.system.sizes.n_d(), 0.0);
            let (d, i) = (phi_d.as_slice(), phi_i.as_slice());
            let (jd, ji) = (jac_d.as_mut_slice(), jac_i.as_mut_slice());
            return k.kernel(d, i, chart.params(), &mut e, jd, ji);
        }
        self.with_phi(chart, phi_d, phi_i, |phi, work| {
            let (jd, ji) = (jac_d.as_mut_slice(), jac_i.as_mut_slice());
            self.interp.jacobians_dense(phi, work, jd, ji)
        });
    }
    fn jacobians_directional(
        &self,
        chart: &Chart,
        phi_d: &DVector<f64>,
        phi_i: &DVector<f64>,
        v_d: &DVector<f64>,
        v_i: &DVector<f64>,
        djac_d: &mut DMatrix<f64>,
        djac_i: &mut DMatrix<f64>,
    ) -> bool {
        #[cfg(feature = "jit")]
        if let Some(k) = &self.jit {
            let (d, i) = (phi_d.as_slice(), phi_i.as_slice());
            let (vd, vi) = (v_d.as_slice(), v_i.as_slice());
            let (jd, ji) = (djac_d.as_mut_slice(), djac_i.as_mut_slice());
            k.directional(d, i, chart.params(), vd, vi, jd, ji);
            return true;
        }
        let mut vars = self.dir_vars.borrow_mut();
        vars.clear();
        vars.extend_from_slice(phi_d.as_slice());
        vars.extend_from_slice(phi_i.as_slice());
        vars.extend_from_slice(&chart.params()[..self.interp.system.chart_len()]);
        vars.extend_from_slice(v_d.as_slice());
        vars.extend_from_slice(v_i.as_slice());
        let mut work = self.work.borrow_mut();
        let (dd, di) = (djac_d.as_mut_slice(), djac_i.as_mut_slice());
        self.interp.directional_dense(&vars, &mut work, dd, di);
        true
    }
    #[cfg(feature = "jit")]
    fn jacobian_pattern(&self) -> Option<graspc_runtime::JacobianPattern<'_>> {
        let [d_rows, d_cols, i_rows, i_cols] = self.jit.as_ref()?.pattern();
        Some(graspc_runtime::JacobianPattern {
            d_rows,
            d_cols,
            i_rows,
            i_cols,
        })
    }
    #[cfg(feature = "jit")]
    fn evaluate(
        &self,
        chart: &Chart,
        phi_d: &DVector<f64>,
        phi_i: &DVector<f64>,
        e: &mut DVector<f64>,
        jac: Option<graspc_runtime::JacobiansMut<'_, Dyn, Dyn>>,
    ) {
        let Some(k) = &self.jit else {
            self.residual(chart, phi_d, phi_i, e);
            if let Some((jd, ji)) = jac {
                self.jacobians(chart, phi_d, phi_i, jd, ji);
            }
            return;
        };
        let (d, i) = (phi_d.as_slice(), phi_i.as_slice());
        match jac {
            // only the pattern's entries (the trait's storage rule)
            Some((jd, ji)) => {
                let (jd, ji) = (jd.as_mut_slice(), ji.as_mut_slice());
                k.kernel(d, i, chart.params(), e.as_mut_slice(), jd, ji)
            }
            None => k.residual(d, i, chart.params(), e.as_mut_slice()),
        }
    }
    fn residual_scale(&self) -> &[f64] {
        &self.interp.system.residual_scale
    }
    fn variable_scale(&self) -> &[f64] {
        &self.interp.system.variable_scale
    }
    fn initial_phi_d(&self, out: &mut DVector<f64>) {
        let u0 = &self.interp.system.u0;
        out.fill(0.0);
        out.as_mut_slice()[..u0.len()].copy_from_slice(u0);
    }
    fn kq0(&self) -> &[f64] {
        &self.interp.system.model.kq0
    }
    fn kq_min(&self) -> &[f64] {
        &self.interp.system.model.kq_min
    }
    fn kq_max(&self) -> &[f64] {
        &self.interp.system.model.kq_max
    }
    fn sigma_bounds(&self) -> Option<(&[f64], &[f64])> {
        self.interp
            .system
            .model
            .sigma_bounds
            .as_ref()
            .map(|(a, b)| (a.as_slice(), b.as_slice()))
    }
    fn synergy_compliance(&self) -> &[f64] {
        &self.interpreted().system.model.synergy_compliance
    }
    fn locked(&self) -> &[bool] {
        let l = &self.interpreted().system.model.locked;
        if l.iter().any(|&x| x) { l } else { &[] }
    }
    fn u_is_angle(&self) -> &[bool] {
        &self.u_is_angle
    }
    fn variable_name(&self, i: usize) -> &str {
        self.interp.system.names.get(i).map_or("", String::as_str)
    }
    fn n_contacts(&self) -> usize {
        self.offsets.len()
    }
    fn grasp_centre(
        &self,
        chart: &Chart,
        phi_d: &DVector<f64>,
        phi_i: &DVector<f64>,
    ) -> Option<[f64; 3]> {
        let n = self.offsets.len();
        if n == 0 {
            return None;
        }
        let len = graspc_runtime::ContactFrame::LEN;
        let mut frames = vec![0.0; len * n];
        self.with_phi(chart, phi_d, phi_i, |phi, work| {
            self.interp.frames(phi, work, &mut frames)
        });
        graspc_runtime::model::contact_centre(frames.chunks_exact(len))
    }
    fn n_unilateral(&self) -> usize {
        self.interp.system.unilateral.len()
    }
    fn unilateral(&self, i: usize) -> Option<graspc_runtime::UnilateralSpec> {
        let sys = &self.interp.system;
        let j = sys.unilateral.iter().position(|u| u.contact == i)?;
        let u = &sys.unilateral[j];
        Some(graspc_runtime::UnilateralSpec {
            index: j,
            gap: u.gap,
            normal_stiffness: u.normal_stiffness,
        })
    }
    fn penetrations(
        &self,
        chart: &Chart,
        phi_d: &DVector<f64>,
        phi_i: &DVector<f64>,
        out: &mut [f64; MAX_UNILATERAL],
    ) {
        // the loader refuses more than MAX_UNILATERAL unilateral contacts
        let n = self.interp.system.unilateral.len().min(MAX_UNILATERAL);
        self.with_phi(chart, phi_d, phi_i, |phi, work| {
            self.interp.penetration(phi, work, &mut out[..n])
        });
    }
    fn contact(&self, i: usize) -> Option<graspc_runtime::ContactSpec<'_>> {
        let sys = &self.interp.system;
        let c = sys.model.contacts.get(i)?;
        let offset = self.offsets[i];
        Some(graspc_runtime::ContactSpec {
            name: &c.name,
            kind: c.ctype,
            offset,
            directions: &self.directions[offset..offset + c.selection.len()],
            normal: sys.normals[i].0,
            friction: c.friction,
            torsional_friction: c.torsional_friction,
            min_normal_force: c.min_normal_force,
        })
    }
}

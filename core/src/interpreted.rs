//! Models that were not compiled in: the codegen interpreter evaluates the same graph the
//! generator would emit, behind the same [`GraspModel`] trait (dynamic sizes).

use std::cell::RefCell;
use std::path::Path;

use graspc_codegen::{Interpreted, ModelError};
use graspc_runtime::{Dims, GraspModel};
use nalgebra::Dyn;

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
        }
    }

    /// The interpreter (graph, model, tapes).
    pub fn interpreted(&self) -> &Interpreted {
        &self.interp
    }

    fn with_phi<R>(
        &self,
        chart: &[f64],
        phi_d: &[f64],
        phi_i: &[f64],
        f: impl FnOnce(&[f64], &mut Vec<f64>) -> R,
    ) -> R {
        let mut phi = self.phi.borrow_mut();
        let n_d = phi_d.len();
        let n_phi = n_d + phi_i.len();
        phi[..n_d].copy_from_slice(phi_d);
        phi[n_d..n_phi].copy_from_slice(phi_i);
        phi[n_phi..].copy_from_slice(chart);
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
    fn residual(&self, chart: &[f64], phi_d: &[f64], phi_i: &[f64], out: &mut [f64]) {
        self.with_phi(chart, phi_d, phi_i, |phi, work| {
            self.interp.residual(phi, work, out)
        });
    }
    fn jacobians(
        &self,
        chart: &[f64],
        phi_d: &[f64],
        phi_i: &[f64],
        jac_d: &mut [f64],
        jac_i: &mut [f64],
    ) {
        self.with_phi(chart, phi_d, phi_i, |phi, work| {
            self.interp.jacobians_dense(phi, work, jac_d, jac_i)
        });
    }
    fn jacobians_directional(
        &self,
        chart: &[f64],
        phi_d: &[f64],
        phi_i: &[f64],
        v_d: &[f64],
        v_i: &[f64],
        djac_d: &mut [f64],
        djac_i: &mut [f64],
    ) -> bool {
        let mut vars = self.dir_vars.borrow_mut();
        vars.clear();
        vars.extend_from_slice(phi_d);
        vars.extend_from_slice(phi_i);
        vars.extend_from_slice(chart);
        vars.extend_from_slice(v_d);
        vars.extend_from_slice(v_i);
        let mut work = self.work.borrow_mut();
        self.interp
            .directional_dense(&vars, &mut work, djac_d, djac_i);
        true
    }
    fn residual_scale(&self) -> &[f64] {
        &self.interp.system.residual_scale
    }
    fn variable_scale(&self) -> &[f64] {
        &self.interp.system.variable_scale
    }
    fn initial_phi_d(&self, out: &mut [f64]) {
        let u0 = &self.interp.system.u0;
        out.fill(0.0);
        out[..u0.len()].copy_from_slice(u0);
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
    fn u_is_angle(&self) -> &[bool] {
        &self.u_is_angle
    }
    fn variable_name(&self, i: usize) -> &str {
        self.interp.system.names.get(i).map_or("", String::as_str)
    }
    fn n_contacts(&self) -> usize {
        self.offsets.len()
    }
    fn grasp_centre(&self, chart: &[f64], phi_d: &[f64], phi_i: &[f64]) -> Option<[f64; 3]> {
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
    fn penetrations(&self, chart: &[f64], phi_d: &[f64], phi_i: &[f64], out: &mut [f64]) {
        let n = self.interp.system.unilateral.len();
        if out.len() != n || chart.len() != self.interp.system.chart_len() {
            out.fill(f64::NAN);
            return;
        }
        self.with_phi(chart, phi_d, phi_i, |phi, work| {
            self.interp.penetration(phi, work, out)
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

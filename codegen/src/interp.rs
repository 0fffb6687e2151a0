//! The interpreter: the same graph the emitter turns into Rust, evaluated by tapes. It
//! checks the generated code in tests and runs models that were not compiled in.

use crate::expr::Tape;
use crate::grasp::GraspSystem;

/// Tapes for every output of a [`GraspSystem`]. Every method reads `vars` = φ followed by
/// the chart parameters: R_ref (row-major; none for planar models), then the state of
/// every unilateral contact (`n_phi + system.chart_len()` values).
#[derive(Debug, Clone)]
pub struct Interpreted {
    /// The system the tapes come from.
    pub system: GraspSystem,
    residual: Tape,
    phi_d_star: Tape,
    phi_i_star: Tape,
    blocks: Vec<Tape>,
    frames: Tape,
    penetration: Tape,
    /// DΦ_d*[v] then DΦ_i*[v] (non-zeros in the patterns' order), one tape.
    directional: Tape,
}

impl Interpreted {
    /// Compile the tapes.
    pub fn new(system: GraspSystem) -> Self {
        let g = &system.graph;
        let ids = |v: &[(usize, usize, crate::expr::Id)]| -> Vec<crate::expr::Id> {
            v.iter().map(|x| x.2).collect()
        };
        let residual = g.tape(&system.residual);
        let phi_d_star = g.tape(&ids(&system.phi_d_star));
        let phi_i_star = g.tape(&ids(&system.phi_i_star));
        let blocks = system.blocks.iter().map(|b| g.tape(&b.entries)).collect();
        let frames = g.tape(&system.frames);
        let penetration = g.tape(&system.penetration);
        let dir = system.directional();
        let mut dir_ids = ids(&dir.phi_d_star);
        dir_ids.extend(ids(&dir.phi_i_star));
        let directional = dir.graph.tape(&dir_ids);
        Interpreted {
            penetration,
            directional,
            system,
            residual,
            phi_d_star,
            phi_i_star,
            blocks,
            frames,
        }
    }

    /// E(φ) into `out` (n_d).
    pub fn residual(&self, vars: &[f64], work: &mut Vec<f64>, out: &mut [f64]) {
        self.residual.eval(vars, work, out);
    }

    /// The structural non-zeros of Φ_d* (order of `system.phi_d_star`).
    pub fn phi_d_star_nz(&self, vars: &[f64], work: &mut Vec<f64>, out: &mut [f64]) {
        self.phi_d_star.eval(vars, work, out);
    }

    /// The structural non-zeros of Φ_i* (order of `system.phi_i_star`).
    pub fn phi_i_star_nz(&self, vars: &[f64], work: &mut Vec<f64>, out: &mut [f64]) {
        self.phi_i_star.eval(vars, work, out);
    }

    /// Dense column-major Φ_d* (n_d × n_d) and Φ_i* (n_d × n_i).
    pub fn jacobians_dense(
        &self,
        vars: &[f64],
        work: &mut Vec<f64>,
        jd: &mut [f64],
        ji: &mut [f64],
    ) {
        let n_d = self.system.sizes.n_d();
        let mut nz = vec![0.0; self.system.phi_d_star.len()];
        self.phi_d_star.eval(vars, work, &mut nz);
        jd.fill(0.0);
        for (&(r, c, _), v) in self.system.phi_d_star.iter().zip(&nz) {
            jd[c * n_d + r] = *v;
        }
        let mut nz = vec![0.0; self.system.phi_i_star.len()];
        self.phi_i_star.eval(vars, work, &mut nz);
        ji.fill(0.0);
        for (&(r, c, _), v) in self.system.phi_i_star.iter().zip(&nz) {
            ji[c * n_d + r] = *v;
        }
    }

    /// The directional derivatives DΦ_d*[v] and DΦ_i*[v] (see
    /// [`GraspSystem::directional`]), dense column-major like
    /// [`Interpreted::jacobians_dense`]; `vars` = φ, the chart parameters, then the
    /// direction v (n_phi values, φ's layout).
    pub fn directional_dense(
        &self,
        vars: &[f64],
        work: &mut Vec<f64>,
        djd: &mut [f64],
        dji: &mut [f64],
    ) {
        let n_d = self.system.sizes.n_d();
        let mut nz = vec![0.0; self.directional.n_outputs()];
        self.directional.eval(vars, work, &mut nz);
        let (nz_d, nz_i) = nz.split_at(self.system.phi_d_star.len());
        djd.fill(0.0);
        for (&(r, c, _), v) in self.system.phi_d_star.iter().zip(nz_d) {
            djd[c * n_d + r] = *v;
        }
        dji.fill(0.0);
        for (&(r, c, _), v) in self.system.phi_i_star.iter().zip(nz_i) {
            dji[c * n_d + r] = *v;
        }
    }

    /// The tape of [`Interpreted::directional_dense`]: over φ, the chart parameters and
    /// the direction v, the non-zeros of DΦ_d*[v] then those of DΦ_i*[v] (the orders of
    /// `system.phi_d_star` and `system.phi_i_star`).
    pub fn directional_tape(&self) -> &Tape {
        &self.directional
    }

    /// Named block `k` (order of `system.blocks`), row-major.
    pub fn block(&self, k: usize, vars: &[f64], work: &mut Vec<f64>, out: &mut [f64]) {
        self.blocks[k].eval(vars, work, out);
    }

    /// The penetration δ = nᵀ p_oh,lin − g of every unilateral contact, mm.
    pub fn penetration(&self, vars: &[f64], work: &mut Vec<f64>, out: &mut [f64]) {
        self.penetration.eval(vars, work, out);
    }

    /// Contact frames: per contact the flat record of [`graspc_runtime::ContactFrame`]
    /// ([`graspc_runtime::ContactFrame::LEN`] values, {H_i} then {O_i}: position, rotation
    /// row-major).
    pub fn frames(&self, vars: &[f64], work: &mut Vec<f64>, out: &mut [f64]) {
        self.frames.eval(vars, work, out);
    }
}

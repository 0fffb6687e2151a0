//! The paper's configuration figures as SVG (`graspc paper --figures DIR`): the rrr2d
//! gripper at the start (Fig. 2) and at the Sec. VI target (Fig. 3), the DLR/HIT Hand II
//! at the start (Fig. 6) and loaded by δk_q = +100, δσ = +0.6 (Fig. 7), and the
//! configurations the regulation reaches towards the Fig. 3 compliance with σ alone
//! (Sec. VI-B, Fig. 4) and with k_q and σ (Sec. VI-C, Fig. 5); and the convergence plot
//! ([`crate::convergence`]) of every regulation the paper runs from the start (VI-A
//! towards (46) and (45), VI-B, VI-C, VI-C with eq. (52), and the VI-D round trip).

use std::path::{Path, PathBuf};

use crate::errors::Error;

/// Write the figures into `dir`; the files written.
pub fn write(dir: &Path) -> Result<Vec<PathBuf>, Error> {
    std::fs::create_dir_all(dir).map_err(|e| Error::InputFile {
        file: dir.to_path_buf(),
        message: format!("cannot create: {e}"),
    })?;
    let mut files = Vec::new();
    let mut put = |name: &str, doc: svg::Document| -> Result<(), Error> {
        let f = dir.join(name);
        crate::draw::save(&doc, &f)?;
        files.push(f);
        Ok(())
    };
    put(
        "fig2_rrr2d_start.svg",
        crate::draw::draw_solved("rrr2d", none(), "Fig. 2, start (k_q = 300)")?,
    )?;
    let (phi_d, phi_i, _) = crate::paper::fig3_state()?;
    let m = crate::fk::load_model("rrr2d")?;
    let dims = graspc_runtime::Dims {
        n_u: m.n_u(),
        n_c: m.n_c(),
        n_q: m.n_q(),
        n_s: m.n_s(),
    };
    let st = crate::api::State::from_phi(
        &dims,
        &graspc_runtime::Chart::NONE,
        phi_d.as_slice(),
        phi_i.as_slice(),
    );
    put(
        "fig3_rrr2d_target.svg",
        crate::draw::draw_state("rrr2d", st, "Fig. 3, the Sec. VI target (k_q = 350)")?,
    )?;
    let regulations = crate::paper::regulations()?;
    for (name, stem, what) in [
        (
            "fig4_rrr2d_sigma_only.svg",
            "convergence_vi_b_sigma_to_45",
            "Fig. 4, Sec. VI-B: σ alone towards (45)",
        ),
        (
            "fig5_rrr2d_kq_and_sigma.svg",
            "convergence_vi_c_kq_sigma_to_45",
            "Fig. 5, Sec. VI-C: k_q and σ towards (45)",
        ),
    ] {
        let st = regulations
            .iter()
            .find(|r| r.0 == stem)
            .map(|r| r.2.state.clone())
            .ok_or_else(|| Error::Usage {
                option: "--figures".into(),
                message: format!("no regulation {stem}"),
            })?;
        put(name, crate::draw::draw_state("rrr2d", st, what)?)?;
    }
    put(
        "fig6_dlr_hit_ii_start.svg",
        crate::draw::draw_solved("dlr_hit_ii", none(), "Fig. 6, start")?,
    )?;
    let d = crate::fk::load_model("dlr_hit_ii")?;
    let loaded = crate::api::Inputs {
        kq: Some(d.kq0.iter().map(|k| k + 100.0).collect()),
        sigma: Some(vec![0.6; d.n_s()]),
        w: None,
    };
    put(
        "fig7_dlr_hit_ii_loaded.svg",
        crate::draw::draw_solved(
            "dlr_hit_ii",
            loaded,
            "Fig. 7, loaded: δk_q = +100, δσ = +0.6",
        )?,
    )?;
    for (stem, title, out) in &regulations {
        let f = dir.join(format!("{stem}.svg"));
        crate::convergence::write(&out.convergence(title.clone()), &f)?;
        files.push(f);
    }
    let rt = crate::example::run("dlr_hit_ii", 100.0, 0.6)?;
    let f = dir.join("convergence_vi_d_dlr_hit_ii_round_trip.svg");
    crate::convergence::write(&rt.convergence, &f)?;
    files.push(f);
    Ok(files)
}

fn none() -> crate::api::Inputs {
    crate::api::Inputs {
        kq: None,
        sigma: None,
        w: None,
    }
}

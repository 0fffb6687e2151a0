//! The paper's configuration figures as SVG (`graspc paper --figures DIR`): the rrr2d
//! gripper at the start (Fig. 2) and at the Sec. VI target (Fig. 3), the DLR/HIT Hand II
//! at the start (Fig. 6) and loaded by δk_q = +100, δσ = +0.6 (Fig. 7), and the
//! configurations the regulation reaches towards the Fig. 3 compliance with σ alone
//! (Sec. VI-B, Fig. 4) and with k_q and σ (Sec. VI-C, Fig. 5); and the convergence plot
//! ([`graspc::convergence`]) of every regulation the paper runs from the start (VI-A
//! towards (46) and (45), VI-B, VI-C, VI-C with eq. (52), and the VI-D round trip); and
//! Figs. 6 and 7 again as interactive 3D views (`graspc view`, HTML).

use std::path::{Path, PathBuf};

use graspc::errors::Error;

/// Write the figures into `dir`; the files written.
pub fn write(dir: &Path) -> Result<Vec<PathBuf>, Error> {
    // the figures are written one by one, each atomically; the directory is created
    // (an `output` error, exit 2, when that fails: a file in the way, no permission)
    std::fs::create_dir_all(dir).map_err(|source| {
        graspc_cli::output::write_error(graspc_cli::output::WriteError {
            file: dir.to_path_buf(),
            source,
        })
    })?;
    let mut files = Vec::new();
    let mut put = |name: &str, doc: svg::Document| -> Result<(), Error> {
        let f = dir.join(name);
        graspc_cli::draw::save(&doc, &f)?;
        files.push(f);
        Ok(())
    };
    put(
        "fig2_rrr2d_start.svg",
        graspc_cli::draw::draw_solved("rrr2d", none(), "Fig. 2, start (k_q = 300)")?,
    )?;
    let (phi_d, phi_i, _) = super::paper::fig3_state()?;
    let m = graspc_cli::models::load_model("rrr2d")?;
    let dims = graspc_runtime::Dims {
        n_u: m.n_u(),
        n_c: m.n_c(),
        n_q: m.n_q(),
        n_s: m.n_s(),
    };
    let st = graspc::api::State::from_phi(
        &dims,
        &graspc_runtime::Chart::NONE,
        phi_d.as_slice(),
        phi_i.as_slice(),
    );
    put(
        "fig3_rrr2d_target.svg",
        graspc_cli::draw::draw_state("rrr2d", st, "Fig. 3, the Sec. VI target (k_q = 350)")?,
    )?;
    let regulations = super::paper::regulations()?;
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
        put(name, graspc_cli::draw::draw_state("rrr2d", st, what)?)?;
    }
    put(
        "fig6_dlr_hit_ii_start.svg",
        graspc_cli::draw::draw_solved("dlr_hit_ii", none(), "Fig. 6, start")?,
    )?;
    let d = graspc_cli::models::load_model("dlr_hit_ii")?;
    let loaded = graspc::api::Inputs {
        kq: Some(d.kq0.iter().map(|k| k + 100.0).collect()),
        sigma: Some(vec![0.6; d.n_s()]),
        w: None,
    };
    put(
        "fig7_dlr_hit_ii_loaded.svg",
        graspc_cli::draw::draw_solved(
            "dlr_hit_ii",
            loaded.clone(),
            "Fig. 7, loaded: δk_q = +100, δσ = +0.6",
        )?,
    )?;
    // the same two states as interactive 3D views (`graspc view`)
    for (name, inputs, what) in [
        ("fig6_dlr_hit_ii_start.html", none(), "Fig. 6, start"),
        (
            "fig7_dlr_hit_ii_loaded.html",
            loaded,
            "Fig. 7, loaded: δk_q = +100, δσ = +0.6",
        ),
    ] {
        let source = super::view::Source::Solve(inputs, what.to_string());
        let (html, _) = super::view::page("dlr_hit_ii", &source, &[], what)?;
        let f = dir.join(name);
        super::view::save(&html, &f)?;
        files.push(f);
    }
    for (stem, title, out) in &regulations {
        let f = dir.join(format!("{stem}.svg"));
        graspc_cli::plots::convergence::write(&out.convergence(title.clone()), &f)?;
        files.push(f);
    }
    let rt = super::example::run("dlr_hit_ii", 100.0, 0.6)?;
    let f = dir.join("convergence_vi_d_dlr_hit_ii_round_trip.svg");
    graspc_cli::plots::convergence::write(&rt.convergence, &f)?;
    files.push(f);
    Ok(files)
}

fn none() -> graspc::api::Inputs {
    graspc::api::Inputs {
        kq: None,
        sigma: None,
        w: None,
    }
}

#[cfg(test)]
#[path = "../../tests/common/pixels.rs"]
mod pixels;

#[cfg(test)]
mod tests {
    use super::pixels::*;
    use super::*;

    #[test]
    fn fig3_shows_the_ball_the_fingers_the_pushing_forces_and_the_ellipse() {
        in_repo(|| {
            let files = write(&out_dir()).expect("figures");
            // Figs. 2–7 of the paper, the convergence plots of its six regulations and
            // Figs. 6–7 as 3D views
            assert_eq!(files.len(), 14);
            for name in ["fig6_dlr_hit_ii_start.html", "fig7_dlr_hit_ii_loaded.html"] {
                let f = out_dir().join(name);
                assert!(files.contains(&f), "{name}");
                let text = std::fs::read_to_string(&f).expect("read");
                assert!(text.contains("id=\"graspc-scene\""), "{name}: no scene");
                assert!(text.contains("\"model\":\"dlr_hit_ii\""), "{name}: model");
            }
            for stem in [
                "convergence_vi_a_kq_to_46",
                "convergence_vi_a_kq_to_45",
                "convergence_vi_b_sigma_to_45",
                "convergence_vi_c_kq_sigma_to_45",
                "convergence_vi_c_eq52_to_fig3",
                "convergence_vi_d_dlr_hit_ii_round_trip",
            ] {
                let f = out_dir().join(format!("{stem}.svg"));
                assert!(files.contains(&f), "{stem}");
                let text = std::fs::read_to_string(&f).expect("read");
                let pix = render_str(&text, Some(&out_dir().join(format!("{stem}.png"))));
                let ink = pix.pixels().iter().filter(|p| p.red() < 200).count();
                assert!(ink > 5000, "{stem}: {ink}");
            }
            let (phi_d, phi_i, _) = crate::cli::paper::fig3_state().expect("fig 3");
            let m = graspc_cli::models::load_model("rrr2d").expect("model");
            let dims = graspc::runtime::Dims {
                n_u: 3,
                n_c: 4,
                n_q: 6,
                n_s: 3,
            };
            let st = graspc::api::State::from_phi(
                &dims,
                &graspc::runtime::Chart::NONE,
                phi_d.as_slice(),
                phi_i.as_slice(),
            );
            let doc = graspc_cli::draw::draw_state("rrr2d", st.clone(), "Fig. 3").expect("draw");
            let pix = render(&doc, Some(&out_dir().join("fig3.png")));
            let (u, chart) = graspc::fk::state_pose(&m, &st);
            let fk = graspc::fk::forward(&m, &st.q, &u, &chart);
            let view = graspc_cli::draw::views(&m, &fk, &st.q)[0];
            // the ball (fill #9ec9f0 at opacity 0.6 over white ≈ (197, 223, 246)) 10 mm off
            // its centre, which Fig. 3 puts at u ≈ (0, 100)
            assert!((st.u[1] - 100.0).abs() < 1.0);
            let (r, g, b) = rgb(&pix, view.px([st.u[0] - 10.0, st.u[1] + 3.0, 0.0]));
            assert!(b > 230 && r < 215 && r > 170, "ball pixel ({r}, {g}, {b})");
            // a hand link: the middle of finger 1's first link is dark grey
            let segs = graspc_cli::draw::link_segments(&m, &st.q);
            let (a, c) = segs[1];
            let mid = [0, 1, 2].map(|k| 0.5 * (a[k] + c[k]));
            let (r, g, b) = rgb(&pix, view.px(mid));
            assert!(r < 90 && g < 90 && b < 90, "link pixel ({r}, {g}, {b})");
            // both contacts push (f_n ≈ 1 N, valid): green arrows along the force, which on
            // the left tip points into the ball (+x)
            let tip = fk.contacts[0].object_position;
            let (r, g, b) = rgb(&pix, view.px([tip[0] + 0.45 * 0.8 * 25.0, tip[1], 0.0]));
            assert!(g > 120 && r < 80 && b < 110, "force pixel ({r}, {g}, {b})");
            // the picture is not blank: thousands of non-white pixels
            let ink = pix.pixels().iter().filter(|p| p.red() < 200).count();
            assert!(ink > 2000, "{ink}");
        });
    }

    /// Figs. 4 and 5: the states the regulation reaches towards (45) with σ alone (Sec. VI-B)
    /// and with k_q and σ (VI-C), each drawn with the ball where that state puts it (Fig. 4's
    /// ball sits lower than Fig. 3's: the σ-only compromise has less squeeze).
    #[test]
    fn figs_4_and_5_show_the_regulated_states_with_the_ball_in_place() {
        in_repo(|| {
            let m = graspc_cli::models::load_model("rrr2d").expect("model");
            let dims = graspc::runtime::Dims {
                n_u: 3,
                n_c: 4,
                n_q: 6,
                n_s: 3,
            };
            for vary in [graspc::runtime::Vary::Sigma, graspc::runtime::Vary::Both] {
                let (pd, pi) = crate::cli::paper::regulated_state(vary).expect("regulated");
                let st =
                    graspc::api::State::from_phi(&dims, &graspc::runtime::Chart::NONE, &pd, &pi);
                let doc =
                    graspc_cli::draw::draw_state("rrr2d", st.clone(), "regulated").expect("draw");
                let pix = render(&doc, None);
                let (u, chart) = graspc::fk::state_pose(&m, &st);
                let fk = graspc::fk::forward(&m, &st.q, &u, &chart);
                let view = graspc_cli::draw::views(&m, &fk, &st.q)[0];
                // the ball's fill 15 mm above its centre: inside the 25 mm ball, clear of the
                // compliance ellipse, which is long along x and thin along y here (C11 ≫ C22)
                let (r, g, b) = rgb(&pix, view.px([st.u[0] - 5.0, st.u[1] + 15.0, 0.0]));
                assert!(
                    b > 230 && r < 215 && r > 170,
                    "{vary:?}: ball pixel ({r}, {g}, {b}) at u = {:?}",
                    st.u
                );
            }
        });
    }

    /// The Sec. VI-D round trip's plot (9 joints, one synergy): as many residual markers as
    /// the regulation's history has records, the residual descending, and the k_q path of a
    /// hand whose every joint goes from its start stiffness to +100 N·mm/rad.
    #[test]
    fn the_dlr_hit_round_trip_convergence_plot_has_every_iteration() {
        in_repo(|| {
            let rt = crate::cli::example::run("dlr_hit_ii", 100.0, 0.6).expect("round trip");
            let h = &rt.convergence.history;
            // one record per iteration of the loop, from the start (0) to the answer; a
            // correction (of the objective or of the constraints) is one more trial point
            // between two records, so the count of trial points can exceed the records'
            assert_eq!(h[0].iteration, 0);
            assert!(h.windows(2).all(|p| p[0].iteration < p[1].iteration));
            assert_eq!(h[h.len() - 1].iteration, rt.outer_iterations);
            assert!(h.len() <= rt.outer_iterations + 1);
            assert!(h.iter().all(|r| r.kq.len() == 9 && r.sigma.len() == 1));
            // the path ends at the recovered stiffness: start + 100 within the round trip's
            // own bound on k_q
            let m = graspc_cli::models::load_model("dlr_hit_ii").expect("model");
            for (k, kq) in h[h.len() - 1].kq.iter().enumerate() {
                assert!((kq - (m.kq0[k] + 100.0)).abs() <= rt.kq_error + 1e-9);
            }
            let svg = graspc_cli::plots::convergence::plot(&rt.convergence).expect("plot");
            let pix = render_str(&svg, Some(&out_dir().join("conv_vi_d.png")));
            let marks = residual_markers(&pix);
            assert_eq!(marks.len(), h.len(), "{marks:?}");
            assert!(marks[marks.len() - 1].1 - marks[0].1 > 40.0, "{marks:?}");
            for w in marks.windows(2) {
                assert!(w[1].1 >= w[0].1 - 1.0, "{marks:?}");
            }
        });
    }
}

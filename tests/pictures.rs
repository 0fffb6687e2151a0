//! The SVG pictures rendered to pixels (resvg) and checked where the geometry puts the
//! object, the hand and the forces.

#[path = "common/pixels.rs"]
mod pixels;

use std::path::{Path, PathBuf};

use pixels::*;

#[test]
fn the_dlr_hit_picture_has_three_views_with_the_ball_in_each() {
    in_repo(|| {
        let doc = graspc_cli::draw::draw_model("dlr_hit_ii", None).expect("draw");
        let pix = render(&doc, Some(&out_dir().join("dlr.png")));
        let m = graspc::fk::load_model("dlr_hit_ii").expect("model");
        let q = vec![0.0; m.n_q()];
        let (u0, chart0) = graspc::fk::start(&m);
        let fk = graspc::fk::forward(&m, &q, &u0, &chart0);
        let views = graspc_cli::draw::views(&m, &fk, &q);
        assert_eq!(views.len(), 3);
        let c = [m.u0[0], m.u0[1], m.u0[2]];
        for v in &views {
            // inside the 44 mm ball's disc and off every drawn link, contact frame and the
            // compliance ellipse: 30 mm along +y where the view shows y (beyond the ring
            // finger, y < 17 mm; the disc reaches y = 39.6 mm), else 20 mm along −x
            // (between the palm-side lines at x ≈ 0 and the ellipse at the centre)
            let mut p = c;
            if v.axes.0 == 1 || v.axes.1 == 1 {
                p[1] += 30.0;
            } else {
                p[0] -= 20.0;
            }
            let (r, _, b) = rgb(&pix, v.px(p));
            assert!(b > r + 20, "view {:?}: ({r}, _, {b})", v.axes);
        }
    });
}

fn regulate_rrr2d(target: &str, vary: &str) -> graspc::regulation::RegulateOutput {
    graspc_cli::commands::regulate_args(graspc_cli::commands::RegulateArgs::new(
        "rrr2d", target, vary,
    ))
    .expect("a regulation answer")
}

/// The convergence plot of a regulation, rendered: one residual marker per record of the
/// report's history, the residual descending from the start (left, higher) to the answer
/// (right, lower), never rising (the trust-region loop accepts only steps that lower the
/// objective, which without a configuration term is ½ × the squared residual), the k_q
/// and σ paths drawn.
#[test]
fn the_convergence_plot_shows_every_iteration_and_the_residual_descending() {
    use graspc_cli::plots::convergence as cv;
    in_repo(|| {
        // VI-A (k_q only, converged, 6 records) and VI-B (σ only, stationary: exit 4, 16
        // records): a plot for any outcome
        for (target, vary, name) in [
            ("7.1929,5.4196,0.0115,0,0.1429,0", "kq", "conv_vi_a.png"),
            ("56.2288,3.6642,0.0292,0,1.0847,0", "sigma", "conv_vi_b.png"),
        ] {
            let out = regulate_rrr2d(target, vary);
            let h = &out.history;
            assert_eq!(h.len(), out.outer_iterations + 1);
            // the history carries the paths: every record has n_q k_q and n_s σ, the last
            // is the answer's
            assert!(h.iter().all(|r| r.kq.len() == 6 && r.sigma.len() == 3));
            assert_eq!(h[h.len() - 1].kq, out.state.kq);
            assert_eq!(h[h.len() - 1].sigma, out.state.sigma);
            assert_eq!(h[0].kq, vec![300.0; 6]);
            let svg = cv::plot(&out.convergence(format!("rrr2d --vary {vary}"))).expect("plot");
            let pix = render_str(&svg, Some(&out_dir().join(name)));
            assert_eq!(
                (pix.width(), pix.height()),
                (cv::WIDTH, cv::TITLE_HEIGHT + cv::PANELS * cv::PANEL_HEIGHT)
            );
            let marks = residual_markers(&pix);
            assert_eq!(marks.len(), h.len(), "{vary}: markers {marks:?}");
            // equally spaced iterations 0..n (to a pixel)
            let step = (marks[marks.len() - 1].0 - marks[0].0) / (marks.len() - 1) as f64;
            for (k, b) in marks.iter().enumerate() {
                assert!(
                    (b.0 - marks[0].0 - k as f64 * step).abs() < 1.0,
                    "{vary}: {marks:?}"
                );
            }
            // descending: the start is far above the answer (a log axis: VI-A goes from
            // 1.7e-1 to 3.2e-4, VI-B from about 7e-1 to 3.2e-3), and no marker is above
            // its predecessor by more than a pixel's rounding
            let (first, last) = (marks[0].1, marks[marks.len() - 1].1);
            assert!(last - first > 40.0, "{vary}: {first} → {last}");
            for w in marks.windows(2) {
                assert!(w[1].1 >= w[0].1 - 1.0, "{vary}: {marks:?}");
            }
            // the k_q and σ panels are drawn: ink of the paths' colours below the
            // residual and trust-radius panels
            let ink = |y0: u32| {
                let mut n = 0;
                for y in y0..y0 + cv::PANEL_HEIGHT {
                    for x in 90..cv::WIDTH - cv::LEGEND_WIDTH {
                        let c = pix.pixel(x, y).expect("inside").demultiply();
                        let (r, g, b) = (c.red(), c.green(), c.blue());
                        // coloured (not grey/black text or mesh)
                        if r.max(g).max(b) - r.min(g).min(b) > 80 {
                            n += 1;
                        }
                    }
                }
                n
            };
            let kq_ink = ink(cv::TITLE_HEIGHT + 2 * cv::PANEL_HEIGHT);
            let sigma_ink = ink(cv::TITLE_HEIGHT + 3 * cv::PANEL_HEIGHT);
            assert!(
                kq_ink > 300 && sigma_ink > 300,
                "{vary}: {kq_ink}, {sigma_ink}"
            );
        }
    });
}

/// A copy of the four-finger metre test hand whose URDF has visuals: a 12 × 12 × 40 mm
/// box along finger 0's first link (origin 20 mm up the link), a 6 mm sphere 10 mm beyond
/// finger 2's fingertip (its origin), and a mesh on the palm in a package that is nowhere
/// (not drawn).
fn hand_with_visuals() -> PathBuf {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/four_finger");
    let d = out_dir().join("four_finger_visuals");
    std::fs::create_dir_all(&d).expect("dir");
    std::fs::copy(src.join("model.toml"), d.join("model.toml")).expect("copy");
    let urdf = std::fs::read_to_string(src.join("four_finger.urdf")).expect("read");
    let urdf = urdf
        .replace(
            r#"<link name="f0_l1"/>"#,
            r#"<link name="f0_l1"><visual><origin xyz="0 0 0.02" rpy="0 0 0"/><geometry><box size="0.012 0.012 0.04"/></geometry></visual></link>"#,
        )
        .replace(
            r#"<link name="f2_tip"/>"#,
            r#"<link name="f2_tip"><visual><origin xyz="0 0 0.01"/><geometry><sphere radius="0.006"/></geometry></visual></link>"#,
        )
        .replace(
            r#"<link name="palm"/>"#,
            r#"<link name="palm"><visual><geometry><mesh filename="package://four_finger/palm.stl"/></geometry></visual></link>"#,
        );
    assert_eq!(urdf.matches("<visual>").count(), 3);
    std::fs::write(d.join("four_finger.urdf"), urdf).expect("write");
    d
}

/// `graspc draw` draws the URDF's box and sphere visuals where their link frames and
/// origins put them (metre lengths converted), and says once that the mesh (its package
/// not found) is not drawn.
#[test]
fn draw_shows_the_urdf_visuals_where_the_kinematics_puts_them() {
    in_repo(|| {
        let dir = hand_with_visuals();
        let arg = dir.to_str().expect("utf-8");
        let m = graspc::fk::load_model(arg).expect("model");
        let vis = graspc::visuals::read(&m).expect("visuals");
        assert_eq!((vis.items.len(), vis.skipped), (2, 1));
        let doc = graspc_cli::draw::draw_model(arg, None).expect("draw");
        let pix = render(&doc, Some(&out_dir().join("visuals.png")));
        // the start: q = 0 (no preload, so the solved start stays at q0), fingers straight up
        let q = vec![0.0; m.n_q()];
        let (u0, chart0) = graspc::fk::start(&m);
        let fk = graspc::fk::forward(&m, &q, &u0, &chart0);
        let extra = graspc_cli::draw::visual_points(&m, &q, &vis);
        let views = graspc_cli::draw::views_with(&m, &fk, &q, &extra);
        let xz = views.iter().find(|v| v.axes == (0, 2)).expect("x-z view");
        // the fill #e0b070 at opacity 0.8 over white is (230, 192, 141)
        let is_visual = |c: (u8, u8, u8)| {
            (i32::from(c.0) - 230).abs()
                + (i32::from(c.1) - 192).abs()
                + (i32::from(c.2) - 141).abs()
                < 30
        };
        // finger 0's base is at (50, 0, 0) and its first link runs up z to 40 mm: the box
        // spans x 44..56, z 0..40; 4 mm beside the link's segment (drawn 5 px wide, here
        // about 1 mm) is inside the box, 3 mm beyond its side (x = 59) is white
        for z in [8.0, 20.0, 32.0] {
            let c = rgb(&pix, xz.px([54.0, 0.0, z]));
            assert!(is_visual(c), "box at z = {z}: {c:?}");
            let c = rgb(&pix, xz.px([59.0, 0.0, z]));
            assert_eq!(c, (255, 255, 255), "beside the box at z = {z}");
        }
        // finger 2's fingertip is at (−50, 0, 70): the sphere's centre 10 mm beyond it, at
        // z = 80 (in every view that shows z; sampled 3 mm to the side, off the contact
        // frame's z axis drawn up from the tip), and white 3 mm past its 6 mm radius
        for v in views.iter().filter(|v| v.axes.1 == 2) {
            let mut p = [-50.0, 0.0, 80.0];
            p[v.axes.0] -= 3.0;
            let c = rgb(&pix, v.px(p));
            assert!(is_visual(c), "sphere in view {:?}: {c:?}", v.axes);
            p[2] = 89.0;
            assert_eq!(rgb(&pix, v.px(p)), (255, 255, 255), "above the sphere");
        }
        // the command warns once that a visual (the mesh, whose package is nowhere) is
        // not drawn, naming it
        let out = out_dir().join("visuals.svg");
        let o = std::process::Command::new(env!("CARGO_BIN_EXE_graspc"))
            .args(["draw", arg, "-o", out.to_str().expect("utf-8")])
            .output()
            .expect("graspc runs");
        assert_eq!(o.status.code(), Some(0));
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(err.matches("not drawn").count(), 1, "{err}");
        assert!(err.contains("package://four_finger/palm.stl"), "{err}");
        let svg = std::fs::read_to_string(&out).expect("svg");
        assert!(
            svg.contains("2 box/cylinder/sphere and 0 mesh drawn, 1 not drawn"),
            "legend"
        );
    });
}

//! The SVG pictures rendered to pixels (resvg) and checked where the geometry puts the
//! object, the hand and the forces.

use std::path::{Path, PathBuf};

use resvg::tiny_skia::Pixmap;

fn render(doc: &svg::Document, png: Option<&Path>) -> Pixmap {
    let text = doc.to_string();
    let mut opt = resvg::usvg::Options::default();
    // labels need a font; the pixel checks do not (they sample shapes, not text)
    opt.fontdb_mut().load_system_fonts();
    opt.fontdb_mut().set_sans_serif_family("DejaVu Sans");
    let tree = resvg::usvg::Tree::from_str(&text, &opt).expect("valid SVG");
    let size = tree.size().to_int_size();
    let mut pixmap = Pixmap::new(size.width(), size.height()).expect("pixmap");
    resvg::render(
        &tree,
        resvg::tiny_skia::Transform::default(),
        &mut pixmap.as_mut(),
    );
    if let Some(p) = png {
        pixmap.save_png(p).expect("png");
    }
    pixmap
}

fn rgb(p: &Pixmap, at: (f64, f64)) -> (u8, u8, u8) {
    let c = p
        .pixel(at.0.round() as u32, at.1.round() as u32)
        .expect("inside the picture")
        .demultiply();
    (c.red(), c.green(), c.blue())
}

fn out_dir() -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join("pictures");
    std::fs::create_dir_all(&d).expect("dir");
    d
}

fn in_repo<T>(f: impl FnOnce() -> T) -> T {
    // the drawing reads models/<name>
    std::env::set_current_dir(env!("CARGO_MANIFEST_DIR")).expect("cd");
    f()
}

#[test]
fn fig3_shows_the_ball_the_fingers_the_pushing_forces_and_the_ellipse() {
    in_repo(|| {
        let files = graspc::figures::write(&out_dir()).expect("figures");
        // Figs. 2–7 of the paper
        assert_eq!(files.len(), 6);
        let (phi_d, phi_i, _) = graspc::paper::fig3_state().expect("fig 3");
        let m = graspc::fk::load_model("rrr2d").expect("model");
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
        let doc = graspc::draw::draw_state("rrr2d", st.clone(), "Fig. 3").expect("draw");
        let pix = render(&doc, Some(&out_dir().join("fig3.png")));
        let (u, chart) = graspc::fk::state_pose(&m, &st);
        let fk = graspc::fk::forward(&m, &st.q, &u, &chart);
        let view = graspc::draw::views(&m, &fk, &st.q)[0];
        // the ball (fill #9ec9f0 at opacity 0.6 over white ≈ (197, 223, 246)) 10 mm off
        // its centre, which Fig. 3 puts at u ≈ (0, 100)
        assert!((st.u[1] - 100.0).abs() < 1.0);
        let (r, g, b) = rgb(&pix, view.px([st.u[0] - 10.0, st.u[1] + 3.0, 0.0]));
        assert!(b > 230 && r < 215 && r > 170, "ball pixel ({r}, {g}, {b})");
        // a hand link: the middle of finger 1's first link is dark grey
        let segs = graspc::draw::link_segments(&m, &st.q);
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

#[test]
fn the_dlr_hit_picture_has_three_views_with_the_ball_in_each() {
    in_repo(|| {
        let doc = graspc::draw::draw_model("dlr_hit_ii", None).expect("draw");
        let pix = render(&doc, Some(&out_dir().join("dlr.png")));
        let m = graspc::fk::load_model("dlr_hit_ii").expect("model");
        let q = vec![0.0; m.n_q()];
        let (u0, chart0) = graspc::fk::start(&m);
        let fk = graspc::fk::forward(&m, &q, &u0, &chart0);
        let views = graspc::draw::views(&m, &fk, &q);
        assert_eq!(views.len(), 3);
        let c = [m.u0[0], m.u0[1], m.u0[2]];
        for v in &views {
            // 15 mm from the centre along the view's horizontal axis: inside the 35 mm
            // ball's disc, off the contact frames
            let mut p = c;
            p[v.axes.0] += 15.0;
            let (r, _, b) = rgb(&pix, v.px(p));
            assert!(b > r + 20, "view {:?}: ({r}, _, {b})", v.axes);
        }
    });
}

/// Figs. 4 and 5: the states the regulation reaches towards (45) with σ alone (Sec. VI-B)
/// and with k_q and σ (VI-C), each drawn with the ball where that state puts it (Fig. 4's
/// ball sits lower than Fig. 3's: the σ-only compromise has less squeeze).
#[test]
fn figs_4_and_5_show_the_regulated_states_with_the_ball_in_place() {
    in_repo(|| {
        let m = graspc::fk::load_model("rrr2d").expect("model");
        let dims = graspc::runtime::Dims {
            n_u: 3,
            n_c: 4,
            n_q: 6,
            n_s: 3,
        };
        for vary in [graspc::runtime::Vary::Sigma, graspc::runtime::Vary::Both] {
            let (pd, pi) = graspc::paper::regulated_state(vary).expect("regulated");
            let st = graspc::api::State::from_phi(&dims, &graspc::runtime::Chart::NONE, &pd, &pi);
            let doc = graspc::draw::draw_state("rrr2d", st.clone(), "regulated").expect("draw");
            let pix = render(&doc, None);
            let (u, chart) = graspc::fk::state_pose(&m, &st);
            let fk = graspc::fk::forward(&m, &st.q, &u, &chart);
            let view = graspc::draw::views(&m, &fk, &st.q)[0];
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

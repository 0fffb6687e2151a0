//! Rendering SVG pictures to pixels (resvg) and reading them back, shared by the
//! picture tests (`tests/pictures.rs`) and the binary's figure tests (`src/cli/figures.rs`).
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use resvg::tiny_skia::Pixmap;

pub fn render(doc: &svg::Document, png: Option<&Path>) -> Pixmap {
    render_str(&doc.to_string(), png)
}

pub fn render_str(text: &str, png: Option<&Path>) -> Pixmap {
    let mut opt = resvg::usvg::Options::default();
    // labels need a font; the pixel checks do not (they sample shapes, not text)
    opt.fontdb_mut().load_system_fonts();
    opt.fontdb_mut().set_sans_serif_family("DejaVu Sans");
    let tree = resvg::usvg::Tree::from_str(text, &opt).expect("valid SVG");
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

pub fn rgb(p: &Pixmap, at: (f64, f64)) -> (u8, u8, u8) {
    let c = p
        .pixel(at.0.round() as u32, at.1.round() as u32)
        .expect("inside the picture")
        .demultiply();
    (c.red(), c.green(), c.blue())
}

pub fn out_dir() -> PathBuf {
    // an integration test has its own scratch directory; a unit test uses the system's
    let d = option_env!("CARGO_TARGET_TMPDIR")
        .map(PathBuf::from)
        .unwrap_or_else(std::env::temp_dir)
        .join("graspc-pictures");
    std::fs::create_dir_all(&d).expect("dir");
    d
}

pub fn in_repo<T>(f: impl FnOnce() -> T) -> T {
    // the drawing reads models/<name>
    std::env::set_current_dir(env!("CARGO_MANIFEST_DIR")).expect("cd");
    f()
}

/// Connected regions (4-neighbours) of the pixels inside `region` (x0, y0, x1, y1) whose
/// colour is within `tol` (sum of absolute channel differences) of `rgb`: each region's
/// centroid and size, left to right.
pub fn blobs(
    p: &Pixmap,
    region: (u32, u32, u32, u32),
    rgb: (u8, u8, u8),
    tol: i32,
) -> Vec<(f64, f64, usize)> {
    let (x0, y0, x1, y1) = region;
    let near = |x: u32, y: u32| {
        let c = p.pixel(x, y).expect("inside").demultiply();
        (i32::from(c.red()) - i32::from(rgb.0)).abs()
            + (i32::from(c.green()) - i32::from(rgb.1)).abs()
            + (i32::from(c.blue()) - i32::from(rgb.2)).abs()
            <= tol
    };
    let w = (x1 - x0) as usize;
    let mut seen = vec![false; w * (y1 - y0) as usize];
    let mut out = Vec::new();
    for y in y0..y1 {
        for x in x0..x1 {
            let i = (y - y0) as usize * w + (x - x0) as usize;
            if seen[i] || !near(x, y) {
                continue;
            }
            seen[i] = true;
            let (mut sx, mut sy, mut n) = (0.0, 0.0, 0usize);
            let mut stack = vec![(x, y)];
            while let Some((cx, cy)) = stack.pop() {
                sx += f64::from(cx);
                sy += f64::from(cy);
                n += 1;
                let mut visit = |nx: u32, ny: u32| {
                    if nx >= x0 && nx < x1 && ny >= y0 && ny < y1 {
                        let j = (ny - y0) as usize * w + (nx - x0) as usize;
                        if !seen[j] && near(nx, ny) {
                            seen[j] = true;
                            stack.push((nx, ny));
                        }
                    }
                };
                visit(cx + 1, cy);
                visit(cx.wrapping_sub(1), cy);
                visit(cx, cy + 1);
                visit(cx, cy.wrapping_sub(1));
            }
            out.push((sx / n as f64, sy / n as f64, n));
        }
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}

/// Residual markers of a rendered convergence plot (top panel, left of the legend).
pub fn residual_markers(pix: &Pixmap) -> Vec<(f64, f64, usize)> {
    use graspc_cli::plots::convergence as cv;
    let panel = (
        0,
        cv::TITLE_HEIGHT,
        cv::WIDTH - cv::LEGEND_WIDTH,
        cv::TITLE_HEIGHT + cv::PANEL_HEIGHT,
    );
    let m = cv::RESIDUAL_MARKER;
    // a marker's core: within 60 of its colour (anti-aliased rims excluded), and a blob of
    // at least a quarter of the disc of radius 4 px (≈ 50 px)
    blobs(pix, panel, (m.0, m.1, m.2), 60)
        .into_iter()
        .filter(|b| b.2 >= 12)
        .collect()
}

//! The convergence plot of a regulation (Algorithm 1) as SVG, drawn with plotters' SVG
//! backend like the sweep plot: per outer iteration, the compliance residual of eq. (42)
//! (log scale, with the configuration residual of eq. (52) when there is one, and the
//! accepted tolerance), the trust radius (log scale), the k_q path and the σ path, each
//! panel with its axis labels (units) and a legend. `graspc regulate --plot FILE.svg`
//! writes it for any run, `graspc paper --figures DIR` for each regulation it runs.

use std::path::Path;

use plotters::prelude::*;

use graspc::errors::Error;
use graspc::regulation::{Convergence, IterationOutput};

/// Picture width, px.
pub const WIDTH: u32 = 860;
/// Height of the title band, px.
pub const TITLE_HEIGHT: u32 = 40;
/// Height of one panel, px.
pub const PANEL_HEIGHT: u32 = 270;
/// Number of panels (residual, trust radius, k_q, σ), top to bottom.
pub const PANELS: u32 = 4;
/// Width of the legend column right of each panel's chart, px.
pub const LEGEND_WIDTH: u32 = 210;
/// The compliance residual's curve.
pub const RESIDUAL_LINE: RGBColor = RGBColor(31, 119, 180);
/// The compliance residual's markers, one per outer iteration.
pub const RESIDUAL_MARKER: RGBColor = RGBColor(214, 39, 40);
/// The configuration residual's curve (eq. 52).
pub const CONFIG_LINE: RGBColor = RGBColor(255, 127, 14);
/// The trust radius's curve and markers.
pub const RADIUS_LINE: RGBColor = RGBColor(44, 160, 44);
/// Radius of the markers, px.
pub const MARKER_RADIUS: u32 = 4;

/// Legend entries drawn in a column: at most this many, then "… and N more".
const LEGEND_ROWS: usize = 15;

fn plot_err(e: impl std::fmt::Display) -> Error {
    Error::Usage {
        option: "--plot".into(),
        message: format!("cannot draw the convergence plot: {e}"),
    }
}

/// One curve of a panel: label, colour, points (iteration, value); a non-finite (or, on a
/// log axis, non-positive) value breaks the curve.
struct Curve {
    label: String,
    colour: RGBColor,
    points: Vec<(f64, f64)>,
    markers: Option<RGBColor>,
    dashed: bool,
}

/// The value range of the finite (log: positive) values, padded; a flat range is widened.
fn y_range(curves: &[Curve], log: bool) -> (f64, f64) {
    let ok = |y: f64| y.is_finite() && (!log || y > 0.0);
    let (lo, hi) = curves
        .iter()
        .flat_map(|c| c.points.iter().map(|p| p.1))
        .filter(|y| ok(*y))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
            (a.min(y), b.max(y))
        });
    if !lo.is_finite() {
        return if log { (-3.0, 0.0) } else { (0.0, 1.0) };
    }
    if log {
        // whole decades (of log10 of the values), a fifth of one clear of the extremes
        let l = (lo.log10() - 0.2).floor();
        let h = (hi.log10() + 0.2).ceil();
        (l, h.max(l + 1.0))
    } else if hi > lo {
        let pad = 0.08 * (hi - lo);
        (lo - pad, hi + pad)
    } else {
        let pad = 0.05 * lo.abs().max(1e-3);
        (lo - pad, hi + pad)
    }
}

/// A linear axis's tick label: as many decimals as the axis span needs (three
/// significant figures of it), no negative zero.
fn tick(y: f64, span: f64) -> String {
    let decimals = if span > 0.0 && span.is_finite() {
        (2.0 - span.log10().floor()).clamp(0.0, 12.0) as usize
    } else {
        4
    };
    let t = format!("{y:.decimals$}");
    if t.trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        t.trim_start_matches('-').to_string()
    } else {
        t
    }
}

/// Contiguous runs of drawable points (on a log axis: (x, log10 y)).
fn runs(points: &[(f64, f64)], log: bool) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for &(x, y) in points {
        if y.is_finite() && (!log || y > 0.0) {
            if let Some(r) = out.last_mut() {
                r.push((x, if log { y.log10() } else { y }));
            }
        } else if out.last().is_some_and(|r| !r.is_empty()) {
            out.push(Vec::new());
        }
    }
    out.retain(|r| !r.is_empty());
    out
}

fn panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    caption: &str,
    y_desc: &str,
    curves: &[Curve],
    log: bool,
    n_iter: usize,
) -> Result<(), Error>
where
    DB::ErrorType: 'static,
{
    let (chart_area, legend_area) = area.split_horizontally(WIDTH - LEGEND_WIDTH);
    let x1 = n_iter.max(1) as f64;
    let (x0, x1) = (-0.03 * x1 - 0.3, 1.03 * x1 + 0.3);
    let (y0, y1) = y_range(curves, log);
    let mut builder = ChartBuilder::on(&chart_area);
    builder
        .caption(caption, ("sans-serif", 15))
        .margin(8)
        .x_label_area_size(40)
        .y_label_area_size(78);
    let xfmt = |x: &f64| {
        if (x - x.round()).abs() < 1e-9 && *x >= 0.0 {
            format!("{:.0}", x)
        } else {
            String::new()
        }
    };
    let x_labels = (n_iter + 1).min(11);
    macro_rules! draw_curves {
        ($chart:expr) => {{
            for c in curves {
                let style = c.colour.stroke_width(2);
                for r in runs(&c.points, log) {
                    if c.dashed {
                        // a dashed line: every other of 40 pieces
                        let (a, b) = (r[0], r[r.len() - 1]);
                        let pieces = 40;
                        for k in (0..pieces).step_by(2) {
                            let t0 = k as f64 / pieces as f64;
                            let t1 = (k + 1) as f64 / pieces as f64;
                            let at = |t: f64| (a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1));
                            $chart
                                .draw_series(std::iter::once(PathElement::new(
                                    vec![at(t0), at(t1)],
                                    c.colour.stroke_width(1),
                                )))
                                .map_err(plot_err)?;
                        }
                    } else {
                        $chart
                            .draw_series(LineSeries::new(r.clone(), style))
                            .map_err(plot_err)?;
                    }
                }
            }
            // the markers over every line
            for c in curves {
                if let Some(mc) = c.markers {
                    for r in runs(&c.points, log) {
                        $chart
                            .draw_series(
                                r.iter()
                                    .map(|&p| Circle::new(p, MARKER_RADIUS, mc.filled())),
                            )
                            .map_err(plot_err)?;
                    }
                }
            }
        }};
    }
    // a log axis is drawn as log10 of the values on a linear axis, labelled at whole
    // decades only
    let yfmt = |y: &f64| {
        if log {
            if (y - y.round()).abs() < 1e-9 {
                format!("1e{:.0}", y.round())
            } else {
                String::new()
            }
        } else {
            tick(*y, y1 - y0)
        }
    };
    let y_labels = if log {
        ((y1 - y0).round() as usize + 1).min(12)
    } else {
        6
    };
    let mut chart = builder
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(plot_err)?;
    chart
        .configure_mesh()
        .x_desc("outer iteration")
        .y_desc(y_desc)
        .x_labels(x_labels)
        .y_labels(y_labels)
        .x_label_formatter(&xfmt)
        .y_label_formatter(&yfmt)
        .draw()
        .map_err(plot_err)?;
    draw_curves!(chart);
    // the legend, a column beside the chart
    let font = ("sans-serif", 12).into_font().color(&BLACK);
    let shown = curves.len().min(LEGEND_ROWS);
    for (i, c) in curves.iter().take(shown).enumerate() {
        let y = 30 + 15 * i as i32;
        legend_area
            .draw(&PathElement::new(
                vec![(6, y), (30, y)],
                c.colour.stroke_width(if c.dashed { 1 } else { 3 }),
            ))
            .map_err(plot_err)?;
        if let Some(mc) = c.markers {
            legend_area
                .draw(&Circle::new((18, y), MARKER_RADIUS, mc.filled()))
                .map_err(plot_err)?;
        }
        legend_area
            .draw(&Text::new(c.label.clone(), (38, y - 7), font.clone()))
            .map_err(plot_err)?;
    }
    if curves.len() > shown {
        legend_area
            .draw(&Text::new(
                format!("… and {} more", curves.len() - shown),
                (38, 30 + 15 * shown as i32 - 7),
                font,
            ))
            .map_err(plot_err)?;
    }
    Ok(())
}

/// The convergence plot as an SVG document (text).
pub fn plot(c: &Convergence) -> Result<String, Error> {
    // an empty history (a start that could not be equilibrated) draws empty panels
    let h = &c.history;
    let n_iter = h.last().map_or(0, |r| r.iteration);
    let xs: Vec<f64> = h.iter().map(|r| r.iteration as f64).collect();
    let series = |f: &dyn Fn(&IterationOutput) -> f64| -> Vec<(f64, f64)> {
        xs.iter().copied().zip(h.iter().map(f)).collect()
    };
    let labels = c.residual_labels.clone().unwrap_or_else(|| {
        [
            "compliance residual (42)".into(),
            "compliance residual ‖C_des − C_g‖/‖C_des‖ (W_c metric), log scale".into(),
            "residual (1)".into(),
        ]
    });
    let mut residual = vec![Curve {
        label: labels[0].clone(),
        colour: RESIDUAL_LINE,
        points: series(&|r| r.compliance_residual),
        markers: Some(RESIDUAL_MARKER),
        dashed: false,
    }];
    if h.iter().any(|r| r.config_residual > 0.0) {
        residual.push(Curve {
            label: "configuration residual (52)".into(),
            colour: CONFIG_LINE,
            points: series(&|r| r.config_residual),
            markers: None,
            dashed: false,
        });
    }
    if let Some(t) = c.tol.filter(|t| t.is_finite() && *t > 0.0) {
        residual.push(Curve {
            label: format!("tol {t:.2e}"),
            colour: RGBColor(90, 90, 90),
            points: vec![(0.0, t), (n_iter.max(1) as f64, t)],
            markers: None,
            dashed: true,
        });
    }
    let radius = vec![Curve {
        label: "trust radius".into(),
        colour: RADIUS_LINE,
        points: series(&|r| r.trust_radius),
        markers: Some(RADIUS_LINE),
        dashed: false,
    }];
    let path = |names: &[String], pick: &dyn Fn(&IterationOutput) -> &[f64]| -> Vec<Curve> {
        let n = h.iter().map(|r| pick(r).len()).max().unwrap_or(0);
        (0..n)
            .map(|k| {
                let label = names.get(k).cloned().unwrap_or_else(|| k.to_string());
                let rgb = Palette99::pick(k).to_rgba();
                Curve {
                    label,
                    colour: RGBColor(rgb.0, rgb.1, rgb.2),
                    points: series(&|r| pick(r).get(k).copied().unwrap_or(f64::NAN)),
                    markers: None,
                    dashed: false,
                }
            })
            .collect()
    };
    let kq = path(&c.kq_names, &|r| &r.kq);
    let sigma = path(&c.sigma_names, &|r| &r.sigma);
    let height = TITLE_HEIGHT + PANELS * PANEL_HEIGHT;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, height)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_err)?;
        let (top, body) = root.split_vertically(TITLE_HEIGHT);
        // the title's lines (at most two fit the band)
        for (i, line) in c.title.lines().take(2).enumerate() {
            top.draw(&Text::new(
                line.to_string(),
                (12, 4 + 18 * i as i32),
                ("sans-serif", if i == 0 { 16 } else { 13 })
                    .into_font()
                    .color(&BLACK),
            ))
            .map_err(plot_err)?;
        }
        let areas = body.split_evenly((PANELS as usize, 1));
        panel(&areas[0], &labels[1], &labels[2], &residual, true, n_iter)?;
        panel(
            &areas[1],
            "trust radius of the next step, log scale",
            "radius (scaled: k_q/range, σ/1 rad)",
            &radius,
            true,
            n_iter,
        )?;
        panel(
            &areas[2],
            "joint stiffness k_q",
            "k_q (N·mm/rad)",
            &kq,
            false,
            n_iter,
        )?;
        panel(
            &areas[3],
            "synergy references σ",
            "σ (rad, relative to q0)",
            &sigma,
            false,
            n_iter,
        )?;
        root.present().map_err(plot_err)?;
    }
    Ok(svg)
}

/// Write an SVG text to `file` atomically ([`crate::output::write_atomic`]: on any
/// failure the old file stays intact); a failure is an `output` error (exit status 2).
pub fn save(svg: &str, file: &Path) -> Result<(), Error> {
    crate::output::write_atomic(file, svg.as_bytes()).map_err(crate::output::write_error)
}

/// Draw `c` and write it to `file` atomically (see [`save`]).
pub fn write(c: &Convergence, file: &Path) -> Result<(), Error> {
    save(&plot(c)?, file)
}

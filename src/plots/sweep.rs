//! The sweep plot: the chosen C_g entries over a one- or two-axis grid, as SVG drawn with
//! plotters' SVG backend (`graspc sweep --plot FILE.svg`).

use graspc::errors::Error;
use graspc::loaded::LoadedModel;
use graspc::sweep::{Axis, usage};

/// The plotted values of a sweep: for every case, in order, the chosen C_g entries
/// (NaN for a case without an answer). 8 bytes per entry per case; the grid coordinates
/// are recomputed from the case's index, not kept.
#[derive(Debug, Clone, Default)]
pub struct PlotValues {
    /// The flattening's indices of the plotted entries.
    pub entries: Vec<usize>,
    /// `entries.len()` values per case, case after case.
    pub values: Vec<f64>,
}

impl PlotValues {
    /// Keep `entries` of every answer.
    pub fn new(entries: Vec<usize>) -> Self {
        PlotValues {
            entries,
            values: Vec::new(),
        }
    }
    /// Add the next case's answer (`None`: no answer).
    pub fn push(&mut self, flat: Option<&[f64]>) {
        for &e in &self.entries {
            self.values
                .push(flat.and_then(|f| f.get(e).copied()).unwrap_or(f64::NAN));
        }
    }
    /// The number of cases held.
    pub fn len(&self) -> usize {
        self.values.len() / self.entries.len().max(1)
    }
    /// Whether no case is held.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }
    /// The `p`-th plotted entry of case `k`.
    pub fn get(&self, k: usize, p: usize) -> f64 {
        self.values[k * self.entries.len() + p]
    }
}

/// Most cases `--plot` draws (1 000 000): 8 bytes per plotted entry per case are kept
/// while the sweep runs, and the SVG carries every point (≈ 15 bytes each), so a larger
/// grid would make a figure no viewer opens.
pub const MAX_PLOT_CASES: usize = 1_000_000;

/// An SVG figure of the chosen C_g entries over a one- or two-axis grid: one panel per
/// entry, x the last (fastest) axis, one curve per value of the first axis for a
/// two-axis grid. Cases without an answer leave gaps.
///
/// `data` holds the plotted values of every case of the grid, in order (case `k` has the
/// coordinates [`graspc::sweep::grid_coords`]`(axes, k)`); `names` the entries' names.
pub fn plot_svg(
    model: &LoadedModel,
    axes: &[Axis],
    data: &PlotValues,
    names: &[String],
) -> Result<String, Error> {
    use plotters::prelude::*;
    let err = |e: String| usage("--plot", e);
    let entries = &data.entries;
    let panels = entries.len().max(1);
    let (w, h) = (720u32, 260 * panels as u32);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| err(e.to_string()))?;
        let areas = root.split_evenly((panels, 1));
        let xa = axes.last().ok_or_else(|| err("no grid axis".into()))?;
        // a one-axis grid is one curve; a two-axis grid one curve per value of the
        // first axis, its cases contiguous (the last axis varies fastest)
        let families: Vec<f64> = if axes.len() == 2 {
            axes[0].values().collect()
        } else {
            vec![f64::NAN]
        };
        let per_curve = if axes.len() == 2 { xa.n } else { data.len() };
        let (x0, x1) = (xa.start.min(xa.stop), xa.start.max(xa.stop));
        let (x0, x1) = if x0 == x1 {
            (x0 - 0.5, x1 + 0.5)
        } else {
            (x0, x1)
        };
        for (pi, area) in areas.iter().enumerate().take(entries.len()) {
            let (mut y0, mut y1) = (0..data.len())
                .map(|k| data.get(k, pi))
                .filter(|y| y.is_finite())
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
                    (a.min(y), b.max(y))
                });
            if !y0.is_finite() {
                (y0, y1) = (0.0, 1.0);
            }
            let pad = if y1 > y0 {
                0.05 * (y1 - y0)
            } else {
                0.5 * y0.abs().max(1e-12)
            };
            let mut chart = ChartBuilder::on(area)
                .caption(
                    format!("{} of {}", names[pi], model.name()),
                    ("sans-serif", 16),
                )
                .margin(10)
                .x_label_area_size(35)
                .y_label_area_size(70)
                .build_cartesian_2d(x0..x1, (y0 - pad)..(y1 + pad))
                .map_err(|e| err(e.to_string()))?;
            chart
                .configure_mesh()
                .x_desc(axis_label(xa))
                .draw()
                .map_err(|e| err(e.to_string()))?;
            for (fi, &fv) in families.iter().enumerate() {
                let color = Palette99::pick(fi).to_rgba();
                // one curve per family value; a case without an answer breaks it
                let mut segments: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
                let from = fi * per_curve;
                for k in from..(from + per_curve).min(data.len()) {
                    let y = data.get(k, pi);
                    if y.is_finite() {
                        if let Some(s) = segments.last_mut() {
                            s.push((xa.value(k - from), y));
                        }
                    } else {
                        segments.push(Vec::new());
                    }
                }
                let mut labelled = false;
                for s in segments.into_iter().filter(|s| !s.is_empty()) {
                    let series = chart
                        .draw_series(LineSeries::new(s, color.stroke_width(2)))
                        .map_err(|e| err(e.to_string()))?;
                    if axes.len() == 2 && !labelled {
                        series.label(format!("{} = {fv:.4}", axes[0].name)).legend(
                            move |(x, y)| {
                                PathElement::new(vec![(x, y), (x + 16, y)], color.stroke_width(2))
                            },
                        );
                        labelled = true;
                    }
                }
            }
            if axes.len() == 2 && families.len() <= 12 {
                chart
                    .configure_series_labels()
                    .background_style(WHITE.mix(0.8))
                    .border_style(BLACK)
                    .draw()
                    .map_err(|e| err(e.to_string()))?;
            }
        }
        root.present().map_err(|e| err(e.to_string()))?;
    }
    Ok(svg)
}

fn axis_label(a: &Axis) -> String {
    format!("{} ({})", a.name, a.part.unit())
}

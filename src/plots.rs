//! PNG figures with plotters: the spraying heat maps (paper Fig. 6) and the timing plots
//! (paper Fig. 7). Text is drawn with the bundled DejaVu Sans (assets/fonts), registered once,
//! so no system font library is needed.

use std::path::Path;
use std::sync::Once;

use anyhow::{Result, anyhow};
use plotters::prelude::*;
use plotters::style::colors::colormaps::ViridisRGB;

use crate::scenarios::spray::{Deposition, ModeRun, TimingSeries};

const FONT: &[u8] = include_bytes!("../assets/fonts/DejaVuSans.ttf");

fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The bundled file is a valid TrueType font; a failure here is a packaging bug.
        if plotters::style::register_font("sans-serif", FontStyle::Normal, FONT).is_err() {
            panic!("the bundled DejaVu Sans does not load");
        }
    });
}

fn plot_error<E: std::fmt::Display>(path: &Path) -> impl Fn(E) -> anyhow::Error + '_ {
    move |e| anyhow!("cannot draw '{}': {e}", path.display())
}

/// One panel per mode: the thickness as a colour map, the human path in white, the sprayed
/// path in red, one colour bar for all panels (in nominal layers).
pub fn spray_heatmaps(path: &Path, runs: &[ModeRun], input: &[Vec<f64>], wall: [f64; 2], layer: f64) -> Result<()> {
    register_font();
    let err = plot_error(path);
    let panel = 520u32;
    let height = (panel as f64 * wall[1] / wall[0]) as u32 + 90;
    let root = BitMapBackend::new(path, (panel * runs.len() as u32 + 110, height)).into_drawing_area();
    root.fill(&WHITE).map_err(&err)?;
    let (panels, bar) = root.split_horizontally(panel * runs.len() as u32);
    let top = runs.iter().map(|r| max_thickness(&r.deposition)).fold(0.0, f64::max) / layer;
    for (area, run) in panels.split_evenly((1, runs.len())).iter().zip(runs) {
        let title = format!(
            "{}: coverage {:.0}%, overlap {:.0}%, CV {:.2}",
            run.metrics.mode,
            100.0 * run.metrics.coverage,
            100.0 * run.metrics.overlap,
            run.metrics.thickness_cv
        );
        let mut chart = ChartBuilder::on(area)
            .caption(title, ("sans-serif", 15))
            .margin(8)
            .x_label_area_size(30)
            .y_label_area_size(40)
            .build_cartesian_2d(0.0..wall[0], 0.0..wall[1])
            .map_err(&err)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("a (m)")
            .y_desc("b (m)")
            .label_style(("sans-serif", 12))
            .draw()
            .map_err(&err)?;
        let d = &run.deposition;
        chart
            .draw_series((0..d.rows).flat_map(|r| {
                (0..d.columns).map(move |c| {
                    let t = d.thickness[r * d.columns + c] / layer;
                    let color = ViridisRGB::get_color_normalized(t.min(top), 0.0, top.max(1e-9));
                    let (x, y) = (c as f64 * d.cell, r as f64 * d.cell);
                    Rectangle::new([(x, y), (x + d.cell, y + d.cell)], color.filled())
                })
            }))
            .map_err(&err)?;
        chart.draw_series(LineSeries::new(input.iter().map(|p| (p[0], p[1])), WHITE.stroke_width(2))).map_err(&err)?;
        chart
            .draw_series(LineSeries::new(run.cycles.iter().map(|c| (c.reached[0], c.reached[1])), RED.stroke_width(1)))
            .map_err(&err)?;
    }
    // The colour bar, in nominal layers.
    let mut chart = ChartBuilder::on(&bar)
        .caption("layers", ("sans-serif", 14))
        .margin(8)
        .margin_top(40)
        .x_label_area_size(10)
        .y_label_area_size(40)
        .build_cartesian_2d(0.0..1.0, 0.0..top)
        .map_err(&err)?;
    chart.configure_mesh().disable_mesh().disable_x_axis().y_label_style(("sans-serif", 13)).draw().map_err(&err)?;
    let steps = 100;
    chart
        .draw_series((0..steps).map(|i| {
            let (lo, hi) = (top * i as f64 / steps as f64, top * (i + 1) as f64 / steps as f64);
            Rectangle::new([(0.0, lo), (1.0, hi)], ViridisRGB::get_color_normalized(lo, 0.0, top.max(1e-9)).filled())
        }))
        .map_err(&err)?;
    root.present().map_err(&err)?;
    Ok(())
}

fn max_thickness(d: &Deposition) -> f64 {
    d.thickness.iter().copied().fold(0.0, f64::max)
}

/// Time per cycle against the number of points in the history, one line per formulation;
/// `phase` picks the set-up or the solve time.
pub fn timing_plot(path: &Path, series: &[TimingSeries], phase: &str) -> Result<()> {
    register_font();
    let err = plot_error(path);
    let value = |s: &TimingSeries, t: usize| if phase == "setup" { s.setup_us[t] } else { s.solve_us[t] };
    let points = series.iter().flat_map(|s| s.points.iter().copied()).max().unwrap_or(1) as f64;
    let top = series.iter().flat_map(|s| (0..s.points.len()).map(move |t| value(s, t))).fold(0.0, f64::max) * 1.05;
    let root = BitMapBackend::new(path, (760, 480)).into_drawing_area();
    root.fill(&WHITE).map_err(&err)?;
    let caption = if phase == "setup" { "set-up phase per cycle" } else { "solver phase per cycle" };
    if phase == "setup" {
        let mut chart = ChartBuilder::on(&root)
            .caption(caption, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..points.max(1.0), 0.0..top.max(1e-3))
            .map_err(&err)?;
        draw_timing_series(&mut chart, series, &value, path)?;
    } else {
        // Log scale: the two formulations' solve times differ by orders of magnitude.
        let bottom = series.iter().flat_map(|s| (0..s.points.len()).map(move |t| value(s, t))).fold(f64::MAX, f64::min);
        let mut chart = ChartBuilder::on(&root)
            .caption(caption, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..points.max(1.0), ((0.8 * bottom).max(1e-3)..top.max(1e-2)).log_scale())
            .map_err(&err)?;
        draw_timing_series(&mut chart, series, &value, path)?;
    }
    root.present().map_err(&err)?;
    Ok(())
}

fn draw_timing_series<'a, Y>(
    chart: &mut ChartContext<'a, BitMapBackend<'a>, Cartesian2d<plotters::coord::types::RangedCoordf64, Y>>,
    series: &[TimingSeries],
    value: &dyn Fn(&TimingSeries, usize) -> f64,
    path: &Path,
) -> Result<()>
where
    Y: Ranged<ValueType = f64> + plotters::coord::ranged1d::ValueFormatter<f64>,
{
    let err = plot_error(path);
    chart
        .configure_mesh()
        .x_desc("points in the scene (environment history)")
        .y_desc("time (us), median over repetitions")
        .label_style(("sans-serif", 13))
        .draw()
        .map_err(&err)?;
    for (s, color) in series.iter().zip([RED, BLUE]) {
        chart
            .draw_series(LineSeries::new((0..s.points.len()).map(|t| (s.points[t] as f64, value(s, t))), color))
            .map_err(&err)?
            .label(format!("{} ({:.1} ± {:.1} iterations)", s.formulation, s.mean_iterations, s.sd_iterations))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
    }
    chart.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw().map_err(&err)?;
    Ok(())
}

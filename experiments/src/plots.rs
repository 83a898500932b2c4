//! PNG figures with plotters: the spraying heat maps (paper Fig. 6) and the timing plots
//! (paper Fig. 7). Text is drawn with the bundled DejaVu Sans (assets/fonts), registered once,
//! so no system font library is needed.

use std::path::Path;
use std::sync::Once;

use anyhow::{Result, anyhow};
use plotters::prelude::*;
use plotters::style::colors::colormaps::ViridisRGB;

use crate::spray::{Deposition, ModeRun, TimingSeries};

const FONT: &[u8] = include_bytes!("../../assets/fonts/DejaVuSans.ttf");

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
    // Drawn beside `path` and renamed over it once whole: a failed plot leaves no broken PNG.
    oxotica_core::files::write_through(path, |partial| {
        register_font();
        let err = plot_error(path);
        let panel = 520u32;
        let height = (panel as f64 * wall[1] / wall[0]) as u32 + 90;
        let root = BitMapBackend::new(partial, (panel * runs.len() as u32 + 110, height)).into_drawing_area();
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
            chart
                .draw_series(LineSeries::new(input.iter().map(|p| (p[0], p[1])), WHITE.stroke_width(2)))
                .map_err(&err)?;
            chart
                .draw_series(LineSeries::new(
                    run.cycles.iter().map(|c| (c.reached[0], c.reached[1])),
                    RED.stroke_width(1),
                ))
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
        chart
            .configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_label_style(("sans-serif", 13))
            .draw()
            .map_err(&err)?;
        let steps = 100;
        chart
            .draw_series((0..steps).map(|i| {
                let (lo, hi) = (top * i as f64 / steps as f64, top * (i + 1) as f64 / steps as f64);
                Rectangle::new(
                    [(0.0, lo), (1.0, hi)],
                    ViridisRGB::get_color_normalized(lo, 0.0, top.max(1e-9)).filled(),
                )
            }))
            .map_err(&err)?;
        root.present().map_err(&err)?;
        Ok(())
    })
}

fn max_thickness(d: &Deposition) -> f64 {
    d.thickness.iter().copied().fold(0.0, f64::max)
}

/// Time per cycle against the number of points in the history, one line per formulation;
/// `phase` picks the set-up or the solve time.
pub fn timing_plot(path: &Path, series: &[TimingSeries], phase: &str) -> Result<()> {
    // Drawn beside `path` and renamed over it once whole: a failed plot leaves no broken PNG.
    oxotica_core::files::write_through(path, |partial| {
        register_font();
        let err = plot_error(path);
        let value = |s: &TimingSeries, t: usize| if phase == "setup" { s.setup_us[t] } else { s.solve_us[t] };
        let points = series.iter().flat_map(|s| s.points.iter().copied()).max().unwrap_or(1) as f64;
        let top = series.iter().flat_map(|s| (0..s.points.len()).map(move |t| value(s, t))).fold(0.0, f64::max) * 1.05;
        let root = BitMapBackend::new(partial, (760, 480)).into_drawing_area();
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
            let bottom =
                series.iter().flat_map(|s| (0..s.points.len()).map(move |t| value(s, t))).fold(f64::MAX, f64::min);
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
    })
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

/// Completion time per mode, mean and spread over the trials (paper Fig. 4).
pub fn grasp_times(path: &Path, summaries: &[crate::grasp::ModeSummary]) -> Result<()> {
    // Drawn beside `path` and renamed over it once whole: a failed plot leaves no broken PNG.
    oxotica_core::files::write_through(path, |partial| {
        register_font();
        let err = plot_error(path);
        let root = BitMapBackend::new(partial, (520, 420)).into_drawing_area();
        root.fill(&WHITE).map_err(&err)?;
        let top = summaries.iter().map(|s| s.completion_time_mean + s.completion_time_sd).fold(0.0, f64::max) * 1.2;
        let mut chart = ChartBuilder::on(&root)
            .caption("completion time (mean ± sd over trials)", ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..summaries.len() as f64, 0.0..top.max(1.0))
            .map_err(&err)?;
        let labels: Vec<String> = summaries.iter().map(|s| s.mode.clone()).collect();
        chart
            .configure_mesh()
            .disable_x_mesh()
            .x_labels(summaries.len() * 2 + 1)
            .x_label_formatter(&|x| {
                let i = (x - 0.5).round();
                if (x - 0.5 - i).abs() < 1e-6 && i >= 0.0 {
                    labels.get(i as usize).cloned().unwrap_or_default()
                } else {
                    String::new()
                }
            })
            .y_desc("seconds")
            .label_style(("sans-serif", 13))
            .draw()
            .map_err(&err)?;
        for (i, s) in summaries.iter().enumerate() {
            let x = i as f64;
            let colour = if i == 0 { RGBColor(200, 90, 60) } else { RGBColor(60, 120, 200) };
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(x + 0.2, 0.0), (x + 0.8, s.completion_time_mean)],
                    colour.filled(),
                )))
                .map_err(&err)?;
            let (lo, hi) =
                (s.completion_time_mean - s.completion_time_sd, s.completion_time_mean + s.completion_time_sd);
            chart.draw_series(LineSeries::new([(x + 0.5, lo), (x + 0.5, hi)], BLACK.stroke_width(2))).map_err(&err)?;
            chart
                .draw_series(std::iter::once(Text::new(
                    format!("{:.1} s", s.completion_time_mean),
                    (x + 0.32, hi + top * 0.03),
                    ("sans-serif", 14),
                )))
                .map_err(&err)?;
        }
        root.present().map_err(&err)?;
        Ok(())
    })
}

/// Top view of one trial's end-effector path per mode among the objects (coloured squares),
/// the posts (black) and the bin (grey).
pub fn grasp_paths(
    path: &Path,
    trials: &[&crate::grasp::Trial],
    state: &crate::grasp::GraspState,
    bin: &crate::grasp::BinConfig,
) -> Result<()> {
    // Drawn beside `path` and renamed over it once whole: a failed plot leaves no broken PNG.
    oxotica_core::files::write_through(path, |partial| {
        register_font();
        let err = plot_error(path);
        let root = BitMapBackend::new(partial, (1000, 520)).into_drawing_area();
        root.fill(&WHITE).map_err(&err)?;
        for (area, trial) in root.split_evenly((1, trials.len().max(1))).iter().zip(trials) {
            let mut chart = ChartBuilder::on(area)
                .caption(format!("{}: {:.1} s", trial.mode, trial.completion_time), ("sans-serif", 16))
                .margin(10)
                .x_label_area_size(30)
                .y_label_area_size(40)
                .build_cartesian_2d(0.1..0.75, -0.65..0.55)
                .map_err(&err)?;
            chart
                .configure_mesh()
                .x_desc("x (m)")
                .y_desc("y (m)")
                .label_style(("sans-serif", 12))
                .draw()
                .map_err(&err)?;
            let (bx, by, hx, hy) = (bin.centre[0], bin.centre[1], bin.half_size[0], bin.half_size[1]);
            chart
                .draw_series(std::iter::once(Rectangle::new(
                    [(bx - hx, by - hy), (bx + hx, by + hy)],
                    RGBColor(190, 190, 190).filled(),
                )))
                .map_err(&err)?;
            chart
                .draw_series(state.objects.iter().map(|o| {
                    let (x, y) = (o.pose.translation.x, o.pose.translation.y);
                    let [r, g, b] = o.colour;
                    Rectangle::new([(x - 0.025, y - 0.025), (x + 0.025, y + 0.025)], RGBColor(r, g, b).filled())
                }))
                .map_err(&err)?;
            chart
                .draw_series(
                    state
                        .posts
                        .iter()
                        .map(|(_, _, pose)| Circle::new((pose.translation.x, pose.translation.y), 6, BLACK.filled())),
                )
                .map_err(&err)?;
            chart
                .draw_series(LineSeries::new(
                    trial.path.iter().map(|p| (p[0], p[1])),
                    RGBColor(60, 60, 60).stroke_width(1),
                ))
                .map_err(&err)?;
        }
        root.present().map_err(&err)?;
        Ok(())
    })
}

/// One trajectory's path of a frame, for [`trajectory_paths`].
pub struct FramePath {
    pub label: String,
    pub colour: [u8; 3],
    /// The frame's position at each state, the start first.
    pub points: Vec<[f64; 3]>,
}

/// A round obstacle seen from above: centre, radius, and the height of its top.
pub struct Post {
    pub centre: [f64; 2],
    pub radius: f64,
    pub top: f64,
}

/// Two panels: the paths seen from above with the posts, and their height over the steps with
/// the posts' tops.
pub fn trajectory_paths(path: &Path, title: &str, paths: &[FramePath], posts: &[Post]) -> Result<()> {
    // Drawn beside `path` and renamed over it once whole: a failed plot leaves no broken PNG.
    oxotica_core::files::write_through(path, |partial| {
        register_font();
        let err = plot_error(path);
        let root = BitMapBackend::new(partial, (1100, 520)).into_drawing_area();
        root.fill(&WHITE).map_err(&err)?;
        let root = root.titled(title, ("sans-serif", 18)).map_err(&err)?;
        let (left, right) = root.split_horizontally(560);
        // The top view's extent: every point and post, with a margin, square.
        let xs = paths.iter().flat_map(|p| p.points.iter().map(|q| q[0])).chain(posts.iter().map(|p| p.centre[0]));
        let ys = paths.iter().flat_map(|p| p.points.iter().map(|q| q[1])).chain(posts.iter().map(|p| p.centre[1]));
        let (x0, x1) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
        let (y0, y1) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
        let half = 0.5 * (x1 - x0).max(y1 - y0) + 0.05;
        let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
        let mut top = ChartBuilder::on(&left)
            .caption("from above", ("sans-serif", 15))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(45)
            .build_cartesian_2d(cx - half..cx + half, cy - half..cy + half)
            .map_err(&err)?;
        top.configure_mesh().x_desc("x (m)").y_desc("y (m)").label_style(("sans-serif", 12)).draw().map_err(&err)?;
        for post in posts {
            let circle = (0..=48).map(|k| {
                let a = k as f64 / 48.0 * std::f64::consts::TAU;
                (post.centre[0] + post.radius * a.cos(), post.centre[1] + post.radius * a.sin())
            });
            top.draw_series(std::iter::once(Polygon::new(circle.collect::<Vec<_>>(), RGBColor(90, 90, 90).filled())))
                .map_err(&err)?;
        }
        let start = paths.first().and_then(|p| p.points.first()).map(|q| (q[0], q[1]));
        for p in paths {
            let colour = RGBColor(p.colour[0], p.colour[1], p.colour[2]);
            top.draw_series(LineSeries::new(p.points.iter().map(|q| (q[0], q[1])), colour.stroke_width(2)))
                .map_err(&err)?
                .label(p.label.as_str())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], colour.stroke_width(2)));
            top.draw_series(p.points.iter().map(|q| Circle::new((q[0], q[1]), 2, colour.filled()))).map_err(&err)?;
        }
        if let Some(s) = start {
            top.draw_series(std::iter::once(Circle::new(s, 5, BLACK.filled()))).map_err(&err)?;
        }
        top.configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .label_font(("sans-serif", 12))
            .draw()
            .map_err(&err)?;
        let steps = paths.iter().map(|p| p.points.len()).max().unwrap_or(1).saturating_sub(1).max(1);
        let zs = paths.iter().flat_map(|p| p.points.iter().map(|q| q[2])).chain(posts.iter().map(|p| p.top));
        let (z0, z1) = zs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
        let mut side = ChartBuilder::on(&right)
            .caption("height over the steps (dashed: the posts' tops)", ("sans-serif", 15))
            .margin(10)
            .x_label_area_size(30)
            .y_label_area_size(45)
            .build_cartesian_2d(0.0..steps as f64, z0 - 0.03..z1 + 0.03)
            .map_err(&err)?;
        side.configure_mesh().x_desc("step").y_desc("z (m)").label_style(("sans-serif", 12)).draw().map_err(&err)?;
        for post in posts {
            side.draw_series(DashedLineSeries::new(
                [(0.0, post.top), (steps as f64, post.top)],
                6,
                4,
                RGBColor(90, 90, 90).stroke_width(1),
            ))
            .map_err(&err)?;
        }
        for p in paths {
            let line = p.points.iter().enumerate().map(|(t, q)| (t as f64, q[2]));
            side.draw_series(LineSeries::new(line, RGBColor(p.colour[0], p.colour[1], p.colour[2]).stroke_width(2)))
                .map_err(&err)?;
        }
        root.present().map_err(&err)?;
        Ok(())
    })
}

/// A model-predictive loop over time, three panels sharing the time axis: how far the frame is
/// from the reference, each cycle's compute time against the 1 ms budget of a 1 kHz loop, and
/// each actuated joint's torque over its limit.
pub fn mpc_cycles(path: &Path, title: &str, report: &oxotica_problems::mpc::MpcReport) -> Result<()> {
    // Drawn beside `path` and renamed over it once whole: a failed plot leaves no broken PNG.
    oxotica_core::files::write_through(path, |partial| {
        register_font();
        let err = plot_error(path);
        let root = BitMapBackend::new(partial, (900, 860)).into_drawing_area();
        root.fill(&WHITE).map_err(&err)?;
        let root = root.titled(title, ("sans-serif", 18)).map_err(&err)?;
        let panels = root.split_evenly((3, 1));
        let cycles = &report.cycles;
        let end = cycles.last().map_or(1.0, |c| c.time).max(1e-3);
        let panel = |area, caption: &str, y: std::ops::Range<f64>, y_desc: &str| {
            let mut chart = ChartBuilder::on(area)
                .caption(caption, ("sans-serif", 15))
                .margin(8)
                .x_label_area_size(30)
                .y_label_area_size(60)
                .build_cartesian_2d(0.0..end, y)
                .map_err(&err)?;
            chart
                .configure_mesh()
                .x_desc("time (s)")
                .y_desc(y_desc)
                .label_style(("sans-serif", 12))
                .draw()
                .map_err(&err)?;
            Ok::<_, anyhow::Error>(chart)
        };
        let top_error = cycles.iter().map(|c| c.error * 1e3).fold(0.0, f64::max).max(1e-3) * 1.1;
        let caption = format!(
            "tracking: mean {:.2} mm, max {:.2} mm after the start-up",
            report.mean_error * 1e3,
            report.max_error * 1e3
        );
        let mut chart = panel(&panels[0], &caption, 0.0..top_error, "distance (mm)")?;
        chart.draw_series(LineSeries::new(cycles.iter().map(|c| (c.time, c.error * 1e3)), BLUE)).map_err(&err)?;
        // The first cycle solves to convergence: its time is reported apart, not drawn.
        let computed: Vec<(f64, f64)> = cycles.iter().skip(1).map(|c| (c.time, c.compute * 1e3)).collect();
        let top_compute = computed.iter().map(|p| p.1).fold(1.0, f64::max) * 1.1;
        let caption = format!(
            "cycle time: median {:.3} ms, p95 {:.3} ms (dashed: 1 ms)",
            report.median_compute * 1e3,
            report.p95_compute * 1e3
        );
        let mut chart = panel(&panels[1], &caption, 0.0..top_compute, "compute (ms)")?;
        chart.draw_series(LineSeries::new(computed, RED)).map_err(&err)?;
        chart
            .draw_series(DashedLineSeries::new([(0.0, 1.0), (end, 1.0)], 6, 4, BLACK.stroke_width(1)))
            .map_err(&err)?;
        let joints = cycles.first().map_or(0, |c| c.torque.len());
        let (caption, scale): (String, Vec<f64>) = match &report.torque_limits {
            Some(limits) => ("torque / limit per actuated joint".into(), limits.iter().map(|l| 1.0 / l).collect()),
            None => ("torque per actuated joint (N m; no limits)".into(), vec![1.0; joints]),
        };
        let reach =
            cycles.iter().flat_map(|c| c.torque.iter().zip(&scale).map(|(u, s)| (u * s).abs())).fold(1e-3, f64::max);
        let bound = if report.torque_limits.is_some() { reach.max(1.0) } else { reach } * 1.05;
        let mut chart = panel(&panels[2], &caption, -bound..bound, "")?;
        for (j, s) in scale.iter().enumerate() {
            let colour = Palette99::pick(j).to_rgba();
            chart
                .draw_series(LineSeries::new(cycles.iter().map(|c| (c.time, c.torque[j] * s)), colour))
                .map_err(&err)?
                .label(format!("u{j}"))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], colour));
        }
        chart.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw().map_err(&err)?;
        root.present().map_err(&err)?;
        Ok(())
    })
}

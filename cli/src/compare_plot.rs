//! The PNG of `compare-rapier`: per run that moves, the convergence study (log–log),
//! rapier's position difference from the reference and the energy balance over time;
//! then q̈ in motion against the step. Drawn with plotters and the embedded DejaVu Sans, like
//! `simulate`'s plot.

use std::path::Path;

use lagrange_rapier::compare::{ConvergenceRow, Run, Trajectory, Validation, step_label};
use plotters::coord::Shift;
use plotters::prelude::*;

/// Why the plot could not be drawn.
#[derive(Debug, thiserror::Error)]
#[error("cannot draw {path}: {message}")]
pub struct PlotError {
    /// The PNG.
    pub path: String,
    /// What went wrong.
    pub message: String,
}

type Area<'a> = DrawingArea<BitMapBackend<'a>, Shift>;
type Fail<'a> = &'a dyn Fn(&dyn std::fmt::Display) -> PlotError;

/// A named series of (x, y) points.
struct Series {
    name: String,
    points: Vec<(f64, f64)>,
}

/// Draws `validation` into the PNG `path`.
pub fn draw(validation: &Validation, path: &Path) -> Result<(), PlotError> {
    let fail = |e: &dyn std::fmt::Display| PlotError { path: path.display().to_string(), message: e.to_string() };
    crate::font::register();
    // A run that rests in an equilibrium has nothing to show.
    let runs: Vec<&Run> = validation.runs.iter().filter(|r| r.convergence.moved).collect();
    let panels = 3 * runs.len() + 1;
    let root = BitMapBackend::new(path, (1000, 300 * panels as u32 + 40)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| fail(&e))?;
    let root = root
        .titled(&format!("{}: Lagrange against rapier3d multibody joints", validation.model), ("sans-serif", 26))
        .map_err(|e| fail(&e))?;
    let areas = root.split_evenly((panels, 1));
    for (run, areas) in runs.iter().zip(areas.chunks(3)) {
        convergence_panel(&areas[0], run, &fail)?;
        difference_panel(&areas[1], run, &fail)?;
        energy_panel(&areas[2], run, &fail)?;
    }
    let motion = vec![
        Series {
            name: "rapier, one substep".into(),
            points: validation.in_motion.iter().map(|c| (c.dt, c.max_rel_error)).collect(),
        },
        Series { name: "tolerance".into(), points: validation.in_motion.iter().map(|c| (c.dt, c.tolerance)).collect() },
    ];
    let title = "accelerations in motion: |qdd_rapier − qdd_ours|∞ / max(1, |qdd_ours|∞) against the step";
    log_log(&areas[panels - 1], title, "step [s]", &motion, &fail)?;
    root.present().map_err(|e| fail(&e))
}

fn convergence_panel(area: &Area, run: &Run, fail: Fail) -> Result<(), PlotError> {
    let c = &run.convergence;
    let column = |name: String, pick: fn(&ConvergenceRow) -> f64| Series {
        name,
        points: c.rows.iter().map(|r| (r.dt, pick(r))).collect(),
    };
    let series = vec![
        column(format!("rapier, one substep (order {:.2})", c.rapier_order), |r| r.rapier_error),
        column(format!("rapier, 4 substeps (order {:.2})", c.rapier_default_order), |r| r.rapier_default_error),
        column(format!("Lagrange euler (order {:.2})", c.euler_order), |r| r.euler_error),
        column("Lagrange rk4".into(), |r| r.rk4_error),
    ];
    let title = format!("{}: largest position error [rad or m] against the step", run.name);
    log_log(area, &title, "step [s]", &series, fail)
}

fn difference_panel(area: &Area, run: &Run, fail: Fail) -> Result<(), PlotError> {
    let c = &run.convergence;
    let (rapier, reference) = (&c.rapier, &c.reference);
    let stride = (rapier.dt / reference.dt).round().max(1.0) as usize;
    let joints = rapier.q.first().map_or(0, Vec::len);
    let series: Vec<Series> = (0..joints)
        .map(|j| Series {
            name: format!("joint {}", j + 1),
            points: rapier
                .q
                .iter()
                .enumerate()
                .filter_map(|(k, q)| reference.q.get(k * stride).map(|r| (rapier.time[k], q[j] - r[j])))
                .collect(),
        })
        .collect();
    let title = format!("{}: rapier − reference at dt = {} s, one substep [rad or m]", run.name, step_label(rapier.dt));
    linear(area, &title, &series, fail)
}

fn energy_panel(area: &Area, run: &Run, fail: Fail) -> Result<(), PlotError> {
    let c = &run.convergence;
    let balance = |name: &str, t: &Trajectory| {
        let e0 = t.energy.first().copied().unwrap_or(0.0);
        Series {
            name: name.to_string(),
            points: t.time.iter().zip(t.energy.iter().zip(&t.work)).map(|(s, (e, w))| (*s, e - e0 - w)).collect(),
        }
    };
    let series = vec![
        balance("rapier, one substep", &c.rapier),
        balance("rapier, 4 substeps", &c.rapier_default),
        balance("reference (Dormand–Prince)", &c.reference),
    ];
    let title = format!("{}: energy balance E(t) − E(0) − W(t) [J] at dt = {} s", run.name, step_label(c.rapier.dt));
    linear(area, &title, &series, fail)
}

/// Lines against time on linear axes.
fn linear(area: &Area, title: &str, series: &[Series], fail: Fail) -> Result<(), PlotError> {
    let xs = series.iter().flat_map(|s| s.points.iter().map(|p| p.0));
    let (x0, x1) = bounds(xs, false);
    let (y0, y1) = bounds(series.iter().flat_map(|s| s.points.iter().map(|p| p.1)), false);
    let mut chart = ChartBuilder::on(area)
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(80)
        .caption(title, ("sans-serif", 18))
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| fail(&e))?;
    let span = (y1 - y0).abs().max(y0.abs()).max(y1.abs());
    let y_label = |y: &f64| if (1e-2..1e4).contains(&span) { format!("{y:.3}") } else { format!("{y:.1e}") };
    chart
        .configure_mesh()
        .x_desc("time [s]")
        .y_label_formatter(&y_label)
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(|e| fail(&e))?;
    for (j, s) in series.iter().enumerate() {
        let color = Palette99::pick(j).to_rgba();
        chart
            .draw_series(LineSeries::new(s.points.iter().copied(), color.stroke_width(2)))
            .map_err(|e| fail(&e))?
            .label(s.name.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
    }
    legend(&mut chart, SeriesLabelPosition::UpperRight, fail)
}

/// Lines with markers on log–log axes (points that are zero or not finite left out).
fn log_log(area: &Area, title: &str, x_desc: &str, series: &[Series], fail: Fail) -> Result<(), PlotError> {
    let shown: Vec<Vec<(f64, f64)>> = series
        .iter()
        .map(|s| s.points.iter().copied().filter(|(x, y)| *x > 0.0 && *y > 0.0 && y.is_finite()).collect())
        .collect();
    let (x0, x1) = bounds(shown.iter().flatten().map(|p| p.0), true);
    let (y0, y1) = bounds(shown.iter().flatten().map(|p| p.1), true);
    let mut chart = ChartBuilder::on(area)
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(80)
        .caption(title, ("sans-serif", 18))
        .build_cartesian_2d((x0..x1).log_scale(), (y0..y1).log_scale())
        .map_err(|e| fail(&e))?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .x_label_formatter(&|x| format!("{x:.0e}"))
        .y_label_formatter(&|y| format!("{y:.0e}"))
        .label_style(("sans-serif", 14))
        .draw()
        .map_err(|e| fail(&e))?;
    for (j, (s, points)) in series.iter().zip(&shown).enumerate() {
        let color = Palette99::pick(j).to_rgba();
        chart
            .draw_series(LineSeries::new(points.iter().copied(), color.stroke_width(2)))
            .map_err(|e| fail(&e))?
            .label(s.name.clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
        chart.draw_series(points.iter().map(|p| Circle::new(*p, 4, color.filled()))).map_err(|e| fail(&e))?;
    }
    // Errors fall towards small steps: the lower right is free.
    legend(&mut chart, SeriesLabelPosition::LowerRight, fail)
}

fn legend<'a, DB: DrawingBackend + 'a, CT: CoordTranslate>(
    chart: &mut ChartContext<'a, DB, CT>,
    position: SeriesLabelPosition,
    fail: Fail,
) -> Result<(), PlotError> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .position(position)
        .draw()
        .map_err(|e| fail(&e))
}

/// A range covering `values` with a margin (a decade on log axes), never empty.
fn bounds(values: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite() && (!log || *v > 0.0))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if !lo.is_finite() {
        return if log { (1e-3, 1.0) } else { (-1.0, 1.0) };
    }
    if log {
        return (lo / 3.0, hi * 3.0);
    }
    if hi - lo <= 1e-12 * hi.abs().max(lo.abs()).max(1e-300) {
        let pad = lo.abs().max(1e-12);
        return (lo - pad, hi + pad);
    }
    let margin = (hi - lo) * 0.05;
    (lo - margin, hi + margin)
}

//! PNG plots of a run, like the chapter's figure 5.12: joint angles and velocities
//! against time, then motor currents and energy (and, in a world, the contacts). Drawn with plotters and an embedded
//! font (DejaVu Sans, `cli/assets/fonts/`), so no system font is needed.

use std::path::Path;

use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use crate::trajectory::Trajectory;

/// Why a plot could not be drawn.
#[derive(Debug, thiserror::Error)]
#[error("cannot draw {path}: {message}")]
pub struct PlotError {
    /// The PNG.
    pub path: String,
    /// What went wrong.
    pub message: String,
}

/// One panel: its label, its series (one per name) and their names.
type Panel<'a> = (&'a str, Vec<Vec<f64>>, &'a [String]);

/// Draws `trajectory` of robot `name` into the PNG `path`.
pub fn draw(trajectory: &Trajectory, name: &str, path: &Path) -> Result<(), PlotError> {
    let fail = |e: &dyn std::fmt::Display| PlotError { path: path.display().to_string(), message: e.to_string() };
    crate::font::register();
    let (q, v) = (&trajectory.q_names, &trajectory.v_names);
    let mut panels: Vec<Panel<'_>> = vec![
        ("joint position [rad or m]", columns(&trajectory.q), q),
        ("joint velocity [rad/s or m/s]", columns(&trajectory.qd), v),
    ];
    if trajectory.has_motors {
        panels.push(("motor current [A]", columns(&trajectory.current), v));
    } else {
        panels.push(("actuator torque [N m or N]", columns(&trajectory.tau), v));
    }
    let energy = ["K + P".to_string()];
    panels.push(("mechanical energy K + P [J]", vec![trajectory.mechanical_energy.clone()], &energy));
    let contact_names = ["contact points".to_string(), "largest penetration [mm]".to_string()];
    if let Some(contacts) = &trajectory.contacts {
        let count = contacts.iter().map(|c| c.count as f64).collect();
        let depth = contacts.iter().map(|c| c.penetration * 1e3).collect();
        panels.push(("contacts: points, largest penetration [mm]", vec![count, depth], &contact_names));
    }
    let height = 300 * panels.len() as u32 + 40;
    let root = BitMapBackend::new(path, (1000, height)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| fail(&e))?;
    let root = root.titled(&format!("{name}: simulation"), ("sans-serif", 26)).map_err(|e| fail(&e))?;
    let areas = root.split_evenly((panels.len(), 1));
    for (area, (label, series, names)) in areas.iter().zip(&panels) {
        draw_panel(area, label, &trajectory.time, series, names).map_err(|e| fail(&e))?;
    }
    root.present().map_err(|e| fail(&e))
}

/// One panel: `series` (one line each, named by `names`) against `time` \[s\], labelled `label`.
pub(crate) fn draw_panel(
    area: &DrawingArea<BitMapBackend<'_>, plotters::coord::Shift>,
    label: &str,
    time: &[f64],
    series: &[Vec<f64>],
    names: &[String],
) -> Result<(), String> {
    let fail = |e: &dyn std::fmt::Display| e.to_string();
    let (lo, hi) = range(series);
    let t_end = time.last().copied().unwrap_or(1.0).max(1e-9);
    let mut chart = ChartBuilder::on(area)
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(70)
        .caption(label, ("sans-serif", 18))
        .build_cartesian_2d(time[0]..t_end, lo..hi)
        .map_err(|e| fail(&e))?;
    chart.configure_mesh().x_desc("time [s]").label_style(("sans-serif", 14)).draw().map_err(|e| fail(&e))?;
    for (j, values) in series.iter().enumerate() {
        let color = Palette99::pick(j).to_rgba();
        let name = names.get(j).cloned().unwrap_or_default();
        chart
            .draw_series(LineSeries::new(time.iter().copied().zip(values.iter().copied()), color.stroke_width(2)))
            .map_err(|e| fail(&e))?
            .label(name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
    }
    legend(&mut chart).map_err(|e| fail(&e))
}

/// A panel's legend of series names, upper right.
pub(crate) fn legend<'a, DB: DrawingBackend + 'a>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .position(SeriesLabelPosition::UpperRight)
        .draw()
}

/// Per-joint columns of per-sample rows.
pub(crate) fn columns(rows: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let n = rows.first().map_or(0, Vec::len);
    (0..n).map(|j| rows.iter().map(|r| r[j]).collect()).collect()
}

/// A y range covering every value with a margin (never empty).
pub(crate) fn range(series: &[Vec<f64>]) -> (f64, f64) {
    let (lo, hi) = series
        .iter()
        .flatten()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &v| (lo.min(v), hi.max(v)));
    if !lo.is_finite() {
        return (-1.0, 1.0);
    }
    if hi - lo <= 1e-9 * hi.abs().max(lo.abs()).max(1.0) {
        // A flat line: centre it in a unit band.
        return (lo - 1.0, hi + 1.0);
    }
    let margin = ((hi - lo) * 0.05).max(1e-6 * hi.abs().max(lo.abs())).max(1e-9);
    (lo - margin, hi + margin)
}

//! The PNG of `identify --plot`: per joint, the logged torque and the torque the
//! identified parameters predict, on the fitted log (and on the validation log beside it).

use std::path::Path;

use nalgebra::DVector;
use plotters::prelude::*;

use crate::plot::{PlotError, legend, range};

/// (time [s] per sample, logged τ, predicted τ), both sample-major (samples × joints).
pub type Series<'a> = (&'a [f64], &'a DVector<f64>, &'a DVector<f64>);

/// Draws `fitted` (and `validation`) for the joints `joints` of robot `name` into `path`.
pub fn draw(
    name: &str,
    joints: &[String],
    fitted: Series<'_>,
    validation: Option<Series<'_>>,
    path: &Path,
) -> Result<(), PlotError> {
    let fail = |e: &dyn std::fmt::Display| PlotError { path: path.display().to_string(), message: e.to_string() };
    crate::font::register();
    let logs: Vec<(&str, Series<'_>)> =
        std::iter::once(("fit", fitted)).chain(validation.map(|v| ("validation", v))).collect();
    let n = joints.len();
    let root = BitMapBackend::new(path, (700 * logs.len() as u32, 260 * n as u32 + 40)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| fail(&e))?;
    let root = root
        .titled(&format!("{name}: logged and predicted joint torques"), ("sans-serif", 24))
        .map_err(|e| fail(&e))?;
    let areas = root.split_evenly((n, logs.len()));
    for (j, joint) in joints.iter().enumerate() {
        for (c, (label, (time, logged, predicted))) in logs.iter().enumerate() {
            let column = |v: &DVector<f64>| -> Vec<f64> { (0..time.len()).map(|s| v[s * n + j]).collect() };
            let (logged, predicted) = (column(logged), column(predicted));
            let (lo, hi) = range(&[logged.clone(), predicted.clone()]);
            let (t0, t1) = (time.first().copied().unwrap_or(0.0), time.last().copied().unwrap_or(1.0));
            let mut chart = ChartBuilder::on(&areas[j * logs.len() + c])
                .margin(12)
                .x_label_area_size(36)
                .y_label_area_size(70)
                .caption(format!("{joint} ({label}) [N m or N]"), ("sans-serif", 18))
                .build_cartesian_2d(t0..t1.max(t0 + 1e-9), lo..hi)
                .map_err(|e| fail(&e))?;
            chart.configure_mesh().x_desc("time [s]").label_style(("sans-serif", 14)).draw().map_err(|e| fail(&e))?;
            for (values, color, width, legend) in
                [(&logged, BLUE.to_rgba(), 3, "logged"), (&predicted, RED.mix(0.9), 1, "predicted")]
            {
                chart
                    .draw_series(LineSeries::new(
                        time.iter().copied().zip(values.iter().copied()),
                        color.stroke_width(width),
                    ))
                    .map_err(|e| fail(&e))?
                    .label(legend)
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
            }
            legend(&mut chart).map_err(|e| fail(&e))?;
        }
    }
    root.present().map_err(|e| fail(&e))
}

//! The PNG of `lagrange trajectory`: joint positions against time, and the frame's
//! path in 3-D beside the straight line it should follow.

use std::path::Path;

use nalgebra::Vector3;
use plotters::prelude::*;

use crate::path::JointPath;
use crate::plot::{PlotError, columns, range};

/// Draws `path` of robot `name` (the line from `from` to `to`, m, world) into the PNG `file`.
pub fn draw(
    path: &JointPath,
    name: &str,
    from: &Vector3<f64>,
    to: &Vector3<f64>,
    file: &Path,
) -> Result<(), PlotError> {
    let fail = |e: &dyn std::fmt::Display| PlotError { path: file.display().to_string(), message: e.to_string() };
    crate::font::register();
    let root = BitMapBackend::new(file, (1000, 1100)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| fail(&e))?;
    let root =
        root.titled(&format!("{name}: Cartesian straight line (ctraj)"), ("sans-serif", 26)).map_err(|e| fail(&e))?;
    let (top, bottom) = root.split_vertically(480);

    let q: Vec<Vec<f64>> = path.q.iter().map(|q| q.as_slice().to_vec()).collect();
    let series = columns(&q);
    let (lo, hi) = range(&series);
    let t_end = path.time.last().copied().unwrap_or(1.0).max(1e-9);
    let mut chart = ChartBuilder::on(&top)
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(70)
        .caption("joint positions [rad or m]", ("sans-serif", 18))
        .build_cartesian_2d(0.0..t_end, lo..hi)
        .map_err(|e| fail(&e))?;
    chart.configure_mesh().x_desc("time [s]").label_style(("sans-serif", 14)).draw().map_err(|e| fail(&e))?;
    for (j, values) in series.iter().enumerate() {
        let color = Palette99::pick(j).to_rgba();
        chart
            .draw_series(LineSeries::new(path.time.iter().copied().zip(values.iter().copied()), color.stroke_width(2)))
            .map_err(|e| fail(&e))?
            .label(path.joints[j].clone())
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(|e| fail(&e))?;

    // plotters' 3-D y axis is vertical: plot (x, z, y) of the world.
    let axis = |k: usize| range(&[path.tool.iter().map(|p| p[k]).chain([from[k], to[k]]).collect()]);
    let ((x0, x1), (y0, y1), (z0, z1)) = (axis(0), axis(1), axis(2));
    let mut chart = ChartBuilder::on(&bottom)
        .margin(20)
        .caption(
            "path of the frame [m, world, z up]: red, each row by forward kinematics; black, the line",
            ("sans-serif", 18),
        )
        .build_cartesian_3d(x0..x1, z0..z1, y0..y1)
        .map_err(|e| fail(&e))?;
    chart.with_projection(|mut p| {
        p.yaw = 0.6;
        p.pitch = 0.35;
        p.scale = 0.85;
        p.into_matrix()
    });
    chart
        .configure_axes()
        .label_style(("sans-serif", 13))
        .max_light_lines(3)
        .x_formatter(&|v| format!("x {v:.2}"))
        .y_formatter(&|v| format!("z {v:.2}"))
        .z_formatter(&|v| format!("y {v:.2}"))
        .draw()
        .map_err(|e| fail(&e))?;
    chart
        .draw_series(LineSeries::new([(from.x, from.z, from.y), (to.x, to.z, to.y)], BLACK.stroke_width(1)))
        .map_err(|e| fail(&e))?;
    chart.draw_series(path.tool.iter().map(|p| Circle::new((p.x, p.z, p.y), 3, RED.filled()))).map_err(|e| fail(&e))?;
    root.present().map_err(|e| fail(&e))
}

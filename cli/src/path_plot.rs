//! The PNG of `lagrange trajectory`: joint positions against time, and the frame's
//! path in 3-D beside the straight line it should follow.

use std::path::Path;

use nalgebra::Vector3;
use plotters::prelude::*;

use crate::path::JointPath;
use crate::plot::{PlotError, columns, draw_panel, range};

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
    draw_panel(&top, "joint positions [rad or m]", &path.time, &columns(&q), &path.joints).map_err(|e| fail(&e))?;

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

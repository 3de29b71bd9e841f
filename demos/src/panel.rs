//! The on-screen panel (bevy_ui text, top left): simulated time, the plugin's
//! diagnostics (real-time factor, step time), and for each robot its joint angles,
//! joint torques and motor currents, then the demo's own notes and keys.

use bevy::diagnostic::{DiagnosticPath, DiagnosticsStore};
use bevy::prelude::*;
use bevy::text::FontSize;

use crate::drive::DriveStatus;
use bevy_lagrange::{Actuators, JointState, LagrangeDiagnosticsPlugin, RobotSimulation};

/// What a demo adds to the panel: a title, notes that it may update every frame
/// (inputs, extra readings), and its keys.
#[derive(Resource, Clone, Debug, Default, PartialEq)]
pub struct PanelText {
    /// First line: the demo's name and what it shows.
    pub title: String,
    /// Lines after the robots' readings, rewritten by the demo as it likes.
    pub notes: Vec<String>,
    /// The demo's keys, one per line (the camera's are added).
    pub keys: Vec<String>,
}

/// Marks the panel's text entity.
#[derive(Component)]
struct Panel;

/// Spawns the panel and keeps it up to date.
pub struct PanelPlugin {
    /// Whether the panel is shown (it is updated either way).
    pub visible: bool,
}

/// [`PanelPlugin::visible`], for the startup system.
#[derive(Resource, Clone, Copy, Debug)]
struct PanelVisible(bool);

impl Plugin for PanelPlugin {
    fn build(&self, app: &mut App) {
        if !app.is_plugin_added::<LagrangeDiagnosticsPlugin>() {
            app.add_plugins(LagrangeDiagnosticsPlugin);
        }
        app.init_resource::<PanelText>()
            .insert_resource(PanelVisible(self.visible))
            .add_systems(Startup, spawn_panel)
            .add_systems(Update, update_panel);
    }
}

/// The panel: monospace text on a translucent dark box.
fn spawn_panel(mut commands: Commands, visible: Res<PanelVisible>) {
    commands.spawn((
        if visible.0 { Visibility::Inherited } else { Visibility::Hidden },
        Panel,
        Text::new(""),
        TextFont { font_size: FontSize::Px(12.0), ..default() },
        TextColor(Color::srgb(0.92, 0.92, 0.88)),
        BackgroundColor(Color::srgba(0.05, 0.05, 0.08, 0.72)),
        Node {
            position_type: PositionType::Absolute,
            top: px(8),
            left: px(8),
            padding: UiRect::all(px(8)),
            ..default()
        },
    ));
}

/// Rewrites the panel from the robots' components and [`PanelText`].
fn update_panel(
    mut panel: Query<&mut Text, With<Panel>>,
    robots: Query<(Option<&Name>, &JointState, &Actuators, &RobotSimulation)>,
    text: Res<PanelText>,
    diagnostics: Res<DiagnosticsStore>,
    drive: Option<Res<DriveStatus>>,
) {
    let Ok(mut panel) = panel.single_mut() else { return };
    let mut blocks: Vec<(String, RobotLines)> = robots
        .iter()
        .map(|(name, joints, actuators, sim)| {
            let name = name.map_or_else(|| sim.simulator().model().name().to_owned(), |n| n.as_str().to_owned());
            (name, robot_lines(sim, joints, actuators))
        })
        .collect();
    blocks.sort_by(|a, b| a.0.cmp(&b.0));
    let sim_time = robots.iter().map(|(_, _, _, sim)| sim.state().time).fold(0.0, f64::max);
    let smoothed = |path: DiagnosticPath| diagnostics.get(&path).and_then(|d| d.smoothed());
    let rtf = smoothed(LagrangeDiagnosticsPlugin::REAL_TIME_FACTOR);
    let step_ms = smoothed(LagrangeDiagnosticsPlugin::STEP_TIME);
    let mut lines = vec![text.title.clone(), header(sim_time, rtf, step_ms)];
    if blocks.len() > 2 {
        // One line per robot.
        let width = blocks.iter().map(|(name, _)| name.len()).max().unwrap_or(0);
        lines.push(format!("{:width$}  q [deg or m] | tau [N m or N] | i [A]", "robot"));
        for (name, robot) in blocks {
            let current = robot.current.map(|i| format!(" | {i}")).unwrap_or_default();
            lines.push(format!("{name:width$}  {} | {}{current}", robot.q, robot.tau));
        }
    } else {
        for (name, robot) in blocks {
            lines.push(name);
            lines.push(format!("  q [deg or m]   {}", robot.q));
            lines.push(format!("  tau [N m or N] {}", robot.tau));
            if let Some(current) = robot.current {
                lines.push(format!("  i [A]          {current}"));
            }
        }
    }
    lines.extend(text.notes.iter().cloned());
    if let Some(drive) = drive.filter(|d| !d.line.is_empty()) {
        lines.push(drive.line.clone());
    }
    lines.push(String::new());
    lines.extend(text.keys.iter().cloned());
    lines.push("mouse: left drag turn (on a link: pull it), right drag pan, wheel zoom; Home: reset view".to_owned());
    let joined = lines.join("\n");
    if panel.0 != joined {
        panel.0 = joined;
    }
}

/// `sim t = … s   real-time factor …   step … ms` (`-` for a figure not measured yet).
fn header(sim_time: f64, rtf: Option<f64>, step_ms: Option<f64>) -> String {
    let rtf = rtf.map_or_else(|| "    -".to_owned(), |r| format!("{r:5.2}"));
    let step = step_ms.map_or_else(|| "     -".to_owned(), |t| format!("{t:6.3}"));
    format!("sim t = {sim_time:7.3} s   real-time factor {rtf}   step {step} ms")
}

/// One robot's readings, formatted (numbers only: the units are in the labels).
struct RobotLines {
    /// Joint positions: [deg] for rotation, \[m\] for translation.
    q: String,
    /// Joint-side torques [N m] or forces \[N\].
    tau: String,
    /// Motor currents \[A\], when any joint has a DC motor (`-` for the others).
    current: Option<String>,
}

/// Formats one robot's joint positions, torques and (when it has motors) currents.
fn robot_lines(sim: &RobotSimulation, joints: &JointState, actuators: &Actuators) -> RobotLines {
    let model = sim.simulator().model();
    let rotational: Vec<bool> = model.joints().iter().map(|j| j.kind.is_rotational()).collect();
    let join = |items: Vec<String>| items.join(" ");
    let q = join(
        joints
            .q
            .iter()
            .zip(&rotational)
            .map(|(q, rot)| if *rot { format!("{:6.1}", q.to_degrees()) } else { format!("{q:6.3}") })
            .collect(),
    );
    let tau = join(actuators.torque.iter().map(|t| format!("{t:7.2}")).collect());
    let motors: Vec<bool> = sim.simulator().actuators().iter().map(|a| a.motor.is_some()).collect();
    let current = motors.iter().any(|m| *m).then(|| {
        join(
            actuators
                .current
                .iter()
                .zip(&motors)
                .map(|(i, m)| if *m { format!("{i:6.3}") } else { "     -".to_owned() })
                .collect(),
        )
    });
    RobotLines { q, tau, current }
}
#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_header_shows_the_diagnostics_or_a_dash() {
        assert_eq!(header(1.5, Some(0.98), Some(0.125)), "sim t =   1.500 s   real-time factor  0.98   step  0.125 ms");
        assert_eq!(header(0.0, None, None), "sim t =   0.000 s   real-time factor     -   step      - ms");
    }
}

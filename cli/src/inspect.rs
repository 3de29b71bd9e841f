//! `lagrange inspect`: a readable tree of links and joints, masses, actuators,
//! poses, collision geometry and warnings.

use std::fmt::Write;
use std::path::Path;

use lagrange::{Actuator, Data, FrameKind, Joint, JointDynamics, JointKind, Model};
use nalgebra::{DVector, Vector3};

use lagrange_cad::format::Format;
use lagrange_cad::{Description, Geometry, PairSource};
use lagrange_rapier::collision::{Exclusion, MeshMode, collision_pairs};

use crate::source::{self, LoadArgs, SourceError};

/// Runs `lagrange inspect`.
pub fn run(model_path: &Path, load: &LoadArgs) -> Result<(), SourceError> {
    let loaded = source::load(model_path, load)?;
    let model = loaded.model();
    let mut out = String::new();
    let links = model.frames().iter().filter(|f| f.kind == FrameKind::Link).count();
    let fixed = model.frames().iter().filter(|f| f.kind == FrameKind::FixedJoint).count();
    let _ = writeln!(out, "Robot `{}` from {}", loaded.name, model_path.display());
    match loaded.format {
        Format::Builtin(description) => {
            let _ = writeln!(out, "{description}");
        }
        format => {
            let _ = writeln!(out, "Format: {}", format.name());
        }
    }
    let _ = writeln!(
        out,
        "{} moving joints ({} degrees of freedom, {} configuration coordinates), {} fixed joints, {} links\n",
        model.n_joints(),
        model.nv(),
        model.nq(),
        fixed,
        links
    );
    let root = model.frames().iter().position(|f| f.parent.is_none());
    if let Some(root) = root {
        write_tree(&mut out, model, root, "", true, true);
    }
    let mut data = Data::new(model);
    let com = lagrange::center_of_mass(model, &mut data, &lagrange::configuration::neutral(model));
    let _ = writeln!(out);
    let _ = writeln!(out, "Total mass      {:.6} kg ({:.6} kg moving)", model.total_mass(), model.moving_mass());
    let _ = writeln!(out, "Centre of mass  {} m at the neutral configuration, moving bodies (world frame)", vec3(&com));
    let _ = writeln!(out, "Gravity         {} m/s² ({})", vec3(&model.gravity()), loaded.robot.gravity_source);
    out += &constraints(model, &loaded.initial_q, "initial");
    write_actuators(&mut out, model);
    write_states(&mut out, &loaded);
    write_collision(&mut out, &loaded);
    let warnings = loaded.warnings();
    if warnings.is_empty() {
        let _ = writeln!(out, "\nNo warnings.");
    } else {
        let _ = writeln!(out, "\nWarnings ({}):", warnings.len());
        for w in warnings {
            let _ = writeln!(out, "  {w}");
        }
    }
    print!("{out}");
    Ok(())
}

/// The loop closures (name, kind, links, rows) and couplings (follower = m · leader +
/// o), with the rank of their rows and the mechanism's freedoms (nv − rank) at `q`,
/// the `pose` pose; empty without any. Starts with a blank line.
pub fn constraints(model: &Model, q: &DVector<f64>, pose: &str) -> String {
    let mut out = String::new();
    if !model.has_constraints() {
        return out;
    }
    let mut data = Data::new(model);
    let rank = lagrange::constraint_rank(model, &mut data, q);
    let residual = lagrange::constraint_residual(model, &mut data, q).amax();
    let rows = model.n_constraint_rows();
    let _ = match rank {
        Some(rank) => writeln!(
            out,
            "\nConstraints: {rows} rows, rank {rank} at the {pose} pose (open by {residual:.3e} m or rad there): {} of {} degrees of freedom remain",
            model.nv().saturating_sub(rank),
            model.nv()
        ),
        None => writeln!(
            out,
            "\nConstraints: {rows} rows at the {pose} pose (open by {residual:.3e} m or rad there); their rank is undefined: the mass matrix is not positive definite there (impossible inertias: see `lagrange check`)"
        ),
    };
    if !model.loops().is_empty() {
        let _ = writeln!(out, "  Loop closures ({}):", model.loops().len());
        let width = model.loops().iter().map(|l| l.name().chars().count()).max().unwrap_or(0);
        for l in model.loops() {
            let _ = writeln!(
                out,
                "    {:width$}  {:11}  {} → {}  {} rows",
                l.name(),
                l.kind().name(),
                l.spec.link_a,
                l.spec.link_b,
                l.kind().rows()
            );
        }
    }
    if !model.couplings().is_empty() {
        let _ = writeln!(out, "  Couplings ({}):", model.couplings().len());
        for c in model.couplings() {
            let c = &c.spec;
            let _ = writeln!(out, "    {} = {} · {} + {}", c.follower, c.multiplier, c.leader, c.offset);
        }
    }
    out
}

/// One line per joint whose actuator is not ideal (or that declares URDF
/// `<dynamics>`): gear ratio, rotor inertia and its reflection, friction motor side
/// and joint side, the DC motor.
fn write_actuators(out: &mut String, model: &Model) {
    let ideal = Actuator::default();
    let special: Vec<&Joint> =
        model.joints().iter().filter(|j| j.actuator != ideal || j.dynamics != JointDynamics::default()).collect();
    if special.is_empty() {
        let _ = writeln!(out, "\nActuators: ideal (gear ratio 1, no rotor inertia, no friction, torque commands)");
        return;
    }
    let _ =
        writeln!(out, "\nActuators (joint side: armature r² I_m, viscous r² B_m + B_l, Coulomb |r| T_c + T_c,joint):");
    let width = special.iter().map(|j| j.name.chars().count()).max().unwrap_or(0);
    for joint in special {
        let _ = writeln!(out, "  {:width$}  {}", joint.name, describe_actuator(joint));
    }
}

fn describe_actuator(joint: &Joint) -> String {
    let a = &joint.actuator;
    let rotational = joint.kind.is_rotational();
    let (torque, viscous, speed, armature) =
        if rotational { ("N m", "N m s/rad", "rad/s", "kg m²") } else { ("N", "N s/m", "m/s", "kg") };
    let mut parts = vec![format!("gear ratio {}", num(a.gear_ratio))];
    if a.rotor_inertia != 0.0 {
        parts.push(format!("rotor {} kg m² → armature {} {armature}", num(a.rotor_inertia), num(a.armature())));
    }
    if a.viscous() != 0.0 {
        let mut s = format!("viscous {} {viscous}", num(a.viscous()));
        if a.motor_viscous != 0.0 {
            let _ = write!(s, " (motor {} N m s/rad", num(a.motor_viscous));
            if a.joint_viscous != 0.0 {
                let _ = write!(s, ", joint {}", num(a.joint_viscous));
            }
            s.push(')');
        }
        parts.push(s);
    }
    if !a.coulomb().is_zero() {
        let c = a.coulomb();
        let mut s = format!("Coulomb [{}, {}] {torque}", num(c.positive), num(c.negative));
        if !a.motor_coulomb.is_zero() {
            let m = a.motor_coulomb;
            let _ = write!(s, " (motor [{}, {}] N m", num(m.positive), num(m.negative));
            if !a.joint_coulomb.is_zero() {
                let j = a.joint_coulomb;
                let _ = write!(s, ", joint [{}, {}]", num(j.positive), num(j.negative));
            }
            s.push(')');
        }
        parts.push(s);
    }
    if let Some(st) = a.stribeck {
        let l = st.static_levels;
        parts.push(format!(
            "Stribeck static [{}, {}] {torque}, velocity {} {speed}",
            num(l.positive),
            num(l.negative),
            num(st.velocity)
        ));
    }
    if let Some(m) = a.motor {
        let mut s = format!(
            "DC motor R {} Ω, L {} H, k_t {} N m/A, k_e {} V s/rad",
            num(m.resistance),
            num(m.inductance),
            num(m.torque_constant),
            num(m.back_emf)
        );
        if let Some(v) = m.voltage_limit {
            let _ = write!(s, ", |v| ≤ {} V", num(v));
        }
        if let Some(i) = m.current_limit {
            let _ = write!(s, ", |i| ≤ {} A", num(i));
        }
        parts.push(s);
    }
    let d = joint.dynamics;
    if d != JointDynamics::default() {
        parts.push(format!(
            "URDF <dynamics> damping {} {viscous}, friction {} {torque} (eval: only with --urdf-dynamics)",
            num(d.damping),
            num(d.friction)
        ));
    }
    parts.join("; ")
}

/// The named poses and the default initial state.
fn write_states(out: &mut String, loaded: &Description) {
    if !loaded.poses.is_empty() {
        let _ = writeln!(out, "\nPoses (rad or m, joint order):");
        let width = loaded.poses.iter().map(|(n, _)| n.chars().count()).max().unwrap_or(0);
        for (name, q) in &loaded.poses {
            let _ = writeln!(out, "  {name:width$}  {}", vector(q));
        }
    }
    let _ = writeln!(out, "\nInitial state   q = {}, q̇ = {}", vector(&loaded.initial_q), vector(&loaded.initial_qd));
}

/// The collision shapes per link with their surfaces, and the pairs never tested with
/// why: bodies joined by a joint (adjacent), link pairs an SRDF or the robot.toml
/// disables.
fn write_collision(out: &mut String, loaded: &Description) {
    let shapes = &loaded.robot.collisions;
    if shapes.is_empty() {
        let _ = writeln!(out, "\nCollision shapes: none");
        return;
    }
    let _ = writeln!(out, "\nCollision shapes ({}, sizes in m):", shapes.len());
    let width = shapes.iter().map(|s| s.link.chars().count()).max().unwrap_or(0);
    for shape in shapes {
        let surface = loaded.collision.surface(&shape.link);
        let kind = match &shape.geometry {
            Geometry::Box { size } => format!("box {} × {} × {}", num(size.x), num(size.y), num(size.z)),
            Geometry::Cylinder { radius, length } => {
                format!("cylinder radius {}, length {} (along z)", num(*radius), num(*length))
            }
            Geometry::Sphere { radius } => format!("sphere radius {}", num(*radius)),
            Geometry::Mesh { uri, scale, .. } => format!(
                "mesh {uri} ({}, scale [{}, {}, {}])",
                MeshMode::default().name(),
                num(scale.x),
                num(scale.y),
                num(scale.z)
            ),
        };
        let (friction, restitution) = (num(surface.friction), num(surface.restitution));
        let _ = writeln!(out, "  {:width$}  {kind}; friction {friction}, restitution {restitution}", shape.link);
    }
    let model = loaded.model();
    let pairs = collision_pairs(model, shapes, &loaded.collision);
    let adjacent: Vec<String> = pairs
        .excluded
        .iter()
        .filter_map(|pair| match &pair.why {
            Exclusion::Joined { joint } => {
                let [a, b] = pair.bodies.map(|body| model.body_name(body));
                Some(format!("{a} – {b}  adjacent (joint `{joint}`)"))
            }
            Exclusion::Disabled(_) => None,
        })
        .collect();
    let disabled = loaded.collision.disabled.iter().map(|pair| {
        let source = match &pair.source {
            PairSource::Srdf { file, reason } if reason.is_empty() => format!("SRDF {}", file.display()),
            PairSource::Srdf { file, reason } => format!("SRDF {} ({reason})", file.display()),
            PairSource::RobotToml => "robot.toml".to_string(),
        };
        format!("{} – {}  {source}", pair.link1, pair.link2)
    });
    let lines: Vec<String> = adjacent.into_iter().chain(disabled).collect();
    let _ = writeln!(out, "Collision pairs not tested ({}):", lines.len());
    for line in lines {
        let _ = writeln!(out, "  {line}");
    }
    let _ = writeln!(out, "Body pairs tested: {}", pairs.tested.len());
}

/// Writes frame `f` and its subtree, drawn with box characters.
fn write_tree(out: &mut String, model: &Model, f: usize, prefix: &str, last: bool, root: bool) {
    let frame = &model.frames()[f];
    let branch = if root {
        ""
    } else if last {
        "└── "
    } else {
        "├── "
    };
    let line = match frame.kind {
        FrameKind::Link => describe_link(frame),
        FrameKind::Joint => describe_joint(model.joint(frame.body)),
        FrameKind::FixedJoint => format!("{} (fixed)", frame.name),
    };
    let _ = writeln!(out, "{prefix}{branch}{line}");
    let children: Vec<usize> = (0..model.frames().len()).filter(|&c| model.frames()[c].parent == Some(f)).collect();
    let child_prefix = if root { String::new() } else { format!("{prefix}{}", if last { "    " } else { "│   " }) };
    for (k, &c) in children.iter().enumerate() {
        write_tree(out, model, c, &child_prefix, k + 1 == children.len(), false);
    }
}

fn describe_link(frame: &lagrange::Frame) -> String {
    let i = &frame.inertia;
    if i.mass == 0.0 {
        return format!("[{}] massless", frame.name);
    }
    let ic = i.inertia_com();
    format!("[{}] {:.4} kg, com {} m, inertia diag {} kg m²", frame.name, i.mass, vec3(&i.com()), vec3(&ic.diagonal()))
}

fn describe_joint(joint: &Joint) -> String {
    match joint.kind {
        JointKind::FreeFlyer => {
            return format!("{} (floating: q [x y z qx qy qz qw], q̇ [vx vy vz wx wy wz])", joint.name);
        }
        JointKind::Spherical => return format!("{} (spherical: q [qx qy qz qw], q̇ [wx wy wz])", joint.name),
        _ => {}
    }
    let unit = if joint.kind == JointKind::Prismatic { ("m", "N", "m/s") } else { ("rad", "N m", "rad/s") };
    let mut s = format!("{} ({}) axis {}", joint.name, joint.kind.name(), vec3(&joint.axis));
    if let Some(l) = joint.limits {
        let _ = write!(s, ", limits [{:.4}, {:.4}] {}", l.lower, l.upper, unit.0);
        if !l.enforced {
            s.push_str(" (not enforced)");
        }
    }
    if let Some(e) = joint.effort_limit {
        let _ = write!(s, ", effort {e} {}", unit.1);
    }
    if let Some(v) = joint.velocity_limit {
        let _ = write!(s, ", velocity {v} {}", unit.2);
    }
    s
}

fn vec3(v: &Vector3<f64>) -> String {
    format!("[{:.4}, {:.4}, {:.4}]", v.x, v.y, v.z)
}

fn vector(v: &DVector<f64>) -> String {
    let items: Vec<String> = v.iter().map(|x| format!("{x:.4}")).collect();
    format!("[{}]", items.join(", "))
}

/// `x` with at most 6 significant digits, without trailing zeros.
fn num(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let magnitude = x.abs().log10().floor() as i32;
    let decimals = (5 - magnitude).clamp(0, 12) as usize;
    let s = format!("{x:.decimals$}");
    if s.contains('.') { s.trim_end_matches('0').trim_end_matches('.').to_string() } else { s }
}

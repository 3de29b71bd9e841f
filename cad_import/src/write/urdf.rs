//! [`crate::Robot`] → URDF text.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use lagrange::{FrameKind, JointKind, Model, SpatialInertia, Transform};
use nalgebra::{Matrix3, Rotation3, Vector3};

use crate::model_folder::lexically_normal;
use crate::{Geometry, LinkGeometry, Robot};

/// How [`to_urdf`] writes paths.
#[derive(Clone, Debug, Default)]
pub struct UrdfWriteOptions {
    /// The folder the URDF will be written to: mesh files are referenced relative to
    /// it when they have been found (`resolved`), as written otherwise. `None` writes
    /// the resolved absolute paths.
    pub output_dir: Option<PathBuf>,
}

/// The robot as URDF: every link (those the model merged through fixed joints
/// included) with its own inertial, every joint with its origin in the parent link's
/// frame, axis, limits, dynamics, visuals and collisions with their materials, and
/// a `<transmission>` for each joint whose gear ratio is not 1.
///
/// Actuator data beyond the gear ratio (rotor inertia, friction, DC motors) has no
/// place in URDF; [`crate::write`]'s robot.toml writer keeps it.
pub fn to_urdf(robot: &Robot, options: &UrdfWriteOptions) -> String {
    let model = &robot.model;
    let mut out = String::new();
    let _ = writeln!(out, "<?xml version=\"1.0\"?>");
    let _ = writeln!(out, "<!-- written by lagrange {} -->", env!("CARGO_PKG_VERSION"));
    let _ = writeln!(out, "<robot name=\"{}\">", escape(model.name()));
    for material in &robot.materials {
        write_material(&mut out, material, "  ");
    }
    for frame in model.frames().iter().filter(|f| f.kind == FrameKind::Link) {
        write_link(&mut out, robot, &frame.name, &frame.inertia, options);
    }
    for (id, frame) in model.frames().iter().enumerate() {
        match frame.kind {
            FrameKind::Link => {}
            FrameKind::Joint | FrameKind::FixedJoint => write_joint(&mut out, model, id),
        }
    }
    for joint in model.joints().iter().filter(|j| j.actuator.gear_ratio != 1.0) {
        let name = escape(&joint.name);
        let _ = writeln!(out, "  <transmission name=\"{name}_transmission\">");
        let _ = writeln!(out, "    <type>transmission_interface/SimpleTransmission</type>");
        let _ = writeln!(out, "    <joint name=\"{name}\"/>");
        let _ = writeln!(out, "    <actuator name=\"{name}_motor\">");
        let _ = writeln!(out, "      <mechanicalReduction>{}</mechanicalReduction>", joint.actuator.gear_ratio);
        let _ = writeln!(out, "    </actuator>");
        let _ = writeln!(out, "  </transmission>");
    }
    let _ = writeln!(out, "</robot>");
    out
}

fn write_material(out: &mut String, material: &crate::Material, indent: &str) {
    let _ = write!(out, "{indent}<material name=\"{}\"", escape(&material.name));
    if material.color.is_none() && material.texture.is_none() {
        let _ = writeln!(out, "/>");
        return;
    }
    let _ = writeln!(out, ">");
    if let Some([r, g, b, a]) = material.color {
        let _ = writeln!(out, "{indent}  <color rgba=\"{r} {g} {b} {a}\"/>");
    }
    if let Some(texture) = &material.texture {
        let _ = writeln!(out, "{indent}  <texture filename=\"{}\"/>", escape(texture));
    }
    let _ = writeln!(out, "{indent}</material>");
}

fn write_link(out: &mut String, robot: &Robot, name: &str, inertia: &SpatialInertia, options: &UrdfWriteOptions) {
    let _ = writeln!(out, "  <link name=\"{}\">", escape(name));
    if inertia.mass != 0.0 || inertia.inertia_origin.iter().any(|&v| v != 0.0) {
        write_inertial(out, inertia);
    }
    for shape in robot.visuals.iter().filter(|g| g.link == name) {
        write_shape(out, "visual", shape, options);
    }
    for shape in robot.collisions.iter().filter(|g| g.link == name) {
        write_shape(out, "collision", shape, options);
    }
    let _ = writeln!(out, "  </link>");
}

/// The inertial in the link's axes (identity rotation): the CoM and the tensor
/// about it as the model holds them.
fn write_inertial(out: &mut String, inertia: &SpatialInertia) {
    let c = if inertia.mass > 0.0 { inertia.com() } else { Vector3::zeros() };
    let i: Matrix3<f64> = if inertia.mass > 0.0 { inertia.inertia_com() } else { inertia.inertia_origin };
    let _ = writeln!(out, "    <inertial>");
    let _ = writeln!(out, "      <origin xyz=\"{} {} {}\" rpy=\"0 0 0\"/>", c.x, c.y, c.z);
    let _ = writeln!(out, "      <mass value=\"{}\"/>", inertia.mass);
    let _ = writeln!(
        out,
        "      <inertia ixx=\"{}\" ixy=\"{}\" ixz=\"{}\" iyy=\"{}\" iyz=\"{}\" izz=\"{}\"/>",
        i[(0, 0)],
        i[(0, 1)],
        i[(0, 2)],
        i[(1, 1)],
        i[(1, 2)],
        i[(2, 2)]
    );
    let _ = writeln!(out, "    </inertial>");
}

fn write_shape(out: &mut String, tag: &str, shape: &LinkGeometry, options: &UrdfWriteOptions) {
    let _ = writeln!(out, "    <{tag}>");
    let _ = writeln!(out, "      {}", origin(&shape.origin));
    let _ = writeln!(out, "      <geometry>");
    match &shape.geometry {
        Geometry::Box { size } => {
            let _ = writeln!(out, "        <box size=\"{} {} {}\"/>", size.x, size.y, size.z);
        }
        Geometry::Cylinder { radius, length } => {
            let _ = writeln!(out, "        <cylinder radius=\"{radius}\" length=\"{length}\"/>");
        }
        Geometry::Sphere { radius } => {
            let _ = writeln!(out, "        <sphere radius=\"{radius}\"/>");
        }
        Geometry::Mesh { uri, resolved, scale } => {
            let filename = mesh_filename(uri, resolved.as_deref(), options);
            let _ = write!(out, "        <mesh filename=\"{}\"", escape(&filename));
            if *scale != Vector3::repeat(1.0) {
                let _ = write!(out, " scale=\"{} {} {}\"", scale.x, scale.y, scale.z);
            }
            let _ = writeln!(out, "/>");
        }
    }
    let _ = writeln!(out, "      </geometry>");
    if let Some(material) = &shape.material {
        let _ = writeln!(out, "      <material name=\"{}\"/>", escape(material));
    }
    let _ = writeln!(out, "    </{tag}>");
}

/// A found mesh relative to the output folder; otherwise the URI as written.
fn mesh_filename(uri: &str, resolved: Option<&Path>, options: &UrdfWriteOptions) -> String {
    match (resolved, &options.output_dir) {
        (Some(file), Some(dir)) => relative_path(file, dir).to_string_lossy().replace('\\', "/"),
        (Some(file), None) => file.to_string_lossy().into_owned(),
        (None, _) => uri.to_string(),
    }
}

/// `file` as seen from `dir` (both made absolute against the working directory).
fn relative_path(file: &Path, dir: &Path) -> PathBuf {
    let absolute = |p: &Path| std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf());
    let file = lexically_normal(&absolute(file));
    let dir = lexically_normal(&absolute(dir));
    let common = file.components().zip(dir.components()).take_while(|(a, b)| a == b).count();
    let mut relative = PathBuf::new();
    for _ in dir.components().skip(common) {
        relative.push("..");
    }
    for part in file.components().skip(common) {
        relative.push(part);
    }
    relative
}

/// The joint frame `id` (moving or fixed) with its origin in the parent link's frame.
fn write_joint(out: &mut String, model: &Model, id: usize) {
    let frames = model.frames();
    let frame = &frames[id];
    let Some(parent_link) = frame.parent.map(|p| &frames[p]) else {
        return;
    };
    let Some(child_link) = frames.iter().find(|f| f.kind == FrameKind::Link && f.parent == Some(id)) else {
        return;
    };
    // x_body_joint: where the joint frame sits on the parent's body at q = 0.
    let moving = model.joints().iter().enumerate().find(|(_, j)| j.name == frame.name);
    let x_body_joint = match moving {
        Some((_, joint)) => joint.x_parent_joint,
        None => frame.x_body_frame,
    };
    let x_link_joint = parent_link.x_body_frame.inverse().compose(&x_body_joint);
    let joint_type = moving.map_or("fixed", |(_, j)| j.kind.name());
    let _ = writeln!(out, "  <joint name=\"{}\" type=\"{joint_type}\">", escape(&frame.name));
    let _ = writeln!(out, "    {}", origin(&x_link_joint));
    let _ = writeln!(out, "    <parent link=\"{}\"/>", escape(&parent_link.name));
    let _ = writeln!(out, "    <child link=\"{}\"/>", escape(&child_link.name));
    if let Some((_, joint)) = moving {
        let a = joint.axis;
        let _ = writeln!(out, "    <axis xyz=\"{} {} {}\"/>", a.x, a.y, a.z);
        let mut limit = String::new();
        if let Some(limits) = joint.limits.filter(|_| joint.kind != JointKind::Continuous) {
            let _ = write!(limit, " lower=\"{}\" upper=\"{}\"", limits.lower, limits.upper);
        }
        if let Some(effort) = joint.effort_limit {
            let _ = write!(limit, " effort=\"{effort}\"");
        }
        if let Some(velocity) = joint.velocity_limit {
            let _ = write!(limit, " velocity=\"{velocity}\"");
        }
        if !limit.is_empty() {
            let _ = writeln!(out, "    <limit{limit}/>");
        }
        let d = joint.dynamics;
        if d.damping != 0.0 || d.friction != 0.0 {
            let _ = writeln!(out, "    <dynamics damping=\"{}\" friction=\"{}\"/>", d.damping, d.friction);
        }
        if let Some(c) = model.couplings().iter().map(|c| &c.spec).find(|c| c.follower == joint.name) {
            let (leader, m, o) = (escape(&c.leader), c.multiplier, c.offset);
            let _ = writeln!(out, "    <mimic joint=\"{leader}\" multiplier=\"{m}\" offset=\"{o}\"/>");
        }
    }
    let _ = writeln!(out, "  </joint>");
}

/// `<origin xyz rpy>` of a transform (URDF's fixed-axis roll, pitch, yaw).
fn origin(x: &Transform) -> String {
    let t = x.translation;
    let [roll, pitch, yaw] = rpy(&x.rotation);
    format!("<origin xyz=\"{} {} {}\" rpy=\"{roll} {pitch} {yaw}\"/>", t.x, t.y, t.z)
}

/// URDF's roll, pitch, yaw of `r = Rz(yaw) Ry(pitch) Rx(roll)`. The pitch comes from
/// the well-conditioned `atan2(-r₂₀, |(r₀₀, r₁₀)|)`, the roll from the last row, and
/// the yaw from what remains once roll and pitch are taken out, so the angles give
/// back `r` to rounding even next to the gimbal lock (UR5 files write pitch
/// 1.570796325), where taking the yaw from the first column alone does not.
pub(crate) fn rpy(r: &Matrix3<f64>) -> [f64; 3] {
    let pitch = (-r[(2, 0)]).atan2(r[(0, 0)].hypot(r[(1, 0)]));
    let roll = r[(2, 1)].atan2(r[(2, 2)]);
    let rest = r
        * Rotation3::from_euler_angles(-roll, 0.0, 0.0).matrix()
        * Rotation3::from_euler_angles(0.0, -pitch, 0.0).matrix();
    let yaw = rest[(1, 0)].atan2(rest[(0, 0)]);
    [roll, pitch, yaw]
}

/// `text` escaped for a double-quoted attribute value.
fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    crate::xml_document::escape(&mut out, text, true);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Roll, pitch and yaw give the rotation back to 4 ulps of 1, also within 1e-12
    /// of the gimbal lock.
    #[test]
    fn rpy_gives_the_rotation_back_even_at_the_gimbal_lock() {
        let half_pi = std::f64::consts::FRAC_PI_2;
        for pitch in [0.0, 0.7, -1.2, half_pi, -half_pi, half_pi - 1e-9, 1.570796325, -half_pi + 1e-12, 3.0] {
            for (roll, yaw) in [(0.0, 0.0), (0.4, -2.5), (-3.0, 1.0), (2.0, 2.0)] {
                let r = Transform::from_xyz_rpy(Vector3::zeros(), Vector3::new(roll, pitch, yaw)).rotation;
                let back = Transform::from_xyz_rpy(Vector3::zeros(), Vector3::from(rpy(&r))).rotation;
                assert!((r - back).amax() <= 4.0 * f64::EPSILON, "rpy ({roll}, {pitch}, {yaw}): {r} vs {back}");
            }
        }
    }
}

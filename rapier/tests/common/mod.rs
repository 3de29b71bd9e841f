//! Helpers shared by the contact tests.

// Each test binary uses a subset of these helpers.
#![allow(dead_code)]

use lagrange_cad::Description;

/// The URDF text `urdf` written as `name.urdf` in a fresh temporary folder and loaded.
pub fn load_urdf(name: &str, urdf: &str) -> Description {
    let dir = std::env::temp_dir().join(format!("lagrange_contact_{name}_{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp folder");
    let path = dir.join(format!("{name}.urdf"));
    std::fs::write(&path, urdf).expect("urdf");
    lagrange_cad::load(&path, &Default::default()).expect("loads")
}

/// Inertia of the test links: 1 kg, 0.01 kg m² about each axis.
pub const INERTIAL: &str =
    r#"<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>"#;

/// A base box (1 m × 1 m × 0.1 m, top at z = 0.1) on the world, an upper arm on a
/// hinge about y at its top, a forearm on a hinge 0.5 m up: both arms 0.1 × 0.1 × 0.5 m
/// boxes. Tilted by θ at the shoulder and folded by π − 2θ at the elbow, the forearm's
/// far edge sinks 0.05 sin θ into the base.
pub fn folding_arm(name: &str) -> Description {
    let urdf = format!(
        r#"<robot name="{name}">
  <link name="base"><collision><origin xyz="0 0 0.05"/><geometry><box size="1.0 1.0 0.1"/></geometry></collision></link>
  <link name="upper">{INERTIAL}<collision><origin xyz="0 0 0.25"/><geometry><box size="0.1 0.1 0.5"/></geometry></collision></link>
  <link name="fore">{INERTIAL}<collision><origin xyz="0 0 0.25"/><geometry><box size="0.1 0.1 0.5"/></geometry></collision></link>
  <joint name="shoulder" type="continuous"><parent link="base"/><child link="upper"/><origin xyz="0 0 0.1"/><axis xyz="0 1 0"/></joint>
  <joint name="elbow" type="continuous"><parent link="upper"/><child link="fore"/><origin xyz="0 0 0.5"/><axis xyz="0 1 0"/></joint>
</robot>"#
    );
    load_urdf(name, &urdf)
}

/// A one-link robot with `geometry` as its collision, its root floating.
pub fn floating(name: &str, geometry: &str) -> Description {
    let urdf = format!(
        r#"<robot name="{name}"><link name="body">{INERTIAL}<collision><geometry>{geometry}</geometry></collision></link></robot>"#
    );
    load_urdf(name, &urdf).with_floating_base().expect("floats")
}

//! `lagrange inspect` lists the collision shapes per link (kind and size, mesh file and
//! mode, friction, restitution) and the pairs never tested with their source; `--srdf`
//! reads another SRDF.

mod common;

use std::path::PathBuf;

use common::{lagrange, text};

const INERTIAL: &str =
    r#"<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>"#;

/// A three-link arm with a box, a cylinder, a sphere and a mesh, the SRDF beside it
/// and a robot.toml around it; returns the folder.
fn sample(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lagrange_cli_collision_{name}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp folder");
    let urdf = format!(
        r#"<robot name="arm">
  <link name="base">{INERTIAL}<collision><geometry><box size="0.4 0.3 0.1"/></geometry></collision></link>
  <link name="upper">{INERTIAL}<collision><geometry><cylinder radius="0.05" length="0.5"/></geometry></collision></link>
  <link name="lower">{INERTIAL}
    <collision><geometry><sphere radius="0.07"/></geometry></collision>
    <collision><geometry><mesh filename="tool.stl" scale="0.001 0.001 0.001"/></geometry></collision>
  </link>
  <joint name="shoulder" type="continuous"><parent link="base"/><child link="upper"/><axis xyz="0 1 0"/></joint>
  <joint name="elbow" type="continuous"><parent link="upper"/><child link="lower"/><origin xyz="0 0 0.5"/><axis xyz="0 1 0"/></joint>
</robot>"#
    );
    std::fs::write(dir.join("arm.urdf"), urdf).expect("urdf");
    std::fs::write(dir.join("tool.stl"), "solid t\nendsolid t\n").expect("stl");
    let srdf = r#"<robot name="arm">
  <group_state name="bent" group="all"><joint name="elbow" value="1.2"/></group_state>
  <disable_collisions link1="base" link2="lower" reason="Never"/>
</robot>"#;
    std::fs::write(dir.join("arm.srdf"), srdf).expect("srdf");
    std::fs::write(dir.join("other.srdf"), "<robot/>").expect("srdf");
    let toml = "name = \"arm\"\nsource = \"arm.urdf\"\n\n[collision]\ndisable = [[\"upper\", \"base\"]]\n\
                [collision.link.lower]\nfriction = 0.3\nrestitution = 0.5\n";
    std::fs::write(dir.join("arm.robot.toml"), toml).expect("robot.toml");
    dir
}

/// The lines of `output` from the one starting with `from` to the one starting with `to`.
fn section(output: &str, from: &str, to: &str) -> String {
    let start = output.find(from).unwrap_or_else(|| panic!("no {from:?} in\n{output}"));
    let end = output[start..].find(to).map_or(output.len(), |i| start + i);
    output[start..end].to_string()
}

#[test]
fn inspect_lists_shapes_surfaces_and_the_pairs_not_tested_with_their_source() {
    let dir = sample("inspect");
    let out = lagrange(&["inspect", dir.join("arm.robot.toml").to_str().unwrap()], None);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    let srdf = dir.join("arm.srdf");
    let want = format!(
        "Collision shapes (4, sizes in m):
  base   box 0.4 × 0.3 × 0.1; friction 0.8, restitution 0
  upper  cylinder radius 0.05, length 0.5 (along z); friction 0.8, restitution 0
  lower  sphere radius 0.07; friction 0.3, restitution 0.5
  lower  mesh tool.stl (convex hull, scale [0.001, 0.001, 0.001]); friction 0.3, restitution 0.5
Collision pairs not tested (4):
  base – upper  adjacent (joint `shoulder`)
  upper – lower  adjacent (joint `elbow`)
  upper – base  robot.toml
  base – lower  SRDF {} (Never)
Body pairs tested: 0
",
        srdf.display()
    );
    assert_eq!(section(&stdout, "Collision shapes", "\nWarnings"), want);
    assert!(stdout.contains("  bent  [0.0000, 1.2000]"), "{stdout}");
    assert!(stdout.contains(&format!("SRDF {}: read: 1 disabled collision pairs, 1 group states", srdf.display())));
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn srdf_names_another_file_and_is_refused_for_a_builtin() {
    let dir = sample("flag");
    let other = dir.join("other.srdf");
    let out = lagrange(&["inspect", dir.join("arm.urdf").to_str().unwrap(), "--srdf", other.to_str().unwrap()], None);
    assert!(out.status.success(), "{}", text(&out.stderr));
    let stdout = text(&out.stdout);
    assert!(stdout.contains("Collision pairs not tested (2):"), "{stdout}");
    assert!(!stdout.contains("bent"), "{stdout}");

    let out = lagrange(&["inspect", "builtin:puma560", "--srdf", other.to_str().unwrap()], None);
    assert!(!out.status.success());
    let stderr = text(&out.stderr);
    assert!(stderr.contains("builtin:puma560: --srdf") && stderr.contains("is not read with an SRDF"), "{stderr}");
    let _ = std::fs::remove_dir_all(dir);
}

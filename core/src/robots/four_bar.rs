//! A planar crank-rocker four-bar linkage, a closed kinematic loop: three bars on
//! revolute joints about z in the xy plane, the loop closed by a revolute
//! [`crate::LoopKind`] closure between the coupler's and the rocker's ends. Gravity
//! is (0, −9.81, 0), in the plane, so the linkage swings under it.
//!
//! The numbers are ours (Grashof: the shortest bar plus the longest is less than
//! the other two, so the crank turns fully): steel-like bars of 2 kg/m with a
//! 20 mm × 20 mm section.
//!
//! | bar | length \[m\] | mass \[kg\] | joint at |
//! |---|---|---|---|
//! | ground (`link0`) | 0.45 (O to D) | — | — |
//! | crank (`link1`) | 0.2 | 0.4 | O = (0, 0, 0), joint `crank` |
//! | coupler (`link2`) | 0.5 | 1.0 | A, the crank's end, joint `coupler` |
//! | rocker (`link3`) | 0.4 | 0.8 | D = (0.45, 0, 0), joint `rocker` |
//!
//! Each bar's frame sits on its joint with x along the bar; `crank` and `rocker` are
//! absolute angles from the x axis, `coupler` is relative to the crank. The closure
//! `coupler_rocker` keeps the coupler's end B = (0.5, 0, 0) on the rocker's end
//! (0.4, 0, 0): 5 rows, of which 2 are independent in the plane, so the mechanism
//! keeps 3 − 2 = 1 degree of freedom.

use nalgebra::{DVector, Vector2, Vector3};

use super::{BuiltinRobot, valid};
use crate::model::{JointKind, JointSpec, JointType, LoopKind, LoopSpec, ModelBuilder};
use crate::spatial::{SpatialInertia, Transform};

/// \[m\] the bars' lengths: ground (O to D), crank, coupler, rocker.
pub const LENGTHS: [f64; 4] = [0.45, 0.2, 0.5, 0.4];

/// \[kg/m\] the bars' mass per length.
pub const LINEAR_DENSITY: f64 = 2.0;

/// \[m\] the bars' square section's side.
pub const SECTION: f64 = 0.02;

/// \[m/s²\] g, gravity being (0, −g, 0).
pub const G: f64 = 9.81;

/// A uniform bar of `length` along x from the frame's origin.
pub fn bar(length: f64) -> SpatialInertia {
    let mass = LINEAR_DENSITY * length;
    SpatialInertia::from_mass_com_inertia(
        mass,
        Vector3::new(length / 2.0, 0.0, 0.0),
        crate::inertia::solid_box(mass, length, SECTION, SECTION),
    )
}

/// The joint angles \[rad\] (`crank`, `coupler`, `rocker`) that close the loop at crank
/// angle `crank` \[rad\], with the coupler above the line from A to D (the assembly the
/// default pose shows); `None` when the bars cannot reach.
pub fn closed_pose(crank: f64) -> Option<DVector<f64>> {
    let [d, a, b, c] = LENGTHS;
    let p_a = Vector2::new(a * crank.cos(), a * crank.sin());
    let p_d = Vector2::new(d, 0.0);
    let ad = p_d - p_a;
    let distance = ad.norm();
    // B on the circles of radius b about A and c about D.
    let along = (b * b - c * c + distance * distance) / (2.0 * distance);
    let height_squared = b * b - along * along;
    if height_squared < 0.0 {
        return None;
    }
    let unit = ad / distance;
    let normal = Vector2::new(-unit.y, unit.x);
    let p_b = p_a + unit * along + normal * height_squared.sqrt();
    let coupler = (p_b - p_a).y.atan2((p_b - p_a).x) - crank;
    let rocker = (p_b - p_d).y.atan2((p_b - p_d).x);
    Some(DVector::from_vec(vec![crank, coupler, rocker]))
}

/// The linkage, its default pose at crank 30° and the pose at crank 90°.
pub fn robot() -> BuiltinRobot {
    let [d, a, b, c] = LENGTHS;
    let at_x = |x: f64| Transform::from_translation(Vector3::new(x, 0.0, 0.0));
    let revolute = |name: &str, parent: &str, child: &str, x: f64| {
        JointSpec::new(name, JointType::Moving(JointKind::Revolute), parent, child, at_x(x), Vector3::z())
    };
    let mut builder = ModelBuilder::new("four_bar");
    builder
        .gravity(Vector3::new(0.0, -G, 0.0))
        .add_link("link0", SpatialInertia::zero())
        .add_link("link1", bar(a))
        .add_link("link2", bar(b))
        .add_link("link3", bar(c))
        .add_joint(revolute("crank", "link0", "link1", 0.0))
        .add_joint(revolute("coupler", "link1", "link2", a))
        .add_joint(revolute("rocker", "link0", "link3", d))
        .add_loop(LoopSpec {
            name: "coupler_rocker".into(),
            link_a: "link2".into(),
            x_link_a_frame: at_x(b),
            link_b: "link3".into(),
            x_link_b_frame: at_x(c),
            kind: LoopKind::Revolute,
            axis: Vector3::z(),
        });
    let pose = |degrees: f64| closed_pose(degrees.to_radians()).expect("a Grashof crank turns fully");
    BuiltinRobot {
        model: valid(builder.build(), "four_bar"),
        poses: vec![("crank_30", pose(30.0)), ("crank_90", pose(90.0))],
        description: "planar crank-rocker four-bar linkage, a closed loop (revolute closure), gravity in its plane",
    }
}

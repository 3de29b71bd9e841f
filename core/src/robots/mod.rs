//! Built-in robots: the seed chapter's worked examples and exercises, and the
//! Puma 560 exactly as the Robotics Toolbox for Python 1.5.0 defines it.
//!
//! | name | what | chapter |
//! |---|---|---|
//! | `puma560` | Unimation Puma 560, standard DH, armature and friction | 5.4.2 (`mdl_puma560`) |
//! | `one_link_geared_arm` | one link driven by a DC motor through a gearbox | example 5.2, (5.13) |
//! | `rp_arm` | rotating and sliding point masses | example 5.3, (5.14) |
//! | `rr_payload` | planar RR arm with a point payload at the tip | examples 5.4, 5.5, (5.15)–(5.16), (5.32)–(5.36) |
//! | `scara` | SCARA RRP of thin rods, standard DH | example 5.6, (5.37)–(5.38) |
//! | `rr_simulink` | the RR arm of `dynamic2dof.m`, joint viscous friction 30 | example 5.7 |
//! | `cartesian_ppp` | Cartesian PPP robot of 1 kg boxes | exercise BT2 |
//! | `four_bar` | planar crank-rocker linkage, a closed loop (ours, not the chapter's) | — |
//!
//! Every module documents where each parameter comes from; where the chapter gives no
//! number the value is ours, chosen to be plausible and stated there. Links are named
//! `link0` (the base) … `linkn`, and every model's joint order is base to tip.

use nalgebra::DVector;

use crate::model::Model;

pub mod cartesian_ppp;
pub mod four_bar;
pub mod one_link_geared_arm;
mod planar_rr;
pub mod puma560;
pub mod rp_arm;
pub mod rr_payload;
pub mod rr_simulink;
pub mod scara;

/// A built-in robot: its model, named poses and a one-line description.
#[derive(Clone, Debug)]
pub struct BuiltinRobot {
    /// The model (joints, inertias, actuators, limits, gravity).
    pub model: Model,
    /// Named joint configurations [rad or m, model joint order]; the first is the
    /// default initial pose.
    pub poses: Vec<(&'static str, DVector<f64>)>,
    /// What the robot is and where it comes from, in one line.
    pub description: &'static str,
}

impl BuiltinRobot {
    /// The default pose (the first of [`BuiltinRobot::poses`]).
    pub fn default_pose(&self) -> &DVector<f64> {
        &self.poses[0].1
    }

    /// The pose called `name`, if there is one.
    pub fn pose(&self, name: &str) -> Option<&DVector<f64>> {
        self.poses.iter().find(|(n, _)| *n == name).map(|(_, q)| q)
    }
}

const NAMES: [&str; 8] =
    ["puma560", "one_link_geared_arm", "rp_arm", "rr_payload", "scara", "rr_simulink", "cartesian_ppp", "four_bar"];

/// The names [`builtin`] knows (`builtin:NAME` on the command line).
pub fn names() -> &'static [&'static str] {
    &NAMES
}

/// The built-in robot called `name`, or `None` when there is no such robot
/// (see [`names`]).
pub fn builtin(name: &str) -> Option<BuiltinRobot> {
    match name {
        "puma560" => Some(puma560::robot()),
        "one_link_geared_arm" => Some(one_link_geared_arm::robot()),
        "rp_arm" => Some(rp_arm::robot()),
        "rr_payload" => Some(rr_payload::robot()),
        "scara" => Some(scara::robot()),
        "rr_simulink" => Some(rr_simulink::robot()),
        "cartesian_ppp" => Some(cartesian_ppp::robot()),
        "four_bar" => Some(four_bar::robot()),
        _ => None,
    }
}

/// The model of a built-in table, which is valid by construction (the tests build
/// every robot).
fn valid(model: Result<Model, crate::model::BuildError>, name: &str) -> Model {
    model.unwrap_or_else(|e| panic!("the built-in robot `{name}` is invalid: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_name_builds_with_poses_of_the_right_size() {
        for &name in names() {
            let robot = builtin(name).unwrap();
            assert_eq!(robot.model.name(), name);
            assert!(!robot.poses.is_empty() && !robot.description.is_empty());
            for (pose, q) in &robot.poses {
                assert_eq!(q.len(), robot.model.nv(), "{name} {pose}");
            }
        }
        assert!(builtin("nope").is_none());
    }
}

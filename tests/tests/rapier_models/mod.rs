//! The models the rapier suites run on: every built-in robot, the bundled UR5 and the
//! URDFs of the CAD samples (the collection when present, else those the repository
//! keeps, with a `SKIPPED:` note; see [`lagrange_test_support`]). A sample that does
//! not import must be named in [`EXPECTED_IMPORT_FAILURES`].

use std::path::Path;

use lagrange::Model;
use lagrange_cad::urdf::{UrdfOptions, load};
use lagrange_rapier::compare::{ValidationOptions, comparison_model, unit_acceleration_torques};
use nalgebra::DVector;

/// The sample URDFs that are refused on purpose (not well-formed XML, a xacro that
/// only an including file uses): named expected failures, never silent skips.
pub const EXPECTED_IMPORT_FAILURES: &[&str] =
    &["urdf_fusion360_basic_robot_mm/urdf/materials.xacro", "urdf_puma560_handmade_bad/puma560_malformed_xml.urdf"];

/// One model with where its trajectories start.
pub struct Case {
    /// What to call it in messages.
    pub name: String,
    /// The model as loaded (the comparisons strip friction, motors and stops).
    pub model: Model,
    /// [rad or m] the default pose: a built-in's first, zeros for a URDF.
    pub initial_q: DVector<f64>,
    /// [rad or m] the named poses (built-ins only).
    pub poses: Vec<DVector<f64>>,
}

impl Case {
    /// The validation options: the library's defaults from the default pose, with the
    /// named poses and a second run under unit-acceleration torques.
    pub fn options(&self) -> ValidationOptions {
        let mut options = ValidationOptions::new(&self.model);
        options.initial_q = self.initial_q.clone();
        options.poses = self.poses.clone();
        let torques = unit_acceleration_torques(&comparison_model(&self.model), &self.initial_q);
        options.torques = Some(torques.expect("one per joint"));
        options
    }
}

/// The URDF at `path` as a case from q = 0; `None` only for a named expected failure
/// (any other import error fails the suite).
fn urdf_case(name: String, path: &Path) -> Option<Case> {
    match load(path, &UrdfOptions::default()) {
        Ok(robot) => {
            assert!(!EXPECTED_IMPORT_FAILURES.contains(&name.as_str()), "{name} is expected to fail but imports");
            let nv = robot.model.nv();
            Some(Case { name, model: robot.model, initial_q: DVector::zeros(nv), poses: Vec::new() })
        }
        Err(e) => {
            assert!(EXPECTED_IMPORT_FAILURES.contains(&name.as_str()), "{name} does not import: {e}");
            lagrange_test_support::expected_failure(&format!("{name} is refused: {e}"));
            None
        }
    }
}

/// Every built-in robot, the bundled UR5 and the importable CAD samples.
pub fn cases() -> Vec<Case> {
    let mut cases: Vec<Case> = lagrange::robots::names()
        .iter()
        .map(|name| {
            let robot = lagrange::robots::builtin(name).expect("built-in");
            Case {
                name: format!("builtin:{name}"),
                initial_q: robot.default_pose().clone(),
                poses: robot.poses.iter().map(|(_, q)| q.clone()).collect(),
                model: robot.model,
            }
        })
        .collect();
    let ur5 = lagrange_test_support::repo_file("assets/ur5/ur5_robot.urdf");
    cases.push(urdf_case("assets/ur5/ur5_robot.urdf".into(), &ur5).expect("the bundled UR5 imports"));
    let files = lagrange_test_support::sample_files("urdf_", &[".urdf", ".xacro"]);
    let samples: Vec<Case> = files.iter().filter_map(|f| urdf_case(lagrange_test_support::sample_name(f), f)).collect();
    // Every sample URDF imports but the named expected failures: 6 of the collection,
    // or the 3 the repository keeps (the Fusion 360 xacro, the Panda, the UR5).
    let expected = if lagrange_test_support::sample_collection().is_some() { 6 } else { 3 };
    assert_eq!(samples.len(), expected, "the CAD samples that import");
    cases.extend(samples);
    cases
}

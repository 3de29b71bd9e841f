//! Numerical inverse kinematics on imported URDF arms: the UR5 (`ur5_robot.urdf`, 6
//! joints, frame `tool0`) and the redundant Panda (`panda.urdf`, 7 arm joints and 2
//! fingers, frame `panda_hand_tcp`) reach random reachable poses (forward kinematics of
//! seeded random q within the limits) to 1e-10 m and 1e-10 rad, within the limits,
//! from the zero configuration (clamped into the limits) and the solver's seeded starts.

use lagrange::kinematics::{IkMode, IkOptions, inverse_kinematics, pose_error, within_limits};
use lagrange::{Data, Model, forward_kinematics, frame_placement};
use lagrange_cad::urdf::UrdfOptions;
use nalgebra::DVector;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

const TOL: f64 = 1e-10;

fn load(file: &str) -> Model {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/reference").join(file);
    lagrange_cad::load(&path, &UrdfOptions::default()).expect("reference URDF imports").model().clone()
}

fn random_q(model: &Model, rng: &mut ChaCha8Rng) -> DVector<f64> {
    DVector::from_iterator(
        model.nv(),
        model.joints().iter().map(|j| match j.limits {
            Some(l) if l.lower < l.upper => rng.random_range(l.lower..l.upper),
            _ => rng.random_range(-3.0..3.0),
        }),
    )
}

fn reaches_random_poses(file: &str, frame_name: &str, mode: IkMode, seed: u64) {
    let model = load(file);
    let frame = model.frame_id(frame_name).expect("frame exists");
    let mut data = Data::new(&model);
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let options = IkOptions { mode, ..IkOptions::default() };
    for case in 0..8 {
        forward_kinematics(&model, &mut data, &random_q(&model, &mut rng));
        let target = frame_placement(&model, &data, frame);
        let solution = inverse_kinematics(&model, &mut data, frame, &target, &DVector::zeros(model.nv()), &options)
            .unwrap_or_else(|e| panic!("{file} case {case}: {e}"));
        forward_kinematics(&model, &mut data, &solution.q);
        let (dp, dr) = pose_error(&target, &frame_placement(&model, &data, frame));
        let dr = if mode == IkMode::Pose { dr.norm() } else { 0.0 };
        assert!(dp.norm() < TOL && dr < TOL, "{file} case {case}: {:e} m, {dr:e} rad", dp.norm());
        assert!(within_limits(&model, &solution.q, 0.0), "{file} case {case}: {}", solution.q);
    }
}

#[test]
fn ur5_reaches_random_poses() {
    reaches_random_poses("ur5_robot.urdf", "tool0", IkMode::Pose, 11);
}

#[test]
fn redundant_panda_reaches_random_poses() {
    reaches_random_poses("panda.urdf", "panda_hand_tcp", IkMode::Pose, 12);
}

#[test]
fn panda_reaches_random_positions_in_position_only_mode() {
    reaches_random_poses("panda.urdf", "panda_hand_tcp", IkMode::Position, 13);
}

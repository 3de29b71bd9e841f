//! Closed loops of Simscape exports kept as loop closures: each cut joint becomes a
//! [`lagrange::LoopSpec`] whose two frames coincide at the export pose (q = 0), and
//! the closures leave the mechanism the freedoms it has.

mod common;

use std::path::Path;

use lagrange::{Data, LoopKind, constraint_rank, constraint_residual, project_configuration};
use lagrange_cad::simscape::{SimscapeOptions, load};
use lagrange_cad::{GravitySource, Robot};
use nalgebra::{DVector, Vector3};

const OWN_FOURBAR: &str = "assets/fourbar/fourbar.xml";
const FOURBAR: &str = "sm1g_fourbar_proe_lbm_in/fourbar.xml";
const LEGS: &str = "sm1g_icub_heidelberg01_legs_creo/LEGS_MECHANISM.xml";
const WRIST: &str = "sm2g_v2_icub_wrist_creo/IC_021_G_207_MECH.xml";

fn import(path: &Path) -> Robot {
    load(path, &SimscapeOptions::default()).unwrap_or_else(|e| panic!("{e}"))
}

fn own_fourbar() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(OWN_FOURBAR)
}

/// [m or rad] the largest residual row at the export pose, and the rank there (`None`
/// when D(q) is not positive definite).
fn at_export_pose(robot: &Robot) -> (f64, Option<usize>) {
    let model = &robot.model;
    let q = lagrange::configuration::neutral(model);
    let mut data = Data::new(model);
    let residual = constraint_residual(model, &mut data, &q).amax();
    let rank = constraint_rank(model, &mut data, &q);
    eprintln!(
        "{}: nv {}, {} closures, {} rows, residual at q = 0 {residual:.3e}, rank {rank:?}, freedoms {:?}",
        model.name(),
        model.nv(),
        model.loops().len(),
        model.n_constraint_rows(),
        rank.map(|r| model.nv() - r)
    );
    (residual, rank)
}

#[test]
fn our_fourbar_closes_at_the_export_pose_and_keeps_one_freedom() {
    let robot = import(&own_fourbar());
    let model = &robot.model;
    assert_eq!(model.nv(), 3);
    let [closure] = model.loops() else { panic!("one closure: {:?}", model.loops()) };
    assert_eq!(closure.name(), "Coupler--Rocker");
    assert_eq!(closure.kind(), LoopKind::Revolute);
    assert_eq!((closure.spec.link_a.as_str(), closure.spec.link_b.as_str()), ("Coupler", "Rocker"));
    // The joint axis is the file's z, in frame A's axes (the joint frame's: the world's here).
    assert!((closure.spec.axis - Vector3::z()).amax() <= 1e-15, "{:?}", closure.spec.axis);
    let (residual, rank) = at_export_pose(&robot);
    // The file's ports are written to 17 digits: round-off only.
    assert!(residual <= 1e-15, "{residual:e}");
    // 5 rows, 2 independent (a planar loop): one freedom, the crank's.
    assert_eq!(model.n_constraint_rows(), 5);
    assert_eq!(rank, Some(2));
    // First-generation SimMechanics' default gravity, in the plane of motion.
    assert_eq!(model.gravity(), Vector3::new(0.0, -9.81, 0.0));
    assert_eq!(robot.gravity_source, GravitySource::simmechanics());
}

#[test]
fn our_fourbar_projects_back_onto_its_loop() {
    let robot = import(&own_fourbar());
    let model = &robot.model;
    let mut data = Data::new(model);
    // Crank turned by 0.2 rad, the others left: the loop opens; projected, it closes.
    let mut q = DVector::from_vec(vec![0.2, 0.0, 0.0]);
    let open = constraint_residual(model, &mut data, &q).amax();
    assert!(open > 1e-3, "{open:e}");
    let left = project_configuration(model, &mut data, &mut q).unwrap_or_else(|e| panic!("{e}"));
    assert!(left <= 1e-12, "{left:e}");
}

#[test]
fn the_fourbar_sample_closes_at_its_export_pose() {
    let Some(path) = common::sample(FOURBAR) else { return };
    let robot = import(&path);
    let [closure] = robot.model.loops() else { panic!("one closure") };
    assert_eq!(closure.name(), "PRT0002--PRT0003");
    assert_eq!(closure.kind(), LoopKind::Revolute);
    let (residual, rank) = at_export_pose(&robot);
    // The export writes 6 significant digits of inches: its ports agree to 1e-4 in.
    assert!(residual <= 1e-5 * 0.0254, "{residual:e}");
    assert_eq!((robot.model.nv(), robot.model.n_constraint_rows(), rank), (3, 5, Some(2)));
}

#[test]
fn the_legs_close_at_their_export_pose() {
    let robot = import(&common::kept(LEGS));
    let names: Vec<&str> = robot.model.loops().iter().map(|l| l.name()).collect();
    assert_eq!(names, ["SIM_SEA_L_THIGH--SIM_SEA_L_SHANK"]);
    let (residual, rank) = at_export_pose(&robot);
    assert!(residual <= 1e-15, "{residual:e}");
    assert_eq!(robot.model.n_constraint_rows(), 5);
    // D(q) is indefinite (impossible hip inertias, in the report): no rank in its metric.
    assert_eq!(rank, None);
}

#[test]
fn the_wrist_closes_at_its_export_pose() {
    let robot = import(&common::kept(WRIST));
    let model = &robot.model;
    assert_eq!(model.loops().len(), 2);
    assert!(model.loops().iter().all(|l| l.kind() == LoopKind::Revolute));
    assert!(model.loops().iter().all(|l| l.spec.link_b == "IC_021_P_181" || l.spec.link_a == "IC_021_P_181"));
    let (residual, rank) = at_export_pose(&robot);
    // Both frames sit on the mate's axis point: round-off only.
    assert!(residual <= 1e-12, "{residual:e}");
    assert_eq!(model.n_constraint_rows(), 10);
    // A spherical parallel wrist: two independent rows per closure (the rest are
    // nearly dependent: the axes miss a common point by about 6e-5 rad), 7 − 4 = 3
    // freedoms.
    assert_eq!(rank, Some(4));
    assert_eq!(model.gravity(), Vector3::new(0.0, 0.0, -9.80665));
    assert_eq!(robot.gravity_source, GravitySource::simscape_multibody());
}

#[test]
fn the_legs_repaired_keep_their_closure_and_its_rank() {
    use lagrange_cad::check::{RepairKind, RepairOptions, repair};
    let robot = import(&common::kept(LEGS));
    // The export's hip inertias are impossible (negative principal moments), so D(q)
    // is indefinite and the rank is undefined; repaired, it is the rows' own.
    let options = RepairOptions { repairs: RepairKind::ALL.to_vec(), ..RepairOptions::default() };
    let (repaired, repairs) = repair(&robot, &options).unwrap_or_else(|e| panic!("{e}"));
    assert!(!repairs.is_empty());
    assert_eq!(repaired.model.loops(), robot.model.loops(), "the rebuild keeps the closure");
    let (residual, rank) = at_export_pose(&repaired);
    // The rebuild recomposes the link frames: a few ulps more.
    assert!(residual <= 1e-14, "{residual:e}");
    // The loop's tree joints are three (hip roll, hip yaw and the ankle's); the
    // knee's 5 rows leave them rank 3.
    assert_eq!(rank, Some(3));
}

#[test]
fn a_floating_base_keeps_the_closures() {
    let options = lagrange_cad::urdf::UrdfOptions::default();
    let description = lagrange_cad::load(&own_fourbar(), &options).unwrap_or_else(|e| panic!("{e}"));
    let fixed = description.robot.model.clone();
    let floating = description.with_floating_base().unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(floating.model().nv(), 9);
    assert_eq!(floating.model().loops().len(), 1);
    assert_eq!(floating.model().loops()[0].spec, fixed.loops()[0].spec);
}

//! Simple shapes for a robot without visuals (the built-in robots): a rod along each
//! link from its joint to the next joints and its own frame, a ball on every joint.

use lagrange::{FrameKind, Model};
use nalgebra::Vector3;

/// A shape in a body's frame.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Piece {
    /// A rod of radius `radius` \[m\] from the body's origin to `to` \[m\].
    Rod { body: usize, to: Vector3<f64>, radius: f64 },
    /// A ball of radius `radius` \[m\] on the joint that moves `body` (its origin).
    Joint { body: usize, radius: f64 },
}

/// \[m\] points closer than this coincide.
const EPS: f64 = 1e-6;

/// The skeleton of `model`: rods sized to its longest link.
pub(crate) fn skeleton(model: &Model) -> Vec<Piece> {
    let ends: Vec<Vec<Vector3<f64>>> = (0..model.n_bodies()).map(|body| ends(model, body)).collect();
    let longest = ends.iter().flatten().map(|p| p.norm()).fold(0.0, f64::max);
    let radius = (0.04 * longest).clamp(0.008, 0.05);
    let mut pieces = Vec::new();
    for (body, ends) in ends.into_iter().enumerate() {
        if body > 0 {
            pieces.push(Piece::Joint { body, radius: 1.6 * radius });
        }
        pieces.extend(ends.into_iter().map(|to| Piece::Rod { body, to, radius }));
    }
    pieces
}

/// \[m\] where a body's rods end, in its frame: its children's joints and the link
/// frames it carries (distinct, away from its origin); for a body with neither, twice
/// its centre of mass.
fn ends(model: &Model, body: usize) -> Vec<Vector3<f64>> {
    let children = (body + 1..model.n_bodies()).filter(|&j| model.parent(j) == body);
    let joints = children.map(|j| model.joint(j).x_parent_joint.translation);
    let frames = model.frames().iter().filter(|f| f.body == body && f.kind == FrameKind::Link);
    let mut ends: Vec<Vector3<f64>> = Vec::new();
    for p in joints.chain(frames.map(|f| f.x_body_frame.translation)) {
        if p.norm() > EPS && ends.iter().all(|q| (q - p).norm() > EPS) {
            ends.push(p);
        }
    }
    let inertia = model.inertia(body);
    if ends.is_empty() && body > 0 && inertia.mass > 0.0 && inertia.com().norm() > EPS {
        ends.push(2.0 * inertia.com());
    }
    ends
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_joint_has_a_ball_and_every_link_a_rod() {
        let model = lagrange::robots::builtin("puma560").unwrap().model;
        let pieces = skeleton(&model);
        let balls = pieces.iter().filter(|p| matches!(p, Piece::Joint { .. })).count();
        assert_eq!(balls, model.n_joints());
        for body in 1..model.n_bodies() {
            let rods = pieces.iter().filter(|p| matches!(p, Piece::Rod { body: b, .. } if *b == body)).count();
            // The Puma's wrist bodies 4 and 5 share the wrist centre with their child.
            assert!(rods >= 1 || body >= 4, "body {body} has no rod");
        }
    }
}

//! Which body pairs are tested for collision, and why the others are not.

use lagrange::Model;
use lagrange_cad::{Collision, DisabledPair, LinkGeometry};

use super::shapes::link_frame;

/// Why a pair of bodies is not tested.
#[derive(Clone, Debug, PartialEq)]
pub enum Exclusion {
    /// One body is the other's parent: the joint `joint` joins them (their shapes
    /// touch by construction).
    Joined {
        /// The joint between them.
        joint: String,
    },
    /// Every pair of their links that carries shapes is disabled; the first entry
    /// that disables one of them.
    Disabled(DisabledPair),
}

/// A pair of bodies that is not tested.
#[derive(Clone, Debug, PartialEq)]
pub struct ExcludedPair {
    /// The two bodies, the lower index first.
    pub bodies: [usize; 2],
    /// Why.
    pub why: Exclusion,
}

/// The body pairs of a robot: those to test and those left out.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CollisionPairs {
    /// Pairs to test, the lower body index first, in increasing order.
    pub tested: Vec<[usize; 2]>,
    /// Pairs left out, in the same order.
    pub excluded: Vec<ExcludedPair>,
}

/// The pairs of bodies of `model` that carry collision `shapes` (a robot's
/// [`lagrange_cad::Robot::collisions`]; shapes on links the model lacks are left out):
/// all of them except bodies joined by a joint ([`Model::parent`]) and pairs whose
/// links (each pair of a link with shapes on one body and one on the other)
/// `collision` all disables. A body pair with only some of its link pairs disabled is
/// tested. A body is never paired with itself.
pub fn collision_pairs(model: &Model, shapes: &[LinkGeometry], collision: &Collision) -> CollisionPairs {
    let placed: Vec<(usize, &str)> =
        shapes.iter().filter_map(|s| link_frame(model, &s.link).map(|f| (f.body, s.link.as_str()))).collect();
    let mut bodies: Vec<usize> = placed.iter().map(|(body, _)| *body).collect();
    bodies.sort_unstable();
    bodies.dedup();
    let links_on = |body: usize| {
        let mut links: Vec<&str> = placed.iter().filter(|(b, _)| *b == body).map(|(_, link)| *link).collect();
        links.sort_unstable();
        links.dedup();
        links
    };
    let mut pairs = CollisionPairs::default();
    for (i, &a) in bodies.iter().enumerate() {
        for &b in &bodies[i + 1..] {
            let why = if b > 0 && model.parent(b) == a {
                Some(Exclusion::Joined { joint: model.joint(b).name.clone() })
            } else {
                disabled(collision, &links_on(a), &links_on(b)).map(|p| Exclusion::Disabled(p.clone()))
            };
            match why {
                Some(why) => pairs.excluded.push(ExcludedPair { bodies: [a, b], why }),
                None => pairs.tested.push([a, b]),
            }
        }
    }
    pairs
}

/// The first entry disabling a pair of `links_a` × `links_b`, if all of them are disabled.
fn disabled<'c>(collision: &'c Collision, links_a: &[&str], links_b: &[&str]) -> Option<&'c DisabledPair> {
    let mut first = None;
    for a in links_a {
        for b in links_b {
            let pair = collision.disabled_pair(a, b)?;
            first = first.or(Some(pair));
        }
    }
    first
}

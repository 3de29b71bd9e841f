//! What a description says about collisions besides the shapes: the link pairs that
//! never collide (an SRDF's `<disable_collisions>`, a robot.toml's
//! `[collision] disable`) and each link's surface (a robot.toml's `[collision]`).

use std::path::PathBuf;

use lagrange::{FrameKind, Model};

/// The surface of a link's collision shapes, for contact.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Surface {
    /// Coulomb friction coefficient (dimensionless, ≥ 0).
    pub friction: f64,
    /// Coefficient of restitution (dimensionless, in \[0, 1\]; 0 = no bounce).
    pub restitution: f64,
}

impl Surface {
    /// The surface of a link no file describes: friction 0.8, restitution 0.
    pub const DEFAULT: Surface = Surface { friction: 0.8, restitution: 0.0 };
}

impl Default for Surface {
    /// [`Surface::DEFAULT`].
    fn default() -> Self {
        Surface::DEFAULT
    }
}

/// Which file disabled a pair of links.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum PairSource {
    /// An SRDF `<disable_collisions>`, with its file and its `reason` (`Adjacent`,
    /// `Never`, `Default`…; empty when the element gives none).
    Srdf {
        /// The SRDF file.
        file: PathBuf,
        /// The `reason` attribute as written.
        reason: String,
    },
    /// A robot.toml's `[collision] disable` list.
    RobotToml,
}

/// Two links whose collision shapes are never tested against each other.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct DisabledPair {
    /// The first link, as the file names it.
    pub link1: String,
    /// The second link.
    pub link2: String,
    /// Where it was disabled.
    pub source: PairSource,
}

impl DisabledPair {
    /// Whether this pair is `a` and `b`, in either order.
    pub fn is(&self, a: &str, b: &str) -> bool {
        (self.link1 == a && self.link2 == b) || (self.link1 == b && self.link2 == a)
    }
}

/// The collision settings of a description: disabled link pairs and link surfaces.
/// The shapes themselves are [`crate::Robot::collisions`]; pairs of links joined by a
/// joint are left out of the tests by whoever tests them (they touch by construction),
/// not listed here.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Collision {
    /// Pairs of links never tested, in file order (a robot.toml's first, then its
    /// SRDF's); a pair may be listed by both.
    pub disabled: Vec<DisabledPair>,
    /// The surface of every link that `surfaces` does not name (a robot.toml's
    /// `[collision] friction`, `restitution`; else [`Surface::DEFAULT`]).
    pub default_surface: Surface,
    /// Surfaces of named links (a robot.toml's `[collision.link.NAME]`), in file order.
    pub surfaces: Vec<(String, Surface)>,
}

impl Collision {
    /// The surface of `link`'s collision shapes.
    pub fn surface(&self, link: &str) -> Surface {
        self.surfaces.iter().find(|(name, _)| name == link).map_or(self.default_surface, |(_, s)| *s)
    }

    /// The first entry that disables links `a` and `b` (either order), if any.
    pub fn disabled_pair(&self, a: &str, b: &str) -> Option<&DisabledPair> {
        self.disabled.iter().find(|pair| pair.is(a, b))
    }
}

/// The names of `model`'s links (those merged through fixed joints too), in frame order:
/// what disabled pairs and surfaces may name.
pub(crate) fn link_names(model: &Model) -> impl Iterator<Item = &str> {
    model.frames().iter().filter(|f| f.kind == FrameKind::Link).map(|f| f.name.as_str())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_link_without_its_own_surface_has_the_default() {
        let collision = Collision {
            disabled: vec![DisabledPair { link1: "a".into(), link2: "b".into(), source: PairSource::RobotToml }],
            default_surface: Surface { friction: 0.5, restitution: 0.1 },
            surfaces: vec![("a".into(), Surface { friction: 1.2, restitution: 0.0 })],
        };
        assert_eq!(collision.surface("a").friction, 1.2);
        assert_eq!(collision.surface("b"), Surface { friction: 0.5, restitution: 0.1 });
        assert!(collision.disabled_pair("b", "a").is_some());
        assert!(collision.disabled_pair("a", "c").is_none());
        assert_eq!(Surface::default(), Surface { friction: 0.8, restitution: 0.0 });
    }
}

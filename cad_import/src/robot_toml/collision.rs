//! `[collision]` → the description's [`Collision`]: disabled link pairs and link
//! surfaces, every link name checked against the model.

use lagrange::Model;

use super::checks::{Rule, bad_value, number};
use super::document::{Document, Step};
use super::raw::{RawCollision, RawSurface};
use crate::collision::link_names;
use crate::{Collision, DisabledPair, ImportError, PairSource, Surface};

/// The collision settings `table` gives for `model` (the defaults without one).
///
/// Errors ([`ImportError::BadValue`] at the value): a `disable` entry that is not two
/// link names, a name that is no link of the model, a friction < 0 or a restitution
/// outside \[0, 1\].
pub(crate) fn collision(doc: &Document, table: Option<&RawCollision>, model: &Model) -> Result<Collision, ImportError> {
    let Some(table) = table else { return Ok(Collision::default()) };
    let links: Vec<&str> = link_names(model).collect();
    let check_link = |path: &[Step], name: &str| {
        if links.contains(&name) {
            return Ok(());
        }
        let problem = format!("the model has no link `{name}`");
        Err(bad_value(doc, path, problem, format!("one of the model's links ({})", links.join(", "))))
    };
    let mut disabled = Vec::new();
    for (i, pair) in table.disable.iter().enumerate() {
        let path = [Step::Key("collision"), Step::Key("disable"), Step::Index(i)];
        let [link1, link2] = pair.as_slice() else {
            let problem = format!("{} link names", pair.len());
            return Err(bad_value(doc, &path, problem, "two link names, [\"link_a\", \"link_b\"]".to_string()));
        };
        for (k, link) in [link1, link2].into_iter().enumerate() {
            check_link(&[path[0], path[1], path[2], Step::Index(k)], link)?;
        }
        disabled.push(DisabledPair { link1: link1.clone(), link2: link2.clone(), source: PairSource::RobotToml });
    }
    let top = RawSurface { friction: table.friction, restitution: table.restitution };
    let default_surface = surface(doc, &[Step::Key("collision")], &top, Surface::DEFAULT)?;
    let mut names: Vec<&String> = table.link.keys().collect();
    names.sort_by_key(|name| doc.key_offset(&[Step::Key("collision"), Step::Key("link"), Step::Key(name)]));
    let mut surfaces = Vec::new();
    for name in names {
        let path = [Step::Key("collision"), Step::Key("link"), Step::Key(name)];
        check_link(&path, name)?;
        surfaces.push((name.clone(), surface(doc, &path, &table.link[name], default_surface)?));
    }
    Ok(Collision { disabled, default_surface, surfaces })
}

/// `base` with the keys of the table at `path` checked and applied.
fn surface(doc: &Document, path: &[Step], raw: &RawSurface, base: Surface) -> Result<Surface, ImportError> {
    let at = |key: &'static str| {
        let mut p = path.to_vec();
        p.push(Step::Key(key));
        p
    };
    let friction = raw.friction.map_or(Ok(base.friction), |v| {
        number(doc, &at("friction"), v, "friction coefficient", "", Rule::NonNegative)
    })?;
    let restitution = raw.restitution.map_or(Ok(base.restitution), |v| {
        number(doc, &at("restitution"), v, "coefficient of restitution", "", Rule::UnitInterval)
    })?;
    Ok(Surface { friction, restitution })
}

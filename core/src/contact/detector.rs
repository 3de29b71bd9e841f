//! Where contacts come from: geometry the core does not know.

use super::Contact;
use crate::data::Data;
use crate::model::Model;

/// Finds a robot's contacts at the poses of `data.x_world_body` (filled by
/// [`crate::forward_kinematics`]), appending them to `contacts` (which the caller
/// clears). Implementations keep their own buffers so that a step allocates nothing.
pub trait ContactDetector {
    /// Appends the contacts at the current poses, within the given margin \[m\].
    fn detect(&mut self, model: &Model, data: &Data, margin: f64, contacts: &mut Vec<Contact>);
}

/// A world with nothing to touch.
#[derive(Clone, Copy, Debug, Default)]
pub struct NoContacts;

impl ContactDetector for NoContacts {
    fn detect(&mut self, _: &Model, _: &Data, _: f64, _: &mut Vec<Contact>) {}
}

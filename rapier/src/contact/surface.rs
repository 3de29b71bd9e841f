//! How two surfaces make one contact's friction and restitution.

use lagrange_cad::Surface;

/// The friction coefficient and restitution of a contact between surfaces `a` and `b`:
/// the average of each (rapier's default `CoefficientCombineRule::Average`), so that the
/// robot meets a rapier body with the coefficients rapier would give the same pair.
pub fn combine(a: Surface, b: Surface) -> Surface {
    Surface { friction: 0.5 * (a.friction + b.friction), restitution: 0.5 * (a.restitution + b.restitution) }
}

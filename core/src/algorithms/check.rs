//! Size checks done once at the entry of each algorithm.

use nalgebra::DVector;

use crate::model::Model;

/// Panics with a clear message when `v` (a velocity, acceleration or torque) does not
/// have `nv` entries. Sizes are the caller's contract (as in nalgebra), not user input.
#[inline]
pub(crate) fn joint_vector(model: &Model, v: &DVector<f64>, what: &str) {
    assert_eq!(
        v.len(),
        model.nv(),
        "{what} has {} entries, model `{}` has {} degrees of freedom",
        v.len(),
        model.name(),
        model.nv()
    );
}

/// Panics with a clear message when the configuration `q` does not have `nq` entries.
#[inline]
pub(crate) fn configuration(model: &Model, q: &DVector<f64>) {
    assert_eq!(
        q.len(),
        model.nq(),
        "q has {} entries, model `{}` has {} configuration coordinates",
        q.len(),
        model.name(),
        model.nq()
    );
}

/// Panics with a clear message when an algorithm that needs every joint to have one
/// degree of freedom is given a model with a spherical or free-flyer joint.
#[inline]
pub(crate) fn scalar(model: &Model, algorithm: &str) {
    assert!(
        model.is_scalar(),
        "{algorithm} needs joints with one degree of freedom each; model `{}` has a spherical or free-flyer joint",
        model.name()
    );
}

/// Panics with a clear message when `locked` does not have `nv` entries or marks a
/// coordinate of a spherical or free-flyer joint.
#[inline]
pub(crate) fn lock_mask(model: &Model, locked: &[bool]) {
    assert_eq!(
        locked.len(),
        model.nv(),
        "locked has {} entries, model `{}` has {} degrees of freedom",
        locked.len(),
        model.name(),
        model.nv()
    );
    for (k, _) in locked.iter().enumerate().filter(|(_, l)| **l) {
        let joint = model.dof_joint(k);
        assert!(
            joint.kind.is_scalar(),
            "locked marks coordinate {k} of the {} joint `{}` in model `{}`; only one-degree-of-freedom joints lock",
            joint.kind.name(),
            joint.name,
            model.name()
        );
    }
}

/// Panics with a clear message when `f_ext` does not have one wrench per body.
#[inline]
pub(crate) fn wrench_vector(model: &Model, f_ext: &[crate::spatial::Force]) {
    assert_eq!(
        f_ext.len(),
        model.n_bodies(),
        "f_ext has {} wrenches, model `{}` has {} bodies (world included)",
        f_ext.len(),
        model.name(),
        model.n_bodies()
    );
}

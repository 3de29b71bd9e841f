//! A model rebuilt through [`lagrange::ModelBuilder`] with some links' inertias and
//! some joints' limits replaced (the model itself is immutable). Its loop closures
//! and joint couplings are kept (their specs name links and joints, which keep their
//! names).

use std::collections::HashMap;

use lagrange::{BuildError, FrameKind, JointSpec, JointType, Model, ModelBuilder, PositionLimits, SpatialInertia};

/// `model` with the links of `inertias` given those inertias (in the link frame) and the
/// joints of `limits` those limits; everything else as it was. Links and joints are
/// given to the builder in the model's frame order, so the bodies keep their order.
pub(crate) fn rebuilt(
    model: &Model,
    inertias: &HashMap<String, SpatialInertia>,
    limits: &HashMap<String, PositionLimits>,
) -> Result<Model, BuildError> {
    builder(model, inertias, limits).build()
}

/// `model` with its root link floating: a free-flyer [`lagrange::ROOT_JOINT`] from the
/// world to it, everything else as it was.
pub(crate) fn floating(model: &Model) -> Result<Model, BuildError> {
    builder(model, &HashMap::new(), &HashMap::new()).floating_base(true).build()
}

/// `model` with the loop closures `loops` added to its own (as [`rebuilt`] rebuilds it).
pub(crate) fn with_loops(model: &Model, loops: Vec<lagrange::LoopSpec>) -> Result<Model, BuildError> {
    let mut builder = builder(model, &HashMap::new(), &HashMap::new());
    for closure in loops {
        builder.add_loop(closure);
    }
    builder.build()
}

fn builder(
    model: &Model,
    inertias: &HashMap<String, SpatialInertia>,
    limits: &HashMap<String, PositionLimits>,
) -> ModelBuilder {
    let mut builder = ModelBuilder::new(model.name());
    builder.gravity(model.gravity());
    let frames = model.frames();
    for frame in frames.iter().filter(|f| f.kind == FrameKind::Link) {
        builder.add_link(&frame.name, inertias.get(&frame.name).copied().unwrap_or(frame.inertia));
    }
    for (index, frame) in frames.iter().enumerate() {
        if frame.kind == FrameKind::Link {
            continue;
        }
        // A joint hangs from its parent link; its child link hangs from it.
        let parent = frame.parent.and_then(|p| frames.get(p));
        let child = frames.iter().find(|f| f.kind == FrameKind::Link && f.parent == Some(index));
        let (Some(parent), Some(child)) = (parent, child) else { continue };
        let x_body_parent = parent.x_body_frame;
        let spec = if frame.kind == FrameKind::FixedJoint {
            let x_parent_joint = x_body_parent.inverse() * frame.x_body_frame;
            JointSpec::new(
                &frame.name,
                JointType::Fixed,
                &parent.name,
                &child.name,
                x_parent_joint,
                nalgebra::Vector3::z(),
            )
        } else {
            let joint = model.joint(frame.body);
            let x_parent_joint = x_body_parent.inverse() * joint.x_parent_joint;
            let moving = JointType::Moving(joint.kind);
            let mut spec =
                JointSpec::new(&joint.name, moving, &parent.name, &child.name, x_parent_joint, joint.axis.into_inner());
            spec.limits = limits.get(&joint.name).copied().or(joint.limits);
            spec.effort_limit = joint.effort_limit;
            spec.velocity_limit = joint.velocity_limit;
            spec.dynamics = joint.dynamics;
            spec.actuator = joint.actuator;
            spec
        };
        builder.add_joint(spec);
    }
    for closure in model.loops() {
        builder.add_loop(closure.spec.clone());
    }
    for coupling in model.couplings() {
        builder.add_coupling(coupling.spec.clone());
    }
    builder
}

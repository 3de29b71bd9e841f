//! The multibody graph both Simscape generations are read into: bodies and the
//! joints between them, in SI units and world coordinates at the export pose,
//! before any tree is chosen (see [`super::tree`]).
//!
//! Frames are named `x_a_b` (the pose of `b` in `a`, see [`lagrange::Transform`]);
//! "world" is the CAD assembly's frame and "export pose" the configuration the CAD
//! model was in when it was exported, which becomes `q = 0`.

use std::path::{Path, PathBuf};

use lagrange::Transform;
use nalgebra::{Matrix3, Unit, Vector3};

use crate::Warning;
use crate::urdf::xml::Site;

/// A multibody graph: bodies connected by joints, possibly in closed loops.
#[derive(Clone, Debug)]
pub(crate) struct Graph {
    /// The model's name (the assembly's).
    pub(crate) name: String,
    /// The root element, for messages about the whole model.
    pub(crate) site: Site,
    /// Every body, grounds included, in document order.
    pub(crate) bodies: Vec<Body>,
    /// Every joint, in document order; `base` and `follower` index [`Self::bodies`].
    pub(crate) joints: Vec<Joint>,
    /// What the reader found suspicious, in document order.
    pub(crate) warnings: Vec<Warning>,
}

/// A rigid body (a CAD part), or a ground fixed in the world.
#[derive(Clone, Debug)]
pub(crate) struct Body {
    /// Unique name among the graph's bodies (the tree's link name).
    pub(crate) name: String,
    /// The element that defines the body.
    pub(crate) site: Site,
    /// A ground: fixed in the world (massless, no geometry).
    pub(crate) is_ground: bool,
    /// A massless body a reader inserted between the primitives of one joint
    /// (a universal joint as a chain of revolutes): it is not warned
    /// about being massless.
    pub(crate) is_synthetic: bool,
    /// Pose of the body frame in the world at the export pose (`x_world_body`).
    /// The body frame is the part's own CAD frame (meshes are given in it).
    pub(crate) x_world_body: Transform,
    /// \[kg\] mass.
    pub(crate) mass: f64,
    /// \[m\] centre of mass in the body frame.
    pub(crate) com_body: Vector3<f64>,
    /// \[kg m²\] inertia tensor about the centre of mass, in body-frame axes.
    pub(crate) inertia_com_body: Matrix3<f64>,
    /// The element that gives the mass properties (for inertia-defect warnings).
    pub(crate) inertia_site: Site,
    /// Display geometry attached to the body.
    pub(crate) meshes: Vec<Mesh>,
    /// Extra named frames on the body (sensor or user frames), kept as frames of
    /// the model.
    pub(crate) frames: Vec<BodyFrame>,
}

impl Body {
    /// A massless body at `x_world_body` with no geometry and no frames.
    pub(crate) fn massless(name: impl Into<String>, site: Site, x_world_body: Transform) -> Self {
        Self {
            name: name.into(),
            inertia_site: site.clone(),
            site,
            is_ground: false,
            is_synthetic: false,
            x_world_body,
            mass: 0.0,
            com_body: Vector3::zeros(),
            inertia_com_body: Matrix3::zeros(),
            meshes: Vec::new(),
            frames: Vec::new(),
        }
    }
}

/// A named frame fixed on a body.
#[derive(Clone, Debug)]
pub(crate) struct BodyFrame {
    /// Name of the frame; the tree prefixes it with the body's name
    /// (`{body}/{name}`) to keep frame names unique.
    pub(crate) name: String,
    /// Pose of the frame in the body frame (`x_body_frame`).
    pub(crate) x_body_frame: Transform,
}

/// A mesh file attached to a body.
#[derive(Clone, Debug)]
pub(crate) struct Mesh {
    /// The file name as written in the XML.
    pub(crate) file: String,
    /// The file found on disk ([`locate_mesh`]), `None` if it was not found.
    pub(crate) resolved: Option<PathBuf>,
    /// \[m per mesh unit\] factor from the mesh file's coordinates to metres
    /// (`0.0254` for an STL in inches, `1` for one in metres).
    pub(crate) scale: f64,
    /// Placement of the mesh's own frame in the body frame (`x_body_mesh`).
    pub(crate) x_body_mesh: Transform,
    /// Red, green, blue, alpha, each in \[0, 1\], if the file gives a colour.
    pub(crate) color: Option<[f64; 4]>,
    /// The element that names the file.
    pub(crate) site: Site,
}

/// A joint between two bodies.
#[derive(Clone, Debug)]
pub(crate) struct Joint {
    /// Unique name among the graph's joints.
    pub(crate) name: String,
    /// The element that defines the joint.
    pub(crate) site: Site,
    /// Index in [`Graph::bodies`] of the base body (the parent side, as written).
    pub(crate) base: usize,
    /// Index in [`Graph::bodies`] of the follower body (the child side, as written).
    pub(crate) follower: usize,
    /// What the joint allows.
    pub(crate) kind: JointKind,
    /// Pose of the joint frame in the world at the export pose (`x_world_joint`);
    /// a revolute axis passes through its origin.
    pub(crate) x_world_joint: Transform,
    /// \[m, world\] origin of the base-side port frame at the export pose: the
    /// first generation's `<base>` frame (which a well-assembled export places at the
    /// follower's, [`Self::x_world_joint`]); the joint frame's origin where the file
    /// gives one frame only (second generation). A cut joint's loop closure puts its
    /// frame A here.
    pub(crate) p_world_base: Vector3<f64>,
    /// Unit axis of the motion, in world coordinates at the export pose (ignored
    /// for welds).
    pub(crate) axis_world: Unit<Vector3<f64>>,
    /// Position limits, \[rad\] for revolute and \[m\] for prismatic joints.
    pub(crate) limits: Option<Limits>,
}

/// What a joint allows.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum JointKind {
    /// Rotation about the axis.
    Revolute,
    /// Translation along the axis.
    Prismatic,
    /// Rotation about the joint point in every direction (a ball joint).
    Spherical,
    /// No motion.
    Weld,
    /// A joint the reader could not map to the kinds above: the tree cuts it with
    /// a [`crate::WarningKind::UnsupportedConstraint`] warning.
    Unsupported {
        /// What it is, as messages name it (`primitive "cylindrical"`).
        what: String,
    },
}

/// Position limits of a joint, relative to the export pose (`q = 0`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Limits {
    /// \[rad\] or \[m\] lower limit.
    pub(crate) lower: f64,
    /// \[rad\] or \[m\] upper limit.
    pub(crate) upper: f64,
}

/// The mesh file `written` in an XML file at `xml_file`: tried relative to the XML
/// file's folder as written, then with `\` read as `/` (Windows exports), then by
/// its file name alone in that folder. `None` if none exists, or if it lies outside
/// the XML's folder and its parent (a hostile export cannot make the importer read
/// other files; see [`crate::model_folder::inside_model`]).
pub(crate) fn locate_mesh(written: &str, xml_file: &Path) -> Option<PathBuf> {
    if written.trim().is_empty() {
        return None;
    }
    let folder = xml_file.parent().unwrap_or(Path::new(""));
    let slashed = written.replace('\\', "/");
    let name_only = slashed.rsplit('/').next().unwrap_or(&slashed).to_string();
    [written.to_string(), slashed, name_only]
        .into_iter()
        .map(|candidate| folder.join(candidate))
        .find(|p| p.is_file() && crate::model_folder::inside_model(p, xml_file, &[]))
}

/// How far from orthonormal a written orientation may be: what the exporter's rounding
/// of its digits explains (silently snapped to the nearest rotation), and beyond which
/// it is refused (snapped, with a warning, in between).
#[derive(Clone, Copy, Debug)]
pub(crate) struct RotationTolerance {
    /// \[1\] largest max |RᵀR − I| the exporter's rounding explains.
    pub(crate) rounding: f64,
    /// \[1\] largest max |RᵀR − I| accepted at all.
    pub(crate) refused: f64,
}

/// A written orientation made a rotation, and the warning its snapping deserves.
#[derive(Clone, Debug)]
pub(crate) struct Snapped {
    /// The nearest rotation.
    pub(crate) rotation: nalgebra::Matrix3<f64>,
    /// Set when the orientation was off orthonormal by more than the rounding.
    pub(crate) warning: Option<Warning>,
}

/// \[1\] max |mᵀm − I| (NaN when `m` holds a NaN).
pub(crate) fn orthonormality_error(m: &nalgebra::Matrix3<f64>) -> f64 {
    let product = m.transpose() * m - nalgebra::Matrix3::identity();
    product.iter().fold(0.0, |worst: f64, v| if v.is_nan() { f64::NAN } else { worst.max(v.abs()) })
}

/// The orientation `m` written at `site` snapped to the nearest rotation, if it is a
/// proper rotation up to `tolerance.refused` (`None` otherwise: a mirror, a shear, NaN),
/// with a located warning when it is off by more than `tolerance.rounding`.
pub(crate) fn snapped_rotation(
    m: &nalgebra::Matrix3<f64>,
    tolerance: RotationTolerance,
    site: &Site,
) -> Option<Snapped> {
    let error = orthonormality_error(m);
    // NaN is refused too.
    if error.is_nan() || error > tolerance.refused || m.determinant() <= 0.0 {
        return None;
    }
    let rotation = nearest_rotation(m)?;
    let warning = (error > tolerance.rounding).then(|| {
        let message = format!(
            "the orientation is off orthonormal by {error:.2e} (max |RᵀR − I|; the exporter's rounding explains {:.0e}); snapped to the nearest rotation, which moves its entries by up to {:.2e}",
            tolerance.rounding,
            (rotation - m).abs().max()
        );
        site.warning(crate::WarningKind::Units, message)
    });
    Some(Snapped { rotation, warning })
}

/// The rotation nearest to `m` (`U Vᵀ` of its singular value decomposition); `None`
/// when that is a mirror or the decomposition fails (NaN).
pub(crate) fn nearest_rotation(m: &nalgebra::Matrix3<f64>) -> Option<nalgebra::Matrix3<f64>> {
    let svd = m.svd(true, true);
    let r = svd.u? * svd.v_t?;
    (r.determinant() > 0.0).then_some(r)
}

/// `x` with its rotation made orthonormal to rounding: poses composed from world
/// poses (`x_world_parent⁻¹ x_world_child`) drift a few 1e-15 from a rotation, and the
/// drift would add up along chains and survive into written files.
pub(crate) fn orthonormalised(x: Transform) -> Transform {
    Transform::new(nearest_rotation(&x.rotation).unwrap_or(x.rotation), x.translation)
}

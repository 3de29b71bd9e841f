//! Mass properties of a closed triangle mesh of uniform density, through parry3d.

use lagrange::SpatialInertia;
use nalgebra::{Matrix3, Vector3};
use parry3d::mass_properties::details::{
    tetrahedron_unit_inertia_tensor_wrt_point, trimesh_signed_volume_and_center_of_mass,
};
use parry3d::math::Vector as ParryVector;
use parry3d::shape::Tetrahedron;

use super::{MeshProblem, TriangleMesh};

/// How much matter fills a mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Amount {
    /// \[kg/m³\] a uniform density.
    Density(f64),
    /// \[kg\] a total mass, spread uniformly.
    Mass(f64),
}

/// Mass properties of a uniform solid, in the axes of the mesh's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassProperties {
    /// \[kg\] mass.
    pub mass: f64,
    /// \[m³\] enclosed volume.
    pub volume: f64,
    /// \[m\] centre of mass, in the mesh's frame.
    pub com: Vector3<f64>,
    /// [kg m²] rotational inertia about the centre of mass, in the mesh's axes.
    pub inertia_com: Matrix3<f64>,
}

impl MassProperties {
    /// The spatial inertia about the origin of the mesh's frame.
    pub fn spatial(&self) -> SpatialInertia {
        SpatialInertia::from_mass_com_inertia(self.mass, self.com, self.inertia_com)
    }

    /// [kg/m³] the density.
    pub fn density(&self) -> f64 {
        self.mass / self.volume
    }
}

impl TriangleMesh {
    /// The mass properties of the solid the mesh encloses, filled uniformly with
    /// `amount`. Move the mesh into the link frame first
    /// ([`TriangleMesh::transformed`] by the shape's origin) to get them in the link frame.
    ///
    /// parry3d computes each tetrahedron in single precision; the vertices are centred
    /// on the bounding box first and the sum is taken in double precision, so the
    /// result is good to about 1e-6 relative wherever the mesh lies.
    ///
    /// Errors: [`MeshProblem::NotClosed`] for a mesh with holes or inconsistently
    /// oriented triangles, [`MeshProblem::ZeroVolume`], [`MeshProblem::BadAmount`].
    pub fn mass_properties(&self, amount: Amount) -> Result<MassProperties, MeshProblem> {
        self.mass_properties_with_gaps(amount, 0.0)
    }

    /// [`TriangleMesh::mass_properties`] of a mesh that may have a few gaps: up to
    /// `open_fraction` of its edges (`3 ×` the triangles) may be open (CAD exports
    /// often leave a few cracks). The result is then approximate, off by about the
    /// volume the gaps leave out.
    pub fn mass_properties_with_gaps(&self, amount: Amount, open_fraction: f64) -> Result<MassProperties, MeshProblem> {
        let (what, value) = match amount {
            Amount::Density(d) => ("density", d),
            Amount::Mass(m) => ("mass", m),
        };
        if !(value.is_finite() && value > 0.0) {
            return Err(MeshProblem::BadAmount { what, value });
        }
        let open_edges = self.open_edges();
        if open_edges as f64 > open_fraction * 3.0 * self.triangles().len() as f64 {
            return Err(MeshProblem::NotClosed { open_edges });
        }
        let volume = self.signed_volume().abs();
        let Some(bounds) = self.bounding_box() else { return Err(MeshProblem::Empty) };
        if volume.is_nan() || !bounds.resolves_volume(volume) {
            return Err(MeshProblem::ZeroVolume);
        }
        let centre = bounds.center();
        let vertices: Vec<ParryVector> = self
            .positions()
            .iter()
            .map(|p| {
                let q = p - centre;
                ParryVector::new(q.x as f32, q.y as f32, q.z as f32)
            })
            .collect();
        let (parry_volume, parry_com) = trimesh_signed_volume_and_center_of_mass(&vertices, self.triangles());
        if parry_volume == 0.0 {
            return Err(MeshProblem::ZeroVolume);
        }
        // The tensor per unit density about the centre of mass: the solid as signed
        // tetrahedra (centre of mass, a, b, c), summed in double precision. (parry3d's
        // `MassProperties::from_trimesh` goes through a single-precision principal
        // frame that can swap axes of nearly equal moments.)
        let mut unit = Matrix3::zeros();
        for t in self.triangles() {
            let [Some(&a), Some(&b), Some(&c)] = t.map(|i| vertices.get(i as usize)) else { continue };
            let tetrahedron_volume = f64::from(Tetrahedron::new(parry_com, a, b, c).signed_volume());
            let columns = tetrahedron_unit_inertia_tensor_wrt_point(parry_com, parry_com, a, b, c).to_cols_array();
            unit += Matrix3::from_iterator(columns.iter().map(|&v| f64::from(v))) * tetrahedron_volume;
        }
        let mass = match amount {
            Amount::Density(d) => d * volume,
            Amount::Mass(m) => m,
        };
        // Outward triangles give a positive volume, inward ones a negative one.
        let inertia_com = unit * (mass / self.signed_volume());
        let offset = Vector3::new(f64::from(parry_com.x), f64::from(parry_com.y), f64::from(parry_com.z));
        let com = centre + offset;
        Ok(MassProperties { mass, volume, com, inertia_com: (inertia_com + inertia_com.transpose()) * 0.5 })
    }
}

//! The textbook Euler–Lagrange path of sections 5.2.2–5.2.3, kept as an independent
//! reference for the recursive algorithms.
//!
//! Every body's centre-of-mass Jacobian is built column by column from the joint axes
//! `z` and origins `o` in world coordinates ((5.17)–(5.19)):
//! `J_v,k = z_k × (p_c − o_k)`, `J_ω,k = z_k` for a rotating joint, `J_v,k = z_k`,
//! `J_ω,k = 0` for a prismatic one. Then D = Σ (m Jᵥᵀ Jᵥ + J_ωᵀ R I Rᵀ J_ω) (5.20),
//! ∂D/∂qᵢ from the derivatives of those columns (∂z_k/∂qᵢ = zᵢ × z_k,
//! ∂o_k/∂qᵢ = zᵢ × (o_k − oᵢ) or zᵢ, ∂p_c/∂qᵢ = Jᵥ,ᵢ), the Christoffel symbols (5.22),
//! C (5.24) and φ = −Σ m Jᵥᵀ g (from (5.21)). It allocates freely: it is a reference.

use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

use crate::algorithms::forward_kinematics;
use crate::data::Data;
use crate::model::Model;
use crate::spatial::skew;

/// The terms of the Euler–Lagrange equations D q̈ + C q̇ + φ = τ at one state.
#[derive(Clone, Debug)]
pub struct LagrangeTerms {
    /// [kg m²…] mass matrix D(q).
    pub mass_matrix: DMatrix<f64>,
    /// `d_mass_matrix[i]` = ∂D/∂qᵢ.
    pub d_mass_matrix: Vec<DMatrix<f64>>,
    /// [N m s] the Coriolis matrix C(q, q̇) of (5.24).
    pub coriolis: DMatrix<f64>,
    /// [N m] gravity torques φ(q).
    pub gravity: DVector<f64>,
}

impl LagrangeTerms {
    /// The chapter's c_ijk of (5.22), 0-based.
    pub fn christoffel(&self, i: usize, j: usize, k: usize) -> f64 {
        0.5 * (self.d_mass_matrix[i][(k, j)] + self.d_mass_matrix[j][(k, i)] - self.d_mass_matrix[k][(i, j)])
    }

    /// [N m] τ = D q̈ + C q̇ + φ.
    pub fn torque(&self, qd: &DVector<f64>, qdd: &DVector<f64>) -> DVector<f64> {
        &self.mass_matrix * qdd + &self.coriolis * qd + &self.gravity
    }
}

/// World-frame geometry of the joints: axis z, origin o, and whether it rotates.
struct Axes {
    z: Vec<Vector3<f64>>,
    o: Vec<Vector3<f64>>,
    rotational: Vec<bool>,
}

/// Computes D, ∂D/∂q, C and φ at (`q`, `qd`) along the textbook path.
///
/// # Panics
/// For a model with a spherical or free-flyer joint: the chapter's derivation is for
/// joints with one coordinate each.
pub fn lagrange_terms(model: &Model, q: &DVector<f64>, qd: &DVector<f64>) -> LagrangeTerms {
    assert!(
        model.is_scalar(),
        "the textbook path needs joints with one degree of freedom; `{}` has others",
        model.name()
    );
    let n = model.nv();
    let mut data = Data::new(model);
    forward_kinematics(model, &mut data, q);
    let axes = Axes {
        z: (1..=n).map(|b| data.x_world_body[b].rotation * model.joint(b).axis.into_inner()).collect(),
        o: (1..=n).map(|b| data.x_world_body[b].translation).collect(),
        rotational: (1..=n).map(|b| model.joint(b).kind.is_rotational()).collect(),
    };
    let mut d = DMatrix::zeros(n, n);
    let mut dd = vec![DMatrix::zeros(n, n); n];
    let mut gravity = DVector::zeros(n);
    for b in 1..=n {
        let inertia = model.inertia(b);
        let x = &data.x_world_body[b];
        let p_c = x.transform_point(&inertia.com());
        let i_world = x.rotation * inertia.inertia_com() * x.rotation.transpose();
        let chain: Vec<usize> = (1..=b).filter(|&k| model.supports(k, b)).map(|k| k - 1).collect();
        let (jv, jw) = com_jacobian(&axes, &chain, &p_c, n);
        d += (jv.transpose() * &jv) * inertia.mass + jw.transpose() * i_world * &jw;
        gravity -= jv.transpose() * model.gravity() * inertia.mass;
        for &i in &chain {
            let (djv, djw) = com_jacobian_derivative(&axes, &chain, &p_c, &jv, i, n);
            let di_world = if axes.rotational[i] {
                skew(&axes.z[i]) * i_world - i_world * skew(&axes.z[i])
            } else {
                Matrix3::zeros()
            };
            let sym_v = djv.transpose() * &jv;
            let sym_w = djw.transpose() * i_world * &jw;
            dd[i] += (&sym_v + sym_v.transpose()) * inertia.mass
                + &sym_w
                + sym_w.transpose()
                + jw.transpose() * di_world * &jw;
        }
    }
    // Rotors on the base (5.2.2): ½ r² I_m q̇² each, a constant diagonal term.
    for k in 0..n {
        d[(k, k)] += model.joint(k + 1).actuator.armature();
    }
    let mut terms = LagrangeTerms { mass_matrix: d, d_mass_matrix: dd, coriolis: DMatrix::zeros(n, n), gravity };
    for k in 0..n {
        for j in 0..n {
            terms.coriolis[(k, j)] = (0..n).map(|i| terms.christoffel(i, j, k) * qd[i]).sum();
        }
    }
    terms
}

/// J_v and J_ω of a point `p` carried by the joints `chain` (0-based).
fn com_jacobian(axes: &Axes, chain: &[usize], p: &Vector3<f64>, n: usize) -> (DMatrix<f64>, DMatrix<f64>) {
    let mut jv = DMatrix::zeros(3, n);
    let mut jw = DMatrix::zeros(3, n);
    for &k in chain {
        if axes.rotational[k] {
            jv.set_column(k, &axes.z[k].cross(&(p - axes.o[k])));
            jw.set_column(k, &axes.z[k]);
        } else {
            jv.set_column(k, &axes.z[k]);
        }
    }
    (jv, jw)
}

/// ∂J_v/∂qᵢ and ∂J_ω/∂qᵢ for the same point.
fn com_jacobian_derivative(
    axes: &Axes,
    chain: &[usize],
    p: &Vector3<f64>,
    jv: &DMatrix<f64>,
    i: usize,
    n: usize,
) -> (DMatrix<f64>, DMatrix<f64>) {
    let mut djv = DMatrix::zeros(3, n);
    let mut djw = DMatrix::zeros(3, n);
    let dp: Vector3<f64> = jv.fixed_view::<3, 1>(0, i).into_owned();
    for &k in chain {
        // Joint i moves joint k's axis and origin only when i is a strict ancestor of k.
        let (dz, d_o) = if i < k {
            let dz = if axes.rotational[i] { axes.z[i].cross(&axes.z[k]) } else { Vector3::zeros() };
            let d_o = if axes.rotational[i] { axes.z[i].cross(&(axes.o[k] - axes.o[i])) } else { axes.z[i] };
            (dz, d_o)
        } else {
            (Vector3::zeros(), Vector3::zeros())
        };
        if axes.rotational[k] {
            djv.set_column(k, &(dz.cross(&(p - axes.o[k])) + axes.z[k].cross(&(dp - d_o))));
            djw.set_column(k, &dz);
        } else {
            djv.set_column(k, &dz);
        }
    }
    (djv, djw)
}

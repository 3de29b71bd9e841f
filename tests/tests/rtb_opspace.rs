//! The built-in `puma560`'s operational-space dynamics against the Robotics Toolbox for
//! Python 1.5.0 (`tests/data/reference/rtb_puma560_opspace.json`,
//! `tools/generate_rtb_opspace.py`): with the geometric Jacobian of frame `link6`
//! (`jacob0`: linear rows first, base axes), `inertia_x` = D_X, `coriolis_x` = C_X
//! (J⁻ᵀ C J⁻¹ − D_X J̇ J⁻¹, the chapter's (5.46) as erratum 4 corrects it) and
//! `gravload_x` = φ_X, each to 1e-9 relative to its largest entry (at least 1).

use lagrange::robots::builtin;
use lagrange::*;
use nalgebra::{DMatrix, DVector};
use serde::Deserialize;

const TOL: f64 = 1e-9;

#[derive(Deserialize)]
struct Reference {
    states: Vec<State>,
}

#[derive(Deserialize)]
struct State {
    q: Vec<f64>,
    qd: Vec<f64>,
    jacob0: Vec<Vec<f64>>,
    inertia_x: Vec<Vec<f64>>,
    coriolis_x: Vec<Vec<f64>>,
    gravload_x: Vec<f64>,
}

fn matrix(rows: &[Vec<f64>]) -> DMatrix<f64> {
    DMatrix::from_fn(rows.len(), rows[0].len(), |i, j| rows[i][j])
}

fn assert_close(what: &str, got: &DMatrix<f64>, want: &DMatrix<f64>) {
    let error = (got - want).amax() / want.amax().max(1.0);
    assert!(error <= TOL, "{what}: relative error {error:e}\n got {got}\nwant {want}");
}

#[test]
fn the_puma_560_operational_space_matches_the_toolbox() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("data/reference/rtb_puma560_opspace.json");
    let reference: Reference = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    assert_eq!(reference.states.len(), 6);
    let model = builtin("puma560").unwrap().model;
    let task = Task::full(model.frame_id("link6").unwrap());
    let mut data = Data::new(&model);
    for state in &reference.states {
        let (q, qd) = (DVector::from_vec(state.q.clone()), DVector::from_vec(state.qd.clone()));
        let os = operational_space(&model, &mut data, &q, &qd, &task).unwrap();
        assert_close("jacob0", &os.jacobian().clone_owned(), &matrix(&state.jacob0));
        assert_close("inertia_x", &os.d_x().unwrap().clone_owned(), &matrix(&state.inertia_x));
        assert_close("coriolis_x", &os.c_x().unwrap().clone_owned(), &matrix(&state.coriolis_x));
        let phi_x = DMatrix::from_iterator(6, 1, os.phi_x().unwrap().iter().copied());
        assert_close("gravload_x", &phi_x, &DMatrix::from_column_slice(6, 1, &state.gravload_x));
    }
}

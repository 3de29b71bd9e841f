//! One call of each hot algorithm on the UR5 (6 joints), the Panda (9 joints, the
//! fingers included) and the Baxter tree (19 joints):
//! `cargo bench -p lagrange_tests --bench dynamics`.

use std::path::PathBuf;

use criterion::{Criterion, criterion_group, criterion_main};
use lagrange::*;
use lagrange_cad::urdf::{self, UrdfOptions};
use nalgebra::DVector;

fn load(file: &str) -> Model {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("data/reference").join(file);
    urdf::load(&path, &UrdfOptions::default()).expect("reference URDF").model
}

fn state(n: usize, seed: f64) -> DVector<f64> {
    DVector::from_fn(n, |i, _| ((i as f64 + 1.0) * seed).sin())
}

fn bench_model(c: &mut Criterion, name: &str, model: &Model) {
    let n = model.nv();
    let (q, qd, qdd) = (state(n, 0.7), state(n, 1.3), state(n, 2.1));
    let mut data = Data::new(model);
    let mut group = c.benchmark_group(name);
    group.bench_function("rnea", |b| b.iter(|| rnea(model, &mut data, &q, &qd, &qdd)[0]));
    group.bench_function("crba", |b| b.iter(|| crba(model, &mut data, &q)[(0, 0)]));
    group.bench_function("aba", |b| b.iter(|| aba(model, &mut data, &q, &qd, &qdd)[0]));
    group.bench_function("bias", |b| b.iter(|| bias(model, &mut data, &q, &qd)[0]));
    group.bench_function("forward_kinematics", |b| b.iter(|| forward_kinematics(model, &mut data, &q)));
    group.bench_function("coriolis_matrix", |b| b.iter(|| coriolis_matrix(model, &mut data, &q, &qd)[(0, 0)]));
    group.finish();
}

fn dynamics(c: &mut Criterion) {
    bench_model(c, "ur5", &load("ur5_robot.urdf"));
    bench_model(c, "panda", &load("panda.urdf"));
    bench_model(c, "baxter", &load("baxter.urdf"));
}

criterion_group!(benches, dynamics);
criterion_main!(benches);

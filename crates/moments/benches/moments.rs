//! Benchmarks: the offline reduction of a robot mesh and the online combination (11)-(13).
#![allow(missing_docs)] // criterion_group! generates an undocumented function

use criterion::{criterion_group, criterion_main, Criterion};
use faultline_moments::{
    load_mesh, Density, Moments, Polynomial, Quadrature, Solid, Source, WeightedMoments,
};
use nalgebra::{Isometry3, Vector3};

fn benches(c: &mut Criterion) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(
        "../../fixtures/robots/panda/example-robot-data/robots/panda_description/meshes/collision/link1.stl",
    );
    let Ok(mesh) = load_mesh(&path, &Vector3::repeat(1.0)) else { return };
    c.bench_function("load + weld link1.stl", |b| b.iter(|| load_mesh(&path, &Vector3::repeat(1.0))));
    let Ok(solid) = Solid::new(&mesh) else { return };
    c.bench_function("solid moments (constant ρ), link1.stl", |b| b.iter(|| solid.moments(1.0)));
    let p = Polynomial::affine(1.0, Vector3::new(0.0, 0.0, 3.0));
    c.bench_function("solid moments (affine ρ′, exact), link1.stl", |b| {
        b.iter(|| solid.moments_with(&p, Quadrature::for_density(&p)))
    });
    let terms: Vec<&dyn Density> = vec![&p, &p, &p];
    let Ok(w) = WeightedMoments::reduce(&solid, &terms, None) else { return };
    c.bench_function("online at(ρ″) with 3 terms", |b| b.iter(|| w.at(&[1.0, 0.5, 0.25])));
    let m: Moments = solid.moments(1.0);
    let pose = Isometry3::new(Vector3::new(0.1, 0.2, 0.3), Vector3::new(0.3, 0.2, 0.1));
    c.bench_function("Moments::transformed", |b| b.iter(|| m.transformed(&pose)));
}

criterion_group!(group, benches);
criterion_main!(group);

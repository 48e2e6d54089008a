//! Roads from files and their roughness. Targets (issue 11): reading a
//! 10 m x 3.4 m, 1 cm grid binary OpenCRG file (1001 x 341 f32, 1.4 MB)
//! <= 20 ms; the IRI of a 1 km profile at 1 cm <= 10 ms.

use criterion::{criterion_group, criterion_main, Criterion};
use ridesim::analysis::roughness::{fit_iso8608, iri};
use ridesim::config::crg::{read_crg, write_crg, CrgFormat};
use ridesim::road::surface::{RoadSurface, UAxis};
use ridesim::road::RoadSpec;
use std::hint::black_box;

/// The 10 m x 3.4 m grid at 1 cm: a few mm of cobble-like waviness.
fn grid_surface() -> RoadSurface {
    let (nu, nv) = (1001, 341);
    let v: Vec<f64> = (0..nv).map(|j| -1.7 + 0.01 * j as f64).collect();
    let z = (0..nu)
        .flat_map(|i| {
            let u = 0.01 * i as f64;
            v.iter()
                .map(move |&vj| 0.003 * (9.0 * u).sin() * (7.0 * vj).cos())
        })
        .collect();
    let u = UAxis::Uniform {
        start_m: 0.0,
        increment_m: 0.01,
        count: nu,
    };
    RoadSurface::new(u, v, z).unwrap()
}

fn bench(c: &mut Criterion) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("grid.crg");
    write_crg(&path, &grid_surface(), CrgFormat::Krbi, "bench grid").unwrap();
    let bytes = std::fs::metadata(&path).unwrap().len();
    assert!(bytes > 1_300_000, "{bytes} bytes");
    c.bench_function("read_crg_krbi_10m_x_3.4m_1cm_grid", |b| {
        b.iter(|| black_box(read_crg(&path).unwrap()))
    });

    let mut road = RoadSpec::iso_class("C").generator(20.0, 0.01, 1).unwrap();
    let profile: Vec<f64> = (0..100_001).map(|_| road.next_sample()).collect();
    c.bench_function("iri_1km_profile_1cm", |b| {
        b.iter(|| black_box(iri(&profile, 0.01).unwrap()))
    });
    c.bench_function("iso8608_fit_1km_profile_1cm", |b| {
        b.iter(|| black_box(fit_iso8608(&profile, 0.01).unwrap()))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);

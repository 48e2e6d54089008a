//! Speed targets of the kinematics issue: one solved point with all
//! outputs <= 1 us, a 61-point bump sweep <= 50 us, one core.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use ridesim::config::design::load_design;
use ridesim::kinematics::{Linkage, SweepRange};
use ridesim::report::kinematics::{bump_table, solve_bump, static_values};

fn benches(c: &mut Criterion) {
    let design = load_design("scenarios/designs/paper-original.toml").expect("paper design");
    let linkage = Linkage::new(&design).expect("linkage");
    let from = linkage.solve(10.0, 0.0).expect("solve");
    c.bench_function("one point, all outputs (travel 10 -> 11 mm)", |b| {
        b.iter(|| {
            let s = linkage
                .step(black_box(&from), black_box(11.0), 0.0)
                .unwrap();
            black_box(linkage.bump_point(&s))
        })
    });
    let bump = SweepRange::paper_bump();
    c.bench_function("bump sweep -30..30 step 1 (61 points)", |b| {
        b.iter(|| black_box(linkage.bump_sweep(black_box(&bump)).unwrap()))
    });
    // The work of the Python API's `kinematics(design)` without Python:
    // the linkage, the 61-point sweep, bump.csv's table and the static
    // values (python/bench/bench.py compares the call with this).
    c.bench_function("kinematics as the Python API computes it", |b| {
        b.iter(|| {
            let (_, sweep) = solve_bump(black_box(&design), "bench", &bump).unwrap();
            black_box(bump_table(&sweep));
            black_box(static_values(&sweep))
        })
    });
    let steer = SweepRange::default_steer();
    c.bench_function("design evaluation: prepare + bump 61 + steer 25", |b| {
        b.iter(|| {
            let l = Linkage::new(black_box(&design)).unwrap();
            black_box(l.bump_sweep(&bump).unwrap());
            black_box(l.steer_sweep(&steer).unwrap())
        })
    });
}

criterion_group!(kinematics, benches);
criterion_main!(kinematics);

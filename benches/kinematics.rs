//! Speed targets of the kinematics issues: one solved point with all
//! outputs <= 1 us (a double wishbone's and a MacPherson strut's), a
//! 61-point bump sweep <= 50 us, one core; the whole suspension summary
//! of one design (CONVENTIONS §11: gradients, fits, roll, anti, steering
//! with the lock) <= 200 us.

// CHECK-VALUES' inputs, the tests' own (tests/summary.rs): the bench is a
// crate of its own, so it takes the file by its path, not as a dependency.
#[path = "../tests/common/check_values.rs"]
mod check_values;

use check_values::{check_inputs, PAPER, STRUT};
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use ridesim::config::design::load_design;
use ridesim::kinematics::{Linkage, SweepRange};
use ridesim::report::kinematics_tables::{kinematics_tables, summary_tables};

fn benches(c: &mut Criterion) {
    let design = load_design(PAPER).expect("paper design");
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
    // the linkage from the design, the 61-point sweep, its anti columns
    // and static values, as tables of numbers (python/bench/bench.py
    // compares the call with this; the summary and roll sweep are
    // computed on their own, when asked for).
    c.bench_function("kinematics as the Python API computes it", |b| {
        b.iter(|| black_box(kinematics_tables(black_box(&design), "bench", &bump, None).unwrap()))
    });
    // Its `.summary` / `.roll` on first use: summary.csv and roll.csv.
    c.bench_function(
        "kinematics summary tables as the Python API computes them",
        |b| b.iter(|| black_box(summary_tables(black_box(&design), "bench").unwrap())),
    );
    let steer = SweepRange::default_steer();
    c.bench_function("design evaluation: prepare + bump 61 + steer 25", |b| {
        b.iter(|| {
            let l = Linkage::new(black_box(&design)).unwrap();
            black_box(l.bump_sweep(&bump).unwrap());
            black_box(l.steer_sweep(&steer).unwrap())
        })
    });
    // CHECK-VALUES' summary inputs: every metric computed.
    let inputs = check_inputs();
    c.bench_function("summary: the whole suspension summary of one design", |b| {
        b.iter(|| black_box(linkage.summary(black_box(&inputs)).unwrap()))
    });
    let strut = load_design(STRUT).expect("strut design");
    let strut = Linkage::new(&strut).expect("strut linkage");
    let from = strut.solve(10.0, 0.0).expect("solve");
    c.bench_function("strut: one point, all outputs (travel 10 -> 11 mm)", |b| {
        b.iter(|| {
            let s = strut.step(black_box(&from), black_box(11.0), 0.0).unwrap();
            black_box(strut.bump_point(&s))
        })
    });
    c.bench_function("strut: bump sweep -30..30 step 1 (61 points)", |b| {
        b.iter(|| black_box(strut.bump_sweep(black_box(&bump)).unwrap()))
    });
    c.bench_function("strut summary: the whole suspension summary", |b| {
        b.iter(|| black_box(strut.summary(black_box(&inputs)).unwrap()))
    });
}

criterion_group!(kinematics, benches);
criterion_main!(kinematics);

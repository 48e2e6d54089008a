//! Road generation, axle delay line and Welch FRF speed.
//! Target (issue 3): Welch FRF of 120 s at 1 kHz, 20 s segments, 2 outputs, well under 50 ms.

use criterion::{criterion_group, criterion_main, Criterion};
use ridesim::analysis::{WelchFrf, WkFilter};
use ridesim::road::{AxleInputs, Iso8608Road, ProfileGenerator, RoadSpec};
use std::hint::black_box;

fn signals(n: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut road = Iso8608Road::new(256e-6, 0.0111, 1).unwrap();
    let x: Vec<f64> = (0..n).map(|_| road.next_sample()).collect();
    let mut y1 = 0.0;
    let a: Vec<f64> = x
        .iter()
        .map(|v| {
            y1 = 0.9 * y1 + 0.1 * v;
            y1
        })
        .collect();
    let b: Vec<f64> = x.iter().map(|v| v * 2.0).collect();
    (x, a, b)
}

fn bench(c: &mut Criterion) {
    let (x, a, b) = signals(120_000);
    c.bench_function("welch_frf_120s_1khz_seg20s_2outputs", |bch| {
        bch.iter(|| {
            let mut frf = WelchFrf::new(1000.0, 20_000, 2).unwrap();
            for i in 0..x.len() {
                frf.push(x[i], &[a[i], b[i]]);
            }
            black_box(frf.finish().unwrap())
        })
    });
    c.bench_function("iso8608_road_1e5_samples", |bch| {
        bch.iter(|| {
            let mut road = Iso8608Road::new(256e-6, 0.01, 1).unwrap();
            let mut s = 0.0;
            for _ in 0..100_000 {
                s += road.next_sample();
            }
            black_box(s)
        })
    });
    c.bench_function("axle_inputs_1e5_steps_40kmh_1ms", |bch| {
        bch.iter(|| {
            let g = RoadSpec::iso_class("C").generator(11.11, 0.01, 1).unwrap();
            let mut line = AxleInputs::new(g, 2.5).unwrap();
            let mut s = 0.0;
            for k in 0..100_000 {
                let (f, r) = line.at(11.11 * (k as f64 * 1e-3));
                s += f - r;
            }
            black_box(s)
        })
    });
    c.bench_function("wk_filter_1e5_samples", |bch| {
        bch.iter(|| {
            let mut f = WkFilter::new(1000.0).unwrap();
            let mut s = 0.0;
            for v in &x[..100_000] {
                s += f.process(*v);
            }
            black_box(s)
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);

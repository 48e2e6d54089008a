//! A fixed-bin histogram of a long signal in O(bins) memory: the
//! distributions of a run's alignment change (alignment_distribution.png)
//! without keeping the samples.

/// Counts of samples in `bins` equal bins over [lo, hi]; samples outside
/// are counted below or above.
#[derive(Debug, Clone, PartialEq)]
pub struct Histogram {
    pub lo: f64,
    pub hi: f64,
    pub counts: Vec<u64>,
    pub below: u64,
    pub above: u64,
}

impl Histogram {
    /// `bins` (>= 1) bins over [lo, hi] (a zero-width range is widened by
    /// 1e-9 either side).
    pub fn new(lo: f64, hi: f64, bins: usize) -> Histogram {
        let (lo, hi) = if hi > lo {
            (lo, hi)
        } else {
            (lo - 1e-9, lo + 1e-9)
        };
        Histogram {
            lo,
            hi,
            counts: vec![0; bins.max(1)],
            below: 0,
            above: 0,
        }
    }

    #[inline]
    pub fn push(&mut self, x: f64) {
        if x < self.lo {
            self.below += 1;
        } else if x > self.hi {
            self.above += 1;
        } else {
            let n = self.counts.len();
            let i = ((x - self.lo) / (self.hi - self.lo) * n as f64) as usize;
            self.counts[i.min(n - 1)] += 1;
        }
    }

    /// Samples counted, in and out of range.
    pub fn total(&self) -> u64 {
        self.counts.iter().sum::<u64>() + self.below + self.above
    }

    /// Bin width.
    pub fn width(&self) -> f64 {
        (self.hi - self.lo) / self.counts.len() as f64
    }

    /// The value below which the fraction `p` of the in-range samples lies
    /// (bin resolution).
    pub fn quantile(&self, p: f64) -> f64 {
        let inside: u64 = self.counts.iter().sum();
        let target = (p.clamp(0.0, 1.0) * inside as f64).ceil() as u64;
        let mut acc = 0;
        for (i, c) in self.counts.iter().enumerate() {
            acc += c;
            if acc >= target.max(1) {
                return self.lo + (i as f64 + 0.5) * self.width();
            }
        }
        self.hi
    }

    /// The in-range distribution re-binned to `bins` bins over [lo, hi]
    /// as (bin centre, probability density: count / (total width)).
    pub fn density(&self, lo: f64, hi: f64, bins: usize) -> Vec<(f64, f64)> {
        let total = self.total().max(1) as f64;
        let bins = bins.max(1);
        let w = (hi - lo) / bins as f64;
        let mut out = vec![0.0; bins];
        for (i, c) in self.counts.iter().enumerate() {
            let centre = self.lo + (i as f64 + 0.5) * self.width();
            if centre < lo || centre > hi || w <= 0.0 {
                continue;
            }
            let j = (((centre - lo) / w) as usize).min(bins - 1);
            out[j] += *c as f64;
        }
        out.iter()
            .enumerate()
            .map(|(j, c)| {
                (
                    lo + (j as f64 + 0.5) * w,
                    c / (total * w.max(f64::MIN_POSITIVE)),
                )
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A uniform ramp over [0, 1) puts equal counts in every bin; its
    /// density is 1 and its median 0.5 (to a bin).
    #[test]
    fn uniform_samples_fill_the_bins_evenly() {
        let mut h = Histogram::new(0.0, 1.0, 100);
        for i in 0..100_000 {
            h.push(i as f64 / 100_000.0);
        }
        h.push(-1.0);
        h.push(2.0);
        // (a bin edge may round either way: 1000 +- 1 per bin)
        assert!(
            h.counts.iter().all(|c| (999..=1001).contains(c)),
            "{:?}",
            h.counts
        );
        assert_eq!((h.below, h.above, h.total()), (1, 1, 100_002));
        assert!((h.quantile(0.5) - 0.495).abs() < 0.011);
        for (_, d) in h.density(0.0, 1.0, 10) {
            assert!((d - 1.0).abs() < 1e-4, "{d}");
        }
    }
}

//! Binary encoding of design variables (the paper's section 3.2).
//!
//! Each variable owns a segment of `bits` bits of the chromosome, most
//! significant bit first; the segment's unsigned integer value `d` decodes by
//! the paper's eq. (5):
//!
//! `x = x_min + d / (2^bits - 1) * (x_max - x_min)`,
//!
//! so `d = 0` gives `x_min`, all ones give `x_max`, and the resolution is
//! `(x_max - x_min) / (2^bits - 1)`.

use super::OptimizeError;
use crate::field::FieldError;

/// Largest number of bits per variable (the segment value must fit a `u32`).
pub const MAX_BITS: u32 = 32;

/// A variable's bit count: 1..=[`MAX_BITS`]. The error's key is `bits`.
pub fn check_bits(bits: u32) -> Result<u32, FieldError> {
    if (1..=MAX_BITS).contains(&bits) {
        Ok(bits)
    } else {
        Err(FieldError::new(
            "bits",
            bits.to_string(),
            format!("an integer in 1..={MAX_BITS}"),
        ))
    }
}

/// One design variable: a name, closed bounds and a bit count.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    pub name: String,
    pub min: f64,
    pub max: f64,
    pub bits: u32,
}

impl Variable {
    /// A variable on `[min, max]` with `bits` bits; errors when the bounds are
    /// not finite, `min >= max`, or `bits` is outside `1..=32`.
    pub fn new(
        name: impl Into<String>,
        min: f64,
        max: f64,
        bits: u32,
    ) -> Result<Self, OptimizeError> {
        let name = name.into();
        if !(min.is_finite() && max.is_finite()) || min >= max {
            return Err(FieldError::new(
                format!("{name}: min/max"),
                format!("min = {min}, max = {max}"),
                "finite bounds with min < max",
            )
            .into());
        }
        check_bits(bits).map_err(|e| FieldError {
            key: format!("{name}: {}", e.key),
            ..e
        })?;
        Ok(Variable {
            name,
            min,
            max,
            bits,
        })
    }

    /// `2^bits - 1`, the largest segment value.
    pub fn levels(&self) -> u64 {
        (1u64 << self.bits) - 1
    }

    /// The spacing of representable values, `(max - min) / (2^bits - 1)`.
    pub fn resolution(&self) -> f64 {
        (self.max - self.min) / self.levels() as f64
    }

    /// Eq. (5): the value of segment integer `d` (clamped to `2^bits - 1`).
    pub fn decode(&self, d: u64) -> f64 {
        let d = d.min(self.levels());
        if d == self.levels() {
            // Exact upper bound, free of rounding.
            return self.max;
        }
        self.min + d as f64 / self.levels() as f64 * (self.max - self.min)
    }

    /// The segment integer whose decoded value is nearest to `x` (clamped to the bounds).
    pub fn encode_nearest(&self, x: f64) -> u64 {
        let t = ((x - self.min) / (self.max - self.min)).clamp(0.0, 1.0);
        (t * self.levels() as f64).round() as u64
    }
}

/// A chromosome: the concatenated bit segments of all variables.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Chromosome {
    pub bits: Vec<bool>,
}

impl Chromosome {
    /// The chromosome as a string of `0`/`1`.
    pub fn to_bit_string(&self) -> String {
        self.bits
            .iter()
            .map(|&b| if b { '1' } else { '0' })
            .collect()
    }
}

/// The layout of all variables on one chromosome.
#[derive(Debug, Clone, PartialEq)]
pub struct Encoding {
    variables: Vec<Variable>,
    offsets: Vec<usize>,
    total_bits: usize,
}

impl Encoding {
    /// An encoding of `variables` in order; at least one variable.
    pub fn new(variables: Vec<Variable>) -> Result<Self, OptimizeError> {
        if variables.is_empty() {
            return Err(
                FieldError::new("variables", "none", "at least one design variable").into(),
            );
        }
        let mut offsets = Vec::with_capacity(variables.len());
        let mut total_bits = 0usize;
        for v in &variables {
            offsets.push(total_bits);
            total_bits += v.bits as usize;
        }
        Ok(Encoding {
            variables,
            offsets,
            total_bits,
        })
    }

    pub fn variables(&self) -> &[Variable] {
        &self.variables
    }

    /// The chromosome length in bits.
    pub fn total_bits(&self) -> usize {
        self.total_bits
    }

    /// The segment integers `d_i` of every variable (most significant bit first).
    pub fn integers(&self, c: &Chromosome) -> Vec<u64> {
        self.variables
            .iter()
            .zip(&self.offsets)
            .map(|(v, &o)| {
                c.bits[o..o + v.bits as usize]
                    .iter()
                    .fold(0u64, |acc, &b| (acc << 1) | b as u64)
            })
            .collect()
    }

    /// The variable values of a chromosome, by eq. (5).
    pub fn decode(&self, c: &Chromosome) -> Vec<f64> {
        self.integers(c)
            .into_iter()
            .zip(&self.variables)
            .map(|(d, v)| v.decode(d))
            .collect()
    }

    /// The chromosome of segment integers `d` (each clamped to its variable's range).
    pub fn from_integers(&self, d: &[u64]) -> Chromosome {
        let mut bits = Vec::with_capacity(self.total_bits);
        for (v, &di) in self.variables.iter().zip(d) {
            let di = di.min(v.levels());
            for k in (0..v.bits).rev() {
                bits.push((di >> k) & 1 == 1);
            }
        }
        Chromosome { bits }
    }

    /// The chromosome nearest to the values `x` (each rounded to its grid).
    pub fn encode_nearest(&self, x: &[f64]) -> Chromosome {
        let d: Vec<u64> = self
            .variables
            .iter()
            .zip(x)
            .map(|(v, &xi)| v.encode_nearest(xi))
            .collect();
        self.from_integers(&d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_example_decodes_by_eq5() {
        // The paper's S1 = 00100100 is d = 36; over [-10, 10] eq. (5) gives
        // -10 + 36/255 * 20 = -7.176470588...
        let v = Variable::new("y_A", -10.0, 10.0, 8).unwrap();
        let e = Encoding::new(vec![v]).unwrap();
        let bits = "00100100".chars().map(|c| c == '1').collect();
        let c = Chromosome { bits };
        assert_eq!(e.integers(&c), vec![36]);
        let x = e.decode(&c)[0];
        assert!((x - (-10.0 + 36.0 / 255.0 * 20.0)).abs() < 1e-12, "{x}");
    }

    #[test]
    fn ends_of_the_segment_are_the_bounds() {
        for bits in [1, 8, 17, 32] {
            let v = Variable::new("v", 2.5, 7.0, bits).unwrap();
            assert_eq!(v.decode(0), 2.5);
            assert_eq!(v.decode(v.levels()), 7.0);
            assert!((v.resolution() - 4.5 / ((1u64 << bits) - 1) as f64).abs() < 1e-15);
        }
    }

    #[test]
    fn integers_round_trip_through_the_bits() {
        let e = Encoding::new(vec![
            Variable::new("a", 0.0, 1.0, 3).unwrap(),
            Variable::new("b", -1.0, 1.0, 32).unwrap(),
            Variable::new("c", 0.0, 1.0, 1).unwrap(),
        ])
        .unwrap();
        assert_eq!(e.total_bits(), 36);
        let d = [5u64, 0xDEAD_BEEF, 1];
        let c = e.from_integers(&d);
        assert_eq!(c.to_bit_string()[..3], *"101");
        assert_eq!(e.integers(&c), d.to_vec());
    }

    #[test]
    fn encode_nearest_lands_within_half_a_step() {
        let v = Variable::new("v", -10.0, 10.0, 8).unwrap();
        for x in [-10.0, -3.3, 0.0, 4.99, 10.0] {
            let back = v.decode(v.encode_nearest(x));
            assert!(
                (back - x).abs() <= 0.5 * v.resolution() + 1e-12,
                "{x} -> {back}"
            );
        }
    }

    #[test]
    fn bad_variables_are_rejected() {
        assert!(Variable::new("v", 1.0, 1.0, 8).is_err());
        assert!(Variable::new("v", 2.0, 1.0, 8).is_err());
        assert!(Variable::new("v", f64::NAN, 1.0, 8).is_err());
        assert!(Variable::new("v", 0.0, 1.0, 0).is_err());
        assert!(Variable::new("v", 0.0, 1.0, 33).is_err());
        assert!(Encoding::new(vec![]).is_err());
    }
}

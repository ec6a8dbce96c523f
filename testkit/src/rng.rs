//! The one deterministic random-number generator.

use core::f64::consts::PI;
use robodyn::nalgebra::{Quaternion, Rotation3, SVector, Unit, UnitQuaternion, Vector3};

/// xorshift64 (Marsaglia's 13, 7, 17): small, fast, no dependency, and the
/// same sequence on every run and machine.
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    /// A generator seeded with `seed`. The seed is scrambled first (the
    /// SplitMix64 finaliser), so small and similar seeds give unrelated
    /// sequences, and xorshift's one fixed point, a zero state, is never
    /// reached.
    pub fn new(seed: u64) -> Self {
        let mut z = seed.wrapping_add(0x9e37_79b9_7f4a_7c15);
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        Rng(if z == 0 { 0x2545_f491_4f6c_dd1d } else { z })
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    /// Uniform in `[0, 1)`, from the top 53 bits.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// Uniform in `0..n`; 0 when `n` is 0.
    pub fn below(&mut self, n: usize) -> usize {
        ((self.unit() * n as f64) as usize).min(n.saturating_sub(1))
    }

    /// One of `items`, each as likely. Panics on an empty slice.
    pub fn pick<'a, T>(&mut self, items: &'a [T]) -> &'a T {
        assert!(!items.is_empty(), "Rng::pick from no items");
        &items[self.below(items.len())]
    }

    /// Each entry uniform in `[-scale, scale)`.
    pub fn vector<const N: usize>(&mut self, scale: f64) -> SVector<f64, N> {
        SVector::from_fn(|_, _| self.uniform(-scale, scale))
    }

    /// Joint angles, each uniform in `[-pi, pi)`.
    pub fn angles<const N: usize>(&mut self) -> SVector<f64, N> {
        self.vector(PI)
    }

    /// A random direction (rejection-sampled from a shell of the unit ball,
    /// so uniform on the sphere).
    pub fn unit_vector(&mut self) -> Unit<Vector3<f64>> {
        loop {
            let v = self.vector::<3>(1.0);
            if v.norm() > 0.1 && v.norm() < 1.0 {
                return Unit::new_normalize(v);
            }
        }
    }

    /// A random rotation (a normalised random quaternion).
    pub fn rotation(&mut self) -> Rotation3<f64> {
        let q = Quaternion::new(
            self.uniform(-1.0, 1.0),
            self.uniform(-1.0, 1.0),
            self.uniform(-1.0, 1.0),
            self.uniform(-1.0, 1.0),
        );
        UnitQuaternion::from_quaternion(q).to_rotation_matrix()
    }
}

#[cfg(test)]
mod tests {
    use super::Rng;

    #[test]
    fn same_seed_same_sequence_other_seed_other_sequence() {
        let draw = |seed| {
            let mut rng = Rng::new(seed);
            [rng.next_u64(), rng.next_u64(), rng.next_u64()]
        };
        assert_eq!(draw(7), draw(7));
        assert_ne!(draw(7), draw(8));
        assert_ne!(draw(0)[0], 0);
    }

    #[test]
    fn draws_stay_in_their_ranges_and_cover_them() {
        let mut rng = Rng::new(1);
        let (mut lowest, mut highest) = (f64::INFINITY, f64::NEG_INFINITY);
        let mut seen = [0usize; 5];
        for _ in 0..10_000 {
            let x = rng.uniform(-2.0, 3.0);
            assert!((-2.0..3.0).contains(&x), "{x}");
            lowest = lowest.min(x);
            highest = highest.max(x);
            seen[*rng.pick(&[0, 1, 2, 3, 4])] += 1;
        }
        assert!(lowest < -1.99 && highest > 2.99, "[{lowest}, {highest}]");
        assert!(seen.iter().all(|&n| n > 1_800), "{seen:?}");
        assert_eq!(rng.below(0), 0);
        let r = rng.rotation();
        assert!((r.matrix().determinant() - 1.0).abs() < 1e-12);
        assert!((rng.unit_vector().norm() - 1.0).abs() < 1e-12);
    }
}

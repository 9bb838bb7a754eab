//! The seeded random generator of manikin: SplitMix64 (Steele, Lea and Flood, 2014).
//!
//! Everything synthetic in the workspace — the built-in body, its sample bodies, the motion library, the
//! garments of the texture data set, benchmark inputs — draws from [`SplitMix64`], so a seed means the same
//! numbers in every crate, on every machine and in every build. It is small, fast, passes BigCrush, and has no
//! state beyond one `u64`: not for cryptography.
//!
//! ```
//! use manikin_rng::SplitMix64;
//! let mut a = SplitMix64::new(7);
//! let mut b = SplitMix64::new(7);
//! assert_eq!(a.next_u64(), b.next_u64());
//! let x = a.uniform(-1.0, 1.0);
//! assert!((-1.0..1.0).contains(&x));
//! let mut order: Vec<u32> = (0..10).collect();
//! a.shuffle(&mut order);
//! order.sort();
//! assert_eq!(order, (0..10).collect::<Vec<_>>());
//! ```
//!
//! [`Lcg64`] is the one other generator: the data order of the back-texture GAN's training recipe was drawn
//! from it when the shipped weights were trained, and it stays so that recipe keeps reproducing them.

#![warn(missing_docs)]
#![forbid(unsafe_code)]

/// SplitMix64: a 64-bit counter passed through a bijective mixer.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// The generator seeded with `seed` (any value, zero included).
    pub const fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `[0, 1)` with 53 random bits.
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in `[0, 1)` with 24 random bits (every value exact in `f32`).
    pub fn next_f32(&mut self) -> f32 {
        (self.next_u64() >> 40) as f32 / (1u64 << 24) as f32
    }

    /// Uniform in `[lo, hi)`.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }

    /// Standard normal (Box–Muller, one value per two uniforms).
    pub fn normal(&mut self) -> f64 {
        let (a, b) = (self.next_f64().max(1e-300), self.next_f64());
        (-2.0 * a.ln()).sqrt() * (std::f64::consts::TAU * b).cos()
    }

    /// Uniform in `0..n` (`n > 0`; Lemire's multiply-shift, bias below 2⁻³² for `n < 2³²`).
    pub fn below(&mut self, n: usize) -> usize {
        ((u128::from(self.next_u64()) * n as u128) >> 64) as usize
    }

    /// Shuffles `items` in place (Fisher–Yates).
    pub fn shuffle<T>(&mut self, items: &mut [T]) {
        for i in (1..items.len()).rev() {
            items.swap(i, self.below(i + 1));
        }
    }
}

/// Knuth's MMIX linear congruential generator, for [`Lcg64::shuffle`] only.
///
/// Its low bits are weak; only the high 31 bits are used. Kept because the shipped back-texture weights were
/// trained on the data order it gives: new code draws from [`SplitMix64`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Lcg64(u64);

impl Lcg64 {
    /// The generator seeded with `seed`.
    pub const fn new(seed: u64) -> Self {
        Self(seed)
    }

    /// Shuffles `items` in place (Fisher–Yates, index from the state's bits 33..64 modulo the range).
    pub fn shuffle<T>(&mut self, items: &mut [T]) {
        for j in (1..items.len()).rev() {
            self.0 = self
                .0
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            items.swap(j, (self.0 >> 33) as usize % (j + 1));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The published first outputs of SplitMix64 seeded with 0 (Vigna's reference `splitmix64.c`).
    #[test]
    fn matches_the_reference_sequence() {
        let mut r = SplitMix64::new(0);
        assert_eq!(r.next_u64(), 0xE220_A839_7B1D_CDAF);
        assert_eq!(r.next_u64(), 0x6E78_9E6A_A1B9_65F4);
        assert_eq!(r.next_u64(), 0x06C4_5D18_8009_454F);
    }

    #[test]
    fn floats_lie_in_the_unit_interval_and_normals_look_normal() {
        let mut r = SplitMix64::new(42);
        let n = 20_000;
        let (mut sum, mut sq) = (0.0, 0.0);
        for _ in 0..n {
            let (a, b) = (r.next_f64(), r.next_f32());
            assert!((0.0..1.0).contains(&a) && (0.0..1.0).contains(&b));
            let z = r.normal();
            sum += z;
            sq += z * z;
        }
        let mean = sum / n as f64;
        let var = sq / n as f64 - mean * mean;
        assert!(
            mean.abs() < 0.03 && (var - 1.0).abs() < 0.05,
            "{mean} {var}"
        );
    }

    #[test]
    fn below_stays_in_range_and_shuffles_are_permutations() {
        let mut r = SplitMix64::new(3);
        let mut counts = [0usize; 5];
        for _ in 0..5_000 {
            counts[r.below(5)] += 1;
        }
        assert!(
            counts.iter().all(|&c| (850..1150).contains(&c)),
            "{counts:?}"
        );
        let mut v: Vec<usize> = (0..100).collect();
        r.shuffle(&mut v);
        assert_ne!(v, (0..100).collect::<Vec<_>>());
        let mut l: Vec<usize> = (0..100).collect();
        Lcg64::new(9).shuffle(&mut l);
        assert_ne!(l, v);
        v.sort_unstable();
        l.sort_unstable();
        assert_eq!(v, l);
    }
}

//! A seeded generator whose numbers are the same on every platform: the example scenes' busy
//! skies are drawn from it (so a seed names a scene), and the tests and benchmarks draw their
//! random scenes from it too.

/// Steele, Lea & Flood's SplitMix64 ("Fast splittable pseudorandom number generators", OOPSLA
/// 2014), as in `java.util.SplittableRandom`: a Weyl sequence (step 0x9E3779B97F4A7C15) hashed by
/// two xor-shift-multiply rounds. Tiny and exact (u64 arithmetic only), so a seed gives the same
/// numbers natively and in wasm; not for cryptography.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SplitMix64(u64);

impl SplitMix64 {
    /// The generator started at `seed`.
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

    /// Uniform in [0, 1): the top 53 bits as a fraction (exact).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi): [`SplitMix64::unit`] scaled.
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// One of 0, 1, …, n − 1 (by remainder: nearly uniform for n far below 2⁶⁴); `n` > 0.
    pub fn below(&mut self, n: u64) -> u64 {
        self.next_u64() % n
    }
}

#[cfg(test)]
mod tests {
    use super::SplitMix64;

    #[test]
    fn splitmix64_gives_the_reference_sequence() {
        // Seed 1234567, the sequence published with the algorithm's reference implementations
        // (e.g. Rosetta Code, "Pseudo-random numbers/Splitmix64").
        let mut g = SplitMix64(1_234_567);
        let got: Vec<u64> = (0..5).map(|_| g.next_u64()).collect();
        assert_eq!(
            got,
            [
                6_457_827_717_110_365_317,
                3_203_168_211_198_807_973,
                9_817_491_932_198_370_423,
                4_593_380_528_125_082_431,
                16_408_922_859_458_223_821,
            ]
        );
    }

    #[test]
    fn range_stays_in_range() {
        let mut g = SplitMix64(0);
        for _ in 0..10_000 {
            let x = g.range(-200.0, 2200.0);
            assert!((-200.0..2200.0).contains(&x));
        }
    }
}

//! A seeded generator for the unit tests: Knuth's MMIX linear congruential step, its top 53
//! bits as a uniform number in [0, 1). Reproducible case lists without a dependency.

/// The generator's state.
pub(crate) struct Lcg(u64);

impl Lcg {
    /// A generator started from `seed`.
    pub(crate) fn new(seed: u64) -> Self {
        Lcg(seed)
    }

    /// The next number, uniform in [0, 1).
    pub(crate) fn uniform(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

//! Operation counts of generated code.

/// Arithmetic operations in one generated function.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OpCounts {
    /// additions and subtractions (a `sign` counts as one: the difference
    /// of its two comparisons)
    pub add: usize,
    /// multiplications
    pub mul: usize,
    /// divisions (the pivots of the forward dynamics' factorisation)
    pub div: usize,
    /// `sin_cos` calls (one sine and one cosine each)
    pub trig: usize,
    /// negations (a sign flip; not counted in `total`)
    pub neg: usize,
}

impl OpCounts {
    /// `add + mul + div + trig`.
    pub fn total(&self) -> usize {
        self.add + self.mul + self.div + self.trig
    }
}

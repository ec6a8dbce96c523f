//! The one closeness rule (crate docs): `max |a - b| <= tol * max(1, max
//! |a|, max |b|)` over all entries, every entry finite.

use robodyn::nalgebra::SMatrix;

/// Something with entries the closeness rule compares: a number, a slice or
/// array of numbers, an `nalgebra` vector or matrix.
pub trait Entries {
    /// Every entry, in a fixed order.
    fn entries(&self) -> impl Iterator<Item = f64> + '_;
    /// How many entries.
    fn len(&self) -> usize;
    /// Whether there is none.
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// The value, for a failure message.
    fn show(&self) -> String;
}

impl Entries for f64 {
    fn entries(&self) -> impl Iterator<Item = f64> + '_ {
        core::iter::once(*self)
    }
    fn len(&self) -> usize {
        1
    }
    fn show(&self) -> String {
        format!("{self:e}")
    }
}

impl Entries for [f64] {
    fn entries(&self) -> impl Iterator<Item = f64> + '_ {
        self.iter().copied()
    }
    fn len(&self) -> usize {
        <[f64]>::len(self)
    }
    fn show(&self) -> String {
        format!("{self:?}")
    }
}

impl<const N: usize> Entries for [f64; N] {
    fn entries(&self) -> impl Iterator<Item = f64> + '_ {
        self.iter().copied()
    }
    fn len(&self) -> usize {
        N
    }
    fn show(&self) -> String {
        format!("{self:?}")
    }
}

impl Entries for Vec<f64> {
    fn entries(&self) -> impl Iterator<Item = f64> + '_ {
        self.iter().copied()
    }
    fn len(&self) -> usize {
        Vec::len(self)
    }
    fn show(&self) -> String {
        format!("{self:?}")
    }
}

impl<const R: usize, const C: usize> Entries for SMatrix<f64, R, C> {
    fn entries(&self) -> impl Iterator<Item = f64> + '_ {
        self.iter().copied()
    }
    fn len(&self) -> usize {
        R * C
    }
    fn show(&self) -> String {
        format!("{self}")
    }
}

/// The largest entry difference and the rule's scale, `max(1, max |a|, max
/// |b|)`; `None` when the shapes differ or an entry is not finite.
fn error_and_scale<T: Entries + ?Sized>(a: &T, b: &T) -> Option<(f64, f64)> {
    if a.len() != b.len() {
        return None;
    }
    let (mut error, mut scale) = (0.0f64, 1.0f64);
    for (x, y) in a.entries().zip(b.entries()) {
        if !x.is_finite() || !y.is_finite() {
            return None;
        }
        error = error.max((x - y).abs());
        scale = scale.max(x.abs()).max(y.abs());
    }
    Some((error, scale))
}

/// Whether `a` and `b` are close to `tol` by the closeness rule.
pub fn close<T: Entries + ?Sized>(a: &T, b: &T, tol: f64) -> bool {
    error_and_scale(a, b).is_some_and(|(error, scale)| error <= tol * scale)
}

/// Asserts that `a` and `b` are close to `tol` by the closeness rule;
/// `what` names the quantity in the failure message.
#[track_caller]
pub fn assert_close<T: Entries + ?Sized>(a: &T, b: &T, tol: f64, what: &str) {
    match error_and_scale(a, b) {
        Some((error, scale)) => assert!(
            error <= tol * scale,
            "{what}: error {error:e} > {tol:e} * {scale:e}:\n{}\nvs\n{}",
            a.show(),
            b.show()
        ),
        None => panic!(
            "{what}: not comparable (a non-finite entry, or {} entries vs {}):\n{}\nvs\n{}",
            a.len(),
            b.len(),
            a.show(),
            b.show()
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::{assert_close, close};
    use robodyn::nalgebra::Vector2;

    #[test]
    fn absolute_below_one_relative_above() {
        assert!(close(&0.5, &(0.5 + 0.9e-10), 1e-10));
        assert!(!close(&0.5, &(0.5 + 2e-10), 1e-10));
        assert!(close(&1000.0, &(1000.0 + 0.9e-7), 1e-10));
        assert!(!close(&1000.0, &(1000.0 + 2e-7), 1e-10));
        // The scale is the largest entry of either side, for every entry.
        let (a, b) = (Vector2::new(1000.0, 0.0), Vector2::new(1000.0, 0.9e-7));
        assert!(close(&a, &b, 1e-10));
        assert!(!close(&a[1], &b[1], 1e-10));
        assert!(close(&[1.0, 2.0][..], &[1.0, 2.0][..], 0.0));
    }

    #[test]
    fn non_finite_and_mismatched_are_never_close() {
        assert!(!close(&f64::NAN, &f64::NAN, 1.0));
        assert!(!close(&f64::INFINITY, &f64::INFINITY, 1.0));
        assert!(!close(&[1.0, f64::NAN][..], &[1.0, 0.0][..], 1.0));
        assert!(!close(&[1.0][..], &[1.0, 2.0][..], 1.0));
    }

    #[test]
    #[should_panic(expected = "tau: error")]
    fn assert_close_names_the_quantity() {
        assert_close(&Vector2::new(1.0, 2.0), &Vector2::new(1.0, 2.1), 1e-3, "tau");
    }
}

//! Numbers in messages. `{}` writes an `f64` as the shortest text that
//! reads back to it, which for `1e300` is 301 digits and for `1e-300` as
//! many zeros: [`Readable`] writes the same text between 1e-5 and 1e16 and
//! exponent form (`1e300`, `2.5e-7`) outside, so that an error about a huge
//! or tiny input stays one readable line.

use core::fmt;

/// `v`, for a message: `{}`'s text in `[1e-5, 1e16)` (and for 0, NaN and
/// the infinities), `{:e}`'s outside.
///
/// ```
/// use robodyn_core::readable::Readable;
/// assert_eq!(Readable(0.27).to_string(), "0.27");
/// assert_eq!(Readable(1e300).to_string(), "1e300");
/// assert_eq!(Readable(-2.5e-7).to_string(), "-2.5e-7");
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Readable(pub f64);

impl fmt::Display for Readable {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        if v.is_finite() && v != 0.0 && !(1e-5..1e16).contains(&v.abs()) {
            write!(f, "{v:e}")
        } else {
            write!(f, "{v}")
        }
    }
}

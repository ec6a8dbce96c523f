//! The `f32` `sin_cos` against the correctly rounded values (from `f64`):
//! its absolute error over the reduction's range, and the slow path.

use robodyn_core::trig_f32::{sin_cos, sin_cos_n};
use robodyn_testkit::Rng;

/// The largest `|sin_cos(x) - (sin x, cos x)|` over `samples` arguments
/// uniform in `[-bound, bound]`.
fn worst_error(rng: &mut Rng, bound: f64, samples: usize) -> (f64, f32) {
    let mut worst = (0.0, 0.0f32);
    for _ in 0..samples {
        let x = rng.uniform(-bound, bound) as f32;
        let (s, c) = sin_cos(x);
        let (es, ec) = (f64::from(x).sin(), f64::from(x).cos());
        let error = (f64::from(s) - es).abs().max((f64::from(c) - ec).abs());
        if error > worst.0 {
            worst = (error, x);
        }
    }
    worst
}

#[test]
fn absolute_error_is_under_two_ulps_of_one() {
    let mut rng = Rng::new(32);
    // 2^-24 is half an ulp of 1: the rounding of the exact value alone.
    let ulp = f64::from(f32::EPSILON);
    for bound in [1.0, 4.0, 100.0, 8192.0] {
        let (error, x) = worst_error(&mut rng, bound, 1_000_000);
        assert!(error < 1.6 * ulp, "|x| <= {bound}: error {error:e} at x = {x}");
    }
}

#[test]
fn the_slow_path_and_special_values() {
    for x in [1e5f32, -9000.0, 3.0e38] {
        let (s, c) = sin_cos(x);
        let (ls, lc) = libm::sincosf(x);
        assert_eq!((s.to_bits(), c.to_bits()), (ls.to_bits(), lc.to_bits()), "x = {x}");
    }
    for x in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY] {
        let (s, c) = sin_cos(x);
        assert!(s.is_nan() && c.is_nan(), "sin_cos({x}) = ({s}, {c})");
    }
    assert_eq!(sin_cos(0.0), (0.0, 1.0));
    assert!(sin_cos(-0.0).0.is_sign_negative());
    // A slow lane beside fast ones changes only that lane.
    let x = [0.5f32, 1e5, -2.0, 0.25];
    let (s, c) = sin_cos_n(x);
    for i in 0..4 {
        assert_eq!((s[i], c[i]), sin_cos(x[i]));
    }
}

//! Where a product and a sum are rounded once: `Real::plus_product` and its
//! three kin (what generated code writes for a product that feeds a sum)
//! and the `f32` `sin_cos` kernel fuse for `f32` and `F32x8` exactly where
//! the target has FMA (`FUSED_F32`), and never for `f64` and `F64x4`.
//!
//! `scripts/test-all.sh` runs this file (with the lanes, batches and `f32`
//! accuracy tests) a second time in a build with `+fma`, and sets
//! `ROBODYN_EXPECT_FUSED` there, so that that run fails unless it really
//! took the fused path.

use robodyn_core::lanes::{F32x8, F64x4};
use robodyn_core::trig_ops::{TrigOps, FUSED_F32};
use robodyn_core::Real;
use wide::{f32x8, f64x4};

/// `x * x + c` for an `x` whose square is not an `f32` (nor an `f64`):
/// rounded once it is `2^-24` (`2^-54`), rounded twice it is 0; each of
/// `Real`'s four forms of a product and a sum, on `f32`, `F32x8`, `f64` and
/// `F64x4`.
#[test]
fn f32_types_fuse_exactly_where_the_target_has_fma_and_f64_types_never() {
    fn forms<S: Real>(x: S, c: S) -> [S; 4] {
        [
            c.plus_product(x, x),
            (S::zero() - c).minus_product(x, x),
            x.product_plus(x, c),
            x.product_minus(x, S::zero() - c),
        ]
    }
    let x = 1.0 + 2f32.powi(-12);
    let c = -(1.0 + 2f32.powi(-11));
    let fused = 2f32.powi(-24);
    // (`minus_product` gives `-c - x x`, the negative.)
    let expected = if FUSED_F32 { [fused, -fused, fused, fused] } else { [0.0; 4] };
    assert_eq!(
        forms(x, c).map(f32::to_bits),
        expected.map(f32::to_bits),
        "f32, FUSED_F32 = {FUSED_F32}"
    );
    for (form, (lanes, expected)) in
        forms(F32x8::splat(x), F32x8::splat(c)).iter().zip(expected).enumerate()
    {
        assert_eq!(
            lanes.to_array().map(f32::to_bits),
            [expected.to_bits(); 8],
            "F32x8, form {form}"
        );
    }

    let x = 1.0 + 2f64.powi(-27);
    let c = -(1.0 + 2f64.powi(-26));
    // Rounded twice: +0, except `-c - x x`, which is `(1 + 2^-26) - (1 + 2^-26)`: +0 too.
    assert_eq!(forms(x, c).map(f64::to_bits), [0.0f64.to_bits(); 4], "f64 rounds the product");
    for (form, lanes) in forms(F64x4::splat(x), F64x4::splat(c)).iter().enumerate() {
        assert_eq!(lanes.to_array().map(f64::to_bits), [0.0f64.to_bits(); 4], "F64x4, form {form}");
    }

    let expected = std::env::var_os("ROBODYN_EXPECT_FUSED").is_some();
    assert!(
        FUSED_F32 || !expected,
        "ROBODYN_EXPECT_FUSED is set, but this build does not fuse f32"
    );
}

/// The `sin_cos` kernels' own operation (`TrigOps::mul_add`, which with
/// its kin `Real::plus_product` and the others of `f32` and `F32x8` call):
/// the same on `f32` and `f32x8`, never fused on `f64` and `f64x4`.
#[test]
fn the_kernels_fuse_where_f32_does() {
    let x = 1.0 + 2f32.powi(-12);
    let c = -(1.0 + 2f32.powi(-11));
    let expected = if FUSED_F32 { 2f32.powi(-24) } else { 0.0 };
    assert_eq!(TrigOps::mul_add(x, x, c), expected);
    let lanes = TrigOps::mul_add(f32x8::splat(x), f32x8::splat(x), f32x8::splat(c));
    assert_eq!(lanes.to_array(), [expected; 8]);
    let x = 1.0 + 2f64.powi(-27);
    let c = -(1.0 + 2f64.powi(-26));
    assert_eq!(TrigOps::mul_add(x, x, c), 0.0);
    let lanes = TrigOps::mul_add(f64x4::splat(x), f64x4::splat(x), f64x4::splat(c));
    assert_eq!(lanes.to_array(), [0.0; 4]);
}

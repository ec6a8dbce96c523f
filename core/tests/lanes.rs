//! The lanes compute each lane as the scalar type does, bit for bit:
//! arithmetic, negation, sign, and `sin_cos` on the fast and the slow path
//! (a lane that needs the slow path beside lanes that do not).

use robodyn_core::lanes::{F32x8, F64x4};
use robodyn_core::{Real, Scalar};
use robodyn_testkit::Rng;

/// Arguments that take the slow path of the `f64` kernel: far from 0, next
/// to a multiple of pi/2, infinities and NaN.
const SLOW_F64: [f64; 6] =
    [1e7, 3.0 * core::f64::consts::FRAC_PI_2, 1e300, f64::INFINITY, -f64::INFINITY, f64::NAN];
const SLOW_F32: [f32; 5] = [1e5, -9000.0, f32::INFINITY, f32::NEG_INFINITY, f32::NAN];

fn same_f64(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

fn same_f32(a: f32, b: f32) -> bool {
    a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan())
}

#[test]
fn f64x4_lanes_are_the_scalar_results() {
    let mut rng = Rng::new(77);
    for round in 0..20_000 {
        let mut x: [f64; 4] = core::array::from_fn(|_| rng.uniform(-7.0, 7.0));
        let y: [f64; 4] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0));
        if round % 5 == 0 {
            x[round % 4] = SLOW_F64[round % SLOW_F64.len()];
        }
        if round % 7 == 0 {
            x[(round + 1) % 4] = if round % 2 == 0 { 0.0 } else { -0.0 };
        }
        let (a, b) = (F64x4::from_array(x), F64x4::from_array(y));
        let (s, c) = a.sin_cos();
        let results = [(a + b), (a - b), (a * b), -a, a.sign(), s, c];
        for lane in 0..4 {
            let (sx, cx) = Scalar::sin_cos(x[lane]);
            let expected = [
                x[lane] + y[lane],
                x[lane] - y[lane],
                x[lane] * y[lane],
                -x[lane],
                x[lane].sign(),
                sx,
                cx,
            ];
            for (k, (got, want)) in results.iter().zip(expected).enumerate() {
                let got = got.to_array()[lane];
                assert!(
                    same_f64(got, want),
                    "op {k}, lane {lane}, x = {:?}: {got:e} vs {want:e}",
                    x
                );
            }
        }
        // And the batched call generated code makes.
        let (sn, cn) = F64x4::sin_cos_n([a, b]);
        assert_eq!(
            (sn[0].to_array().map(f64::to_bits), cn[1].to_array().map(f64::to_bits)),
            (s.to_array().map(f64::to_bits), b.sin_cos().1.to_array().map(f64::to_bits))
        );
    }
}

#[test]
fn f32x8_lanes_are_the_scalar_results() {
    let mut rng = Rng::new(78);
    for round in 0..20_000 {
        let mut x: [f32; 8] = core::array::from_fn(|_| rng.uniform(-7.0, 7.0) as f32);
        let y: [f32; 8] = core::array::from_fn(|_| rng.uniform(-3.0, 3.0) as f32);
        if round % 5 == 0 {
            x[round % 8] = SLOW_F32[round % SLOW_F32.len()];
        }
        if round % 7 == 0 {
            x[(round + 3) % 8] = -0.0;
        }
        let (a, b) = (F32x8::from_array(x), F32x8::from_array(y));
        let (s, c) = a.sin_cos();
        let results = [(a + b), (a - b), (a * b), -a, a.sign(), s, c];
        for lane in 0..8 {
            let (sx, cx) = Scalar::sin_cos(x[lane]);
            let expected = [
                x[lane] + y[lane],
                x[lane] - y[lane],
                x[lane] * y[lane],
                -x[lane],
                x[lane].sign(),
                sx,
                cx,
            ];
            for (k, (got, want)) in results.iter().zip(expected).enumerate() {
                let got = got.to_array()[lane];
                assert!(
                    same_f32(got, want),
                    "op {k}, lane {lane}, x = {:?}: {got:e} vs {want:e}",
                    x
                );
            }
        }
    }
}

#[test]
fn constants_are_rounded_once_for_f32() {
    assert_eq!(<f32 as Scalar>::constant(0.1), 0.1f32);
    assert_eq!(F32x8::constant(0.1).to_array(), [0.1f32; 8]);
    assert_eq!(F64x4::constant(0.1).to_array(), [0.1f64; 4]);
    assert_eq!(
        (F64x4::LANES, F32x8::LANES, <f64 as Real>::LANES, <f32 as Real>::LANES),
        (4, 8, 1, 1)
    );
}

/// `sin_cos_n` of five angles, as generated code calls it: every lane of
/// every angle is the scalar `sin_cos`, bit for bit, when no lane needs the
/// slow path and when one lane of one angle does (the lanes take every
/// angle's short path first and the slow path once).
#[test]
fn sin_cos_n_of_several_angles_is_the_scalar_sin_cos_in_every_lane() {
    let mut rng = Rng::new(79);
    for round in 0..4_000 {
        let mut x64: [[f64; 4]; 5] =
            core::array::from_fn(|_| core::array::from_fn(|_| rng.uniform(-7.0, 7.0)));
        let mut x32: [[f32; 8]; 5] =
            core::array::from_fn(|_| core::array::from_fn(|_| rng.uniform(-7.0, 7.0) as f32));
        if round % 3 == 0 {
            x64[round % 5][round % 4] = SLOW_F64[round % SLOW_F64.len()];
            x32[round % 5][round % 8] = SLOW_F32[round % SLOW_F32.len()];
        }
        let (sin, cos) = F64x4::sin_cos_n(x64.map(F64x4::from_array));
        for (angle, lanes) in x64.iter().enumerate() {
            for (lane, &x) in lanes.iter().enumerate() {
                let (s, c) = Scalar::sin_cos(x);
                assert!(
                    same_f64(sin[angle].to_array()[lane], s)
                        && same_f64(cos[angle].to_array()[lane], c),
                    "F64x4 angle {angle}, lane {lane}, x = {x:e}"
                );
            }
        }
        let (sin, cos) = F32x8::sin_cos_n(x32.map(F32x8::from_array));
        for (angle, lanes) in x32.iter().enumerate() {
            for (lane, &x) in lanes.iter().enumerate() {
                let (s, c) = Scalar::sin_cos(x);
                assert!(
                    same_f32(sin[angle].to_array()[lane], s)
                        && same_f32(cos[angle].to_array()[lane], c),
                    "F32x8 angle {angle}, lane {lane}, x = {x:e}"
                );
            }
        }
    }
}

/// The slow path on whole vectors: lanes of every kind side by side (fast
/// angles; within 2^-12 of a multiple of pi/2, where the short reduction
/// could lose the last bit; beyond ±1024 pi/2, up to the exact
/// reduction's ±2^19 pi/2; beyond that; infinities and NaN), several slow
/// lanes in one vector: every lane is the scalar `sin_cos`, bit for bit.
#[test]
fn slow_lanes_of_every_kind_side_by_side_are_the_scalar_sin_cos() {
    use core::f64::consts::FRAC_PI_2;
    let mut rng = Rng::new(80);
    let mut kinds = [0usize; 5];
    for _ in 0..100_000 {
        let x: [f64; 4] = core::array::from_fn(|_| {
            let kind = (rng.next_u64() % 5) as usize;
            kinds[kind] += 1;
            let sign = if rng.next_u64().is_multiple_of(2) { 1.0 } else { -1.0 };
            match kind {
                0 => rng.uniform(-7.0, 7.0),
                // k pi/2 for k up to 4,000 (both sides of 1024), moved by
                // 0 to 2^-12 (and by 0 to 40 ulps, where every bit counts).
                1 => {
                    let k = (rng.next_u64() % 4_000) as f64;
                    let near = sign * k * FRAC_PI_2;
                    if rng.next_u64().is_multiple_of(2) {
                        near + rng.uniform(-1.0, 1.0) / 4096.0
                    } else {
                        let ulps = (rng.next_u64() % 81).wrapping_sub(40);
                        f64::from_bits(near.to_bits().wrapping_add(ulps))
                    }
                }
                2 => sign * rng.uniform(1024.0, 524_288.0) * FRAC_PI_2,
                3 => sign * 10f64.powf(rng.uniform(5.8, 300.0)),
                _ => [f64::INFINITY, f64::NEG_INFINITY, f64::NAN, 0.0, -0.0]
                    [(rng.next_u64() % 5) as usize],
            }
        });
        let (sin, cos) = F64x4::from_array(x).sin_cos();
        for (lane, &x) in x.iter().enumerate() {
            let (s, c) = Scalar::sin_cos(x);
            assert!(
                same_f64(sin.to_array()[lane], s) && same_f64(cos.to_array()[lane], c),
                "lane {lane} of {x:?}"
            );
        }
    }
    assert!(kinds.iter().all(|&n| n > 70_000), "{kinds:?}");
}

//! `robodyn::batch` against the single-state calls, bit for bit: every lane
//! type, generated code of every bundled robot and the generic solver,
//! batch lengths that fill no lane, some lanes, whole passes and a ragged
//! tail, and states whose `sin_cos` takes the slow path in one lane only.

use robodyn::batch::{self, Batch, LengthMismatch};
use robodyn::lanes::{F32x8, F64x4};
use robodyn::nalgebra::{SMatrix, SVector};
use robodyn::{Dynamics, NewtonEuler, Real};
use robodyn_testkit::{robot, with_bundled_robots, Rng};

/// Bits of every entry, NaN-safe equality for the comparison.
fn bits<T: Copy + Into<f64>, const R: usize, const C: usize>(m: &SMatrix<T, R, C>) -> Vec<u64> {
    m.iter().map(|&x| x.into().to_bits()).collect()
}

/// `count` random states of lane type `S::Lane`. Three of them (when there
/// are that many) have one joint angle where the `sin_cos` kernels take
/// their slow path, so that one lane of one angle takes it and the other
/// lanes and angles do not: state 2 its first joint far from 0, state 3 a
/// middle joint at pi (the `f64` kernel's cancellation near a multiple of
/// pi/2, a joint held at 180 degrees) and state 4 its last joint far
/// below 0.
fn states<const N: usize, S: Real>(rng: &mut Rng, count: usize) -> [Vec<SVector<S::Lane, N>>; 3]
where
    S::Lane: From<f32>,
{
    let mut draw = |scale: f64| -> Vec<SVector<S::Lane, N>> {
        (0..count)
            .map(|_| SVector::from_fn(|_, _| S::Lane::from(rng.uniform(-scale, scale) as f32)))
            .collect()
    };
    let mut q = draw(3.5);
    let (qd, qdd) = (draw(3.0), draw(10.0));
    if let Some(state) = q.get_mut(2) {
        state[0] = S::Lane::from(1.0e5);
    }
    if let Some(state) = q.get_mut(3) {
        state[N / 2] = S::Lane::from(core::f32::consts::PI);
    }
    if let Some(state) = q.get_mut(4) {
        state[N - 1] = S::Lane::from(-2.5e4);
    }
    [q, qd, qdd]
}

/// Every batch function of `S` on `robot` equals the single-state calls
/// on `S::Lane`, for each batch length.
fn batch_equals_single_calls<const N: usize, S: Real, R>(robot: &R, what: &str)
where
    R: Dynamics<N, S> + Dynamics<N, S::Lane>,
    S::Lane: From<f32> + Into<f64>,
{
    let mut rng = Rng::new(0xba7c + N as u64);
    let lanes = S::LANES;
    for count in [0, 1, 3, 4, 5, lanes - 1, lanes, lanes + 1, 1000] {
        let [q, qd, qdd] = states::<N, S>(&mut rng, count);
        let mut tau = vec![SVector::zeros(); count];
        let mut v = vec![SVector::zeros(); count];
        let mut g = vec![SVector::zeros(); count];
        let mut m = vec![SMatrix::zeros(); count];
        Batch::<S>::inverse_dynamics(robot, &q, &qd, &qdd, &mut tau).expect("lengths");
        Batch::<S>::coriolis(robot, &q, &qd, &mut v).expect("lengths");
        Batch::<S>::gravity(robot, &q, &mut g).expect("lengths");
        Batch::<S>::mass_matrix(robot, &q, &mut m).expect("lengths");
        for i in 0..count {
            let context = |f: &str| format!("{what}, {f}, {count} states, state {i}");
            let single: SVector<S::Lane, N> = robot.inverse_dynamics(&q[i], &qd[i], &qdd[i]);
            assert_eq!(bits(&tau[i]), bits(&single), "{}", context("inverse_dynamics"));
            let single: SVector<S::Lane, N> = robot.coriolis(&q[i], &qd[i]);
            assert_eq!(bits(&v[i]), bits(&single), "{}", context("coriolis"));
            let single: SVector<S::Lane, N> = robot.gravity(&q[i]);
            assert_eq!(bits(&g[i]), bits(&single), "{}", context("gravity"));
            let single: SMatrix<S::Lane, N, N> = robot.mass_matrix(&q[i]);
            assert_eq!(bits(&m[i]), bits(&single), "{}", context("mass_matrix"));
            // Finite states give finite results.
            assert!(bits(&tau[i]).iter().all(|&b| f64::from_bits(b).is_finite()));
        }
    }
}

macro_rules! every_robot {
    ($($name:ident => $type:ident, $n:literal, $file:literal;)*) => {$(
        mod $name {
            use super::*;

            #[robodyn::robot_dynamics($file)]
            struct $type;

            #[test]
            fn generated_batches_equal_single_calls() {
                batch_equals_single_calls::<$n, F64x4, _>(&$type, concat!(stringify!($name), " F64x4"));
                batch_equals_single_calls::<$n, F32x8, _>(&$type, concat!(stringify!($name), " F32x8"));
                batch_equals_single_calls::<$n, f64, _>(&$type, concat!(stringify!($name), " f64"));
            }

            #[test]
            fn generic_batches_equal_single_calls() {
                let generic = NewtonEuler::<$n>::new(&robot(stringify!($name))).expect("joints");
                batch_equals_single_calls::<$n, F64x4, _>(&generic, "generic F64x4");
                batch_equals_single_calls::<$n, F32x8, _>(&generic, "generic F32x8");
            }
        }
    )*};
}

with_bundled_robots!(every_robot);

#[robodyn::robot_dynamics("robots/puma560.yaml")]
struct Puma560;

#[test]
fn the_f64x4_functions_are_batch_of_f64x4() {
    let mut rng = Rng::new(9);
    let [q, qd, qdd] = states::<6, F64x4>(&mut rng, 9);
    let (mut a, mut b) = (vec![SVector::zeros(); 9], vec![SVector::zeros(); 9]);
    batch::inverse_dynamics(&Puma560, &q, &qd, &qdd, &mut a).expect("lengths");
    Batch::<F64x4>::inverse_dynamics(&Puma560, &q, &qd, &qdd, &mut b).expect("lengths");
    assert_eq!(a, b);
    let mut m = vec![SMatrix::zeros(); 9];
    batch::mass_matrix(&Puma560, &q, &mut m).expect("lengths");
    batch::gravity(&Puma560, &q, &mut a).expect("lengths");
    batch::coriolis(&Puma560, &q, &qd, &mut b).expect("lengths");
    assert_eq!(m[8], Puma560.mass_matrix(&q[8]));
    assert_eq!(a[8], Puma560.gravity(&q[8]));
    assert_eq!(b[8], Puma560.coriolis(&q[8], &qd[8]));
}

#[test]
fn mismatched_lengths_are_errors_not_panics() {
    let q = vec![SVector::<f64, 6>::zeros(); 5];
    let short = vec![SVector::<f64, 6>::zeros(); 4];
    let mut out = vec![SVector::<f64, 6>::zeros(); 5];
    let error = batch::inverse_dynamics(&Puma560, &q, &short, &q, &mut out).unwrap_err();
    assert_eq!(error, LengthMismatch { argument: "qd", length: 4, expected: 5 });
    assert_eq!(error.to_string(), "batch: `qd` has 4 states but `q` has 5");
    let error = batch::inverse_dynamics(&Puma560, &q, &q, &short, &mut out).unwrap_err();
    assert_eq!(error.argument, "qdd");
    let mut out_short = vec![SVector::<f64, 6>::zeros(); 4];
    let error = batch::gravity(&Puma560, &q, &mut out_short).unwrap_err();
    assert_eq!((error.argument, error.length), ("g", 4));
    let mut m = vec![SMatrix::<f64, 6, 6>::zeros(); 6];
    assert_eq!(batch::mass_matrix(&Puma560, &q, &mut m).unwrap_err().argument, "m");
    let error = batch::coriolis(&Puma560, &q, &q, &mut out_short).unwrap_err();
    assert_eq!(error.argument, "v");
    // Nothing was written on error.
    assert!(out.iter().all(|t| *t == SVector::<f64, 6>::zeros()));
}

//! Links generated dynamics without std: two robots through the macro, one
//! through the build-script path, every generated function in `f64`, `f32`
//! and both lane types, the generated tool kinematics, and the batch
//! helpers.
//!
//! It is also the proof that none of them can panic: the panic handler
//! calls a function that exists nowhere, so the link fails if any panic
//! path survives optimisation in what `main` reaches (the linker drops the
//! handler, and with it the undefined reference, only when nothing calls
//! it).
#![no_std]
#![no_main]

use core::hint::black_box;
use robodyn::lanes::{F32x8, F64x4};
use robodyn::nalgebra::{SMatrix, SVector};
use robodyn::batch::{self, Batch};
use robodyn::{Dynamics, Real, ToolKinematics};

#[robodyn::robot_dynamics("../../robots/puma560.yaml")]
struct Puma560;

#[robodyn::robot_dynamics("../../robots/panda_mdh.yaml")]
struct Panda;

/// Written by build.rs with `robodyn_codegen::generate`.
mod seed_arm {
    include!(concat!(env!("OUT_DIR"), "/seed_arm.rs"));
}

/// Every dynamics function on `S`, summed.
fn exercise<const N: usize, S: Real, R: Dynamics<N, S>>(robot: &R) -> S {
    let q = black_box(SVector::<S, N>::repeat(S::constant(0.3)));
    let qd = black_box(SVector::<S, N>::repeat(S::constant(-0.2)));
    let qdd = black_box(SVector::<S, N>::repeat(S::constant(1.0)));
    let tau = robot.inverse_dynamics(&q, &qd, &qdd);
    let mass = robot.mass_matrix(&q);
    let coriolis = robot.coriolis(&q, &qd);
    let gravity = robot.gravity(&q);
    let friction = robot.friction(&qd);
    let forward = robot.forward_dynamics(&q, &qd, &tau);
    let inverse = robot.mass_matrix_inverse(&q);
    let (by_q, by_qd) = robot.inverse_dynamics_derivatives(&q, &qd, &qdd);
    let mut total = S::constant(0.0);
    for x in tau.iter().chain(mass.iter()).chain(coriolis.iter()).chain(gravity.iter()) {
        total += *x;
    }
    for x in friction.iter().chain(forward.iter()).chain(inverse.iter()) {
        total += *x;
    }
    for x in by_q.iter().chain(by_qd.iter()) {
        total += *x;
    }
    total
}

/// Every number type, the tool kinematics and the batch helpers of one robot.
fn exercise_all<const N: usize, R>(robot: &R) -> f64
where
    R: Dynamics<N, f64>
        + Dynamics<N, f32>
        + Dynamics<N, F64x4>
        + Dynamics<N, F32x8>
        + ToolKinematics<N>,
{
    let mut total = exercise::<N, f64, R>(robot);
    total += f64::from(exercise::<N, f32, R>(robot));
    total += exercise::<N, F64x4, R>(robot).lane(3);
    total += f64::from(exercise::<N, F32x8, R>(robot).lane(7));

    let q = black_box(SVector::<f64, N>::repeat(0.3));
    let pose = robot.tool_pose(&q);
    total += pose.translation.vector.sum() + pose.rotation.w;
    total += robot.tool_jacobian(&q).sum() + robot.tool_bias_acceleration(&q, &q).sum();

    // Seven states: one whole pass of four and a padded one.
    let states = black_box([SVector::<f64, N>::repeat(0.1); 7]);
    let mut out = [SVector::<f64, N>::zeros(); 7];
    let mut m = [SMatrix::<f64, N, N>::zeros(); 7];
    let results = [
        batch::inverse_dynamics(robot, &states, &states, &states, &mut out),
        batch::coriolis(robot, &states, &states, &mut out),
        batch::gravity(robot, &states, &mut out),
        batch::mass_matrix(robot, &states, &mut m),
        // A mismatch is an error, not a panic.
        batch::gravity(robot, &states, &mut out[..3]),
    ];
    let errors = results.iter().filter(|r| r.is_err()).count();
    total += out.iter().map(|v| v.sum()).sum::<f64>() + m[6].sum() + errors as f64;

    // `f32` states in `F32x8` lanes: eleven, one whole pass and a padded one.
    let states = black_box([SVector::<f32, N>::repeat(0.1); 11]);
    let mut out = [SVector::<f32, N>::zeros(); 11];
    let mut m = [SMatrix::<f32, N, N>::zeros(); 11];
    let results = [
        Batch::<F32x8>::inverse_dynamics(robot, &states, &states, &states, &mut out),
        Batch::<F32x8>::coriolis(robot, &states, &states, &mut out),
        Batch::<F32x8>::gravity(robot, &states, &mut out),
        Batch::<F32x8>::mass_matrix(robot, &states, &mut m),
        Batch::<F32x8>::gravity(robot, &states, &mut out[..3]),
    ];
    let errors = results.iter().filter(|r| r.is_err()).count();
    let sums = out.iter().map(|v| f64::from(v.sum())).sum::<f64>() + f64::from(m[10].sum());
    total + sums + errors as f64
}

extern "C" {
    /// Defined nowhere: referencing it fails the link.
    fn robodyn_no_std_check_found_a_reachable_panic() -> !;
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    // SAFETY: never called; its reference fails the link if this handler is kept.
    unsafe { robodyn_no_std_check_found_a_reachable_panic() }
}

/// The prebuilt `core` of the host target was compiled with unwinding and
/// names this symbol; with `panic = "abort"` nothing ever calls it.
#[no_mangle]
pub extern "C" fn rust_eh_personality() {}

/// The C runtime's entry point calls this.
#[no_mangle]
pub extern "C" fn main(_argc: i32, _argv: *const *const u8) -> i32 {
    let total =
        exercise_all(&Puma560) + exercise_all(&Panda) + exercise_all(&seed_arm::SeedArm);
    let shapes_match = seed_arm::SeedArm::DOF + Puma560::DOF + Panda::DOF == 19
        && seed_arm::SeedArm::NAME == "seed_arm"
        && Puma560::NAME == "puma560"
        && Panda::NAME == "panda_mdh";
    // Exit status 0 when every result was finite.
    if total.is_finite() && shapes_match {
        0
    } else {
        1
    }
}

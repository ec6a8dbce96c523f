//! One exported wrapper per generated function and number type, named
//! `ROBOT_FUNCTION_TYPE`, so that `nm` can size each. A wrapper is the
//! generated function inlined into a call on plain arrays; what several
//! functions share (the `sin_cos_n` kernels, if not inlined) is a symbol of
//! its own, which `run.sh` lists too.
#![no_std]

use robodyn::nalgebra::{SMatrix, SVector};
use robodyn::{Dynamics, ToolKinematics};

#[robodyn::robot_dynamics("../../robots/puma560.yaml")]
pub struct Puma560;

#[robodyn::robot_dynamics("../../robots/panda_mdh.yaml")]
pub struct Panda;

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {}
}

type V<S, const N: usize> = [S; N];
type M<S, const N: usize> = [[S; N]; N];

/// `export!(name, Robot, scalar, joints, function)`: one `#[no_mangle]`
/// wrapper of `function` on `scalar`.
macro_rules! export {
    ($name:ident, $robot:ident, $s:ty, $n:literal, inverse_dynamics) => {
        #[no_mangle]
        pub extern "C" fn $name(q: &V<$s, $n>, qd: &V<$s, $n>, qdd: &V<$s, $n>, out: &mut V<$s, $n>) {
            let (q, qd, qdd) = (SVector::from(*q), SVector::from(*qd), SVector::from(*qdd));
            *out = Dynamics::<$n, $s>::inverse_dynamics(&$robot, &q, &qd, &qdd).into();
        }
    };
    ($name:ident, $robot:ident, $s:ty, $n:literal, mass_matrix) => {
        #[no_mangle]
        pub extern "C" fn $name(q: &V<$s, $n>, out: &mut M<$s, $n>) {
            *out = Dynamics::<$n, $s>::mass_matrix(&$robot, &SVector::from(*q)).into();
        }
    };
    ($name:ident, $robot:ident, $s:ty, $n:literal, coriolis) => {
        #[no_mangle]
        pub extern "C" fn $name(q: &V<$s, $n>, qd: &V<$s, $n>, out: &mut V<$s, $n>) {
            let (q, qd) = (SVector::from(*q), SVector::from(*qd));
            *out = Dynamics::<$n, $s>::coriolis(&$robot, &q, &qd).into();
        }
    };
    ($name:ident, $robot:ident, $s:ty, $n:literal, gravity) => {
        #[no_mangle]
        pub extern "C" fn $name(q: &V<$s, $n>, out: &mut V<$s, $n>) {
            *out = Dynamics::<$n, $s>::gravity(&$robot, &SVector::from(*q)).into();
        }
    };
    ($name:ident, $robot:ident, $s:ty, $n:literal, forward_dynamics) => {
        #[no_mangle]
        pub extern "C" fn $name(q: &V<$s, $n>, qd: &V<$s, $n>, tau: &V<$s, $n>, out: &mut V<$s, $n>) {
            let (q, qd, tau) = (SVector::from(*q), SVector::from(*qd), SVector::from(*tau));
            *out = Dynamics::<$n, $s>::forward_dynamics(&$robot, &q, &qd, &tau).into();
        }
    };
    ($name:ident, $robot:ident, $s:ty, $n:literal, mass_matrix_inverse) => {
        #[no_mangle]
        pub extern "C" fn $name(q: &V<$s, $n>, out: &mut M<$s, $n>) {
            *out = Dynamics::<$n, $s>::mass_matrix_inverse(&$robot, &SVector::from(*q)).into();
        }
    };
    ($name:ident, $robot:ident, $s:ty, $n:literal, inverse_dynamics_derivatives) => {
        #[no_mangle]
        pub extern "C" fn $name(
            q: &V<$s, $n>,
            qd: &V<$s, $n>,
            qdd: &V<$s, $n>,
            by_q: &mut M<$s, $n>,
            by_qd: &mut M<$s, $n>,
        ) {
            let (q, qd, qdd) = (SVector::from(*q), SVector::from(*qd), SVector::from(*qdd));
            let (dq, dqd): (SMatrix<$s, $n, $n>, SMatrix<$s, $n, $n>) =
                Dynamics::<$n, $s>::inverse_dynamics_derivatives(&$robot, &q, &qd, &qdd);
            (*by_q, *by_qd) = (dq.into(), dqd.into());
        }
    };
    ($name:ident, $robot:ident, f64, $n:literal, tool_pose) => {
        #[no_mangle]
        pub extern "C" fn $name(q: &V<f64, $n>, rotation: &mut [f64; 4], translation: &mut [f64; 3]) {
            let pose = $robot.tool_pose(&SVector::from(*q));
            *rotation = pose.rotation.coords.into();
            *translation = pose.translation.vector.into();
        }
    };
    ($name:ident, $robot:ident, f64, $n:literal, tool_jacobian) => {
        #[no_mangle]
        pub extern "C" fn $name(q: &V<f64, $n>, out: &mut [[f64; 6]; $n]) {
            *out = $robot.tool_jacobian(&SVector::from(*q)).into();
        }
    };
}

export!(puma560_inverse_dynamics_f64, Puma560, f64, 6, inverse_dynamics);
export!(puma560_inverse_dynamics_f32, Puma560, f32, 6, inverse_dynamics);
export!(puma560_mass_matrix_f64, Puma560, f64, 6, mass_matrix);
export!(puma560_mass_matrix_f32, Puma560, f32, 6, mass_matrix);
export!(puma560_coriolis_f64, Puma560, f64, 6, coriolis);
export!(puma560_coriolis_f32, Puma560, f32, 6, coriolis);
export!(puma560_gravity_f64, Puma560, f64, 6, gravity);
export!(puma560_gravity_f32, Puma560, f32, 6, gravity);
export!(puma560_forward_dynamics_f64, Puma560, f64, 6, forward_dynamics);
export!(puma560_forward_dynamics_f32, Puma560, f32, 6, forward_dynamics);
export!(puma560_mass_matrix_inverse_f64, Puma560, f64, 6, mass_matrix_inverse);
export!(puma560_mass_matrix_inverse_f32, Puma560, f32, 6, mass_matrix_inverse);
export!(puma560_inverse_dynamics_derivatives_f64, Puma560, f64, 6, inverse_dynamics_derivatives);
export!(puma560_inverse_dynamics_derivatives_f32, Puma560, f32, 6, inverse_dynamics_derivatives);
export!(puma560_tool_pose_f64, Puma560, f64, 6, tool_pose);
export!(puma560_tool_jacobian_f64, Puma560, f64, 6, tool_jacobian);

export!(panda_mdh_inverse_dynamics_f64, Panda, f64, 7, inverse_dynamics);
export!(panda_mdh_inverse_dynamics_f32, Panda, f32, 7, inverse_dynamics);
export!(panda_mdh_mass_matrix_f64, Panda, f64, 7, mass_matrix);
export!(panda_mdh_mass_matrix_f32, Panda, f32, 7, mass_matrix);
export!(panda_mdh_coriolis_f64, Panda, f64, 7, coriolis);
export!(panda_mdh_coriolis_f32, Panda, f32, 7, coriolis);
export!(panda_mdh_gravity_f64, Panda, f64, 7, gravity);
export!(panda_mdh_gravity_f32, Panda, f32, 7, gravity);
export!(panda_mdh_forward_dynamics_f64, Panda, f64, 7, forward_dynamics);
export!(panda_mdh_forward_dynamics_f32, Panda, f32, 7, forward_dynamics);
export!(panda_mdh_mass_matrix_inverse_f64, Panda, f64, 7, mass_matrix_inverse);
export!(panda_mdh_mass_matrix_inverse_f32, Panda, f32, 7, mass_matrix_inverse);
export!(panda_mdh_inverse_dynamics_derivatives_f64, Panda, f64, 7, inverse_dynamics_derivatives);
export!(panda_mdh_inverse_dynamics_derivatives_f32, Panda, f32, 7, inverse_dynamics_derivatives);
export!(panda_mdh_tool_pose_f64, Panda, f64, 7, tool_pose);
export!(panda_mdh_tool_jacobian_f64, Panda, f64, 7, tool_jacobian);

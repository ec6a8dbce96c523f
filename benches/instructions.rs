//! Instruction counts (gungraun, on valgrind's callgrind): the generated code
//! against the generic solver (dynamics) and the generic kinematics (tool
//! pose and Jacobian), each function of each benchmarked robot.
//! Stable where wall-clock times on a shared machine are not.
//!
//! ```text
//! cargo install gungraun-runner --version 0.18.2   # once; must match the library
//! cargo bench --bench instructions
//! ```
//!
//! Each benchmark makes [`CALLS`] calls, on the first `CALLS` states of the
//! same pool the criterion benchmarks use (so `sin_cos` sees arguments of
//! every size in [-pi, pi]); divide the counts by `CALLS` for one call. The
//! loop adds about five instructions per call, the same on both sides.

mod common;

use common::{Chain12, PandaMdh, Puma560, SeedArm, State};
use gungraun::{library_benchmark, library_benchmark_group, main};
use robodyn::kinematics::{Kinematics, ToolKinematics};
use robodyn::{Dynamics, NewtonEuler};
use std::hint::black_box;

/// Calls per benchmark.
pub const CALLS: usize = 64;

/// The generic solver, the generic kinematics and `CALLS` states, built
/// outside the measurement and never dropped inside it.
pub struct Input<const N: usize> {
    pub generic: NewtonEuler<N>,
    pub kinematics: Kinematics<N>,
    pub states: [State<N>; CALLS],
}

pub fn input<const N: usize>(name: &str) -> &'static Input<N> {
    let states = common::states::<N>(N as u64);
    let states: [State<N>; CALLS] = std::array::from_fn(|i| states[i]);
    Box::leak(Box::new(Input {
        generic: common::generic::<N>(name),
        kinematics: common::kinematics::<N>(name),
        states,
    }))
}

macro_rules! robot_benches {
    ($module:ident, $group:ident, $name:literal, $type:ident, $n:literal) => {
        mod $module {
            use super::*;

            fn setup() -> &'static Input<$n> {
                input::<$n>($name)
            }

            #[library_benchmark]
            #[bench::calls(setup())]
            fn inverse_dynamics_generated(input: &'static Input<$n>) {
                for s in &input.states {
                    black_box($type.inverse_dynamics(black_box(&s.q), black_box(&s.qd), black_box(&s.qdd)));
                }
            }

            #[library_benchmark]
            #[bench::calls(setup())]
            fn inverse_dynamics_generic(input: &'static Input<$n>) {
                for s in &input.states {
                    black_box(input.generic.inverse_dynamics(black_box(&s.q), black_box(&s.qd), black_box(&s.qdd)));
                }
            }

            #[library_benchmark]
            #[bench::calls(setup())]
            fn mass_matrix_generated(input: &'static Input<$n>) {
                for s in &input.states {
                    black_box($type.mass_matrix(black_box(&s.q)));
                }
            }

            #[library_benchmark]
            #[bench::calls(setup())]
            fn mass_matrix_generic(input: &'static Input<$n>) {
                for s in &input.states {
                    black_box(input.generic.mass_matrix(black_box(&s.q)));
                }
            }

            #[library_benchmark]
            #[bench::calls(setup())]
            fn coriolis_generated(input: &'static Input<$n>) {
                for s in &input.states {
                    black_box($type.coriolis(black_box(&s.q), black_box(&s.qd)));
                }
            }

            #[library_benchmark]
            #[bench::calls(setup())]
            fn coriolis_generic(input: &'static Input<$n>) {
                for s in &input.states {
                    black_box(input.generic.coriolis(black_box(&s.q), black_box(&s.qd)));
                }
            }

            #[library_benchmark]
            #[bench::calls(setup())]
            fn gravity_generated(input: &'static Input<$n>) {
                for s in &input.states {
                    black_box($type.gravity(black_box(&s.q)));
                }
            }

            #[library_benchmark]
            #[bench::calls(setup())]
            fn gravity_generic(input: &'static Input<$n>) {
                for s in &input.states {
                    black_box(input.generic.gravity(black_box(&s.q)));
                }
            }

            #[library_benchmark]
            #[bench::calls(setup())]
            fn forward_dynamics_generated(input: &'static Input<$n>) {
                for s in &input.states {
                    black_box($type.forward_dynamics(black_box(&s.q), black_box(&s.qd), black_box(&s.tau)));
                }
            }

            #[library_benchmark]
            #[bench::calls(setup())]
            fn forward_dynamics_generic(input: &'static Input<$n>) {
                for s in &input.states {
                    black_box(input.generic.forward_dynamics(black_box(&s.q), black_box(&s.qd), black_box(&s.tau)));
                }
            }

            #[library_benchmark]
            #[bench::calls(setup())]
            fn mass_matrix_inverse_generated(input: &'static Input<$n>) {
                for s in &input.states {
                    black_box($type.mass_matrix_inverse(black_box(&s.q)));
                }
            }

            #[library_benchmark]
            #[bench::calls(setup())]
            fn mass_matrix_inverse_generic(input: &'static Input<$n>) {
                for s in &input.states {
                    black_box(input.generic.mass_matrix_inverse(black_box(&s.q)));
                }
            }

            #[library_benchmark]
            #[bench::calls(setup())]
            fn inverse_dynamics_derivatives_generated(input: &'static Input<$n>) {
                for s in &input.states {
                    black_box($type.inverse_dynamics_derivatives(black_box(&s.q), black_box(&s.qd), black_box(&s.qdd)));
                }
            }

            #[library_benchmark]
            #[bench::calls(setup())]
            fn inverse_dynamics_derivatives_generic(input: &'static Input<$n>) {
                for s in &input.states {
                    black_box(input.generic.inverse_dynamics_derivatives(black_box(&s.q), black_box(&s.qd), black_box(&s.qdd)));
                }
            }

            #[library_benchmark]
            #[bench::calls(setup())]
            fn tool_pose_generated(input: &'static Input<$n>) {
                for s in &input.states {
                    black_box($type.tool_pose(black_box(&s.q)));
                }
            }

            #[library_benchmark]
            #[bench::calls(setup())]
            fn tool_pose_generic(input: &'static Input<$n>) {
                for s in &input.states {
                    black_box(input.kinematics.tool_pose(black_box(&s.q)));
                }
            }

            #[library_benchmark]
            #[bench::calls(setup())]
            fn tool_jacobian_generated(input: &'static Input<$n>) {
                for s in &input.states {
                    black_box($type.tool_jacobian(black_box(&s.q)));
                }
            }

            #[library_benchmark]
            #[bench::calls(setup())]
            fn tool_jacobian_generic(input: &'static Input<$n>) {
                for s in &input.states {
                    black_box(input.kinematics.tool_jacobian(black_box(&s.q)));
                }
            }

            library_benchmark_group!(
                name = $group;
                benchmarks =
                    inverse_dynamics_generated, inverse_dynamics_generic,
                    mass_matrix_generated, mass_matrix_generic,
                    coriolis_generated, coriolis_generic,
                    gravity_generated, gravity_generic,
                    forward_dynamics_generated, forward_dynamics_generic,
                    mass_matrix_inverse_generated, mass_matrix_inverse_generic,
                    inverse_dynamics_derivatives_generated, inverse_dynamics_derivatives_generic,
                    tool_pose_generated, tool_pose_generic,
                    tool_jacobian_generated, tool_jacobian_generic
            );
        }
        use $module::$group;
    };
}

robot_benches!(seed_arm_benches, seed_arm, "seed_arm", SeedArm, 6);
robot_benches!(puma560_benches, puma560, "puma560", Puma560, 6);
robot_benches!(panda_mdh_benches, panda_mdh, "panda_mdh", PandaMdh, 7);
robot_benches!(chain12_benches, chain12, "chain12", Chain12, 12);

// `sin_cos` alone: `CALLS` calls on the pool's joint-1 angles.
fn angles() -> &'static [f64; CALLS] {
    let states = common::states::<6>(6);
    Box::leak(Box::new(std::array::from_fn(|i| states[i].q[0])))
}

#[library_benchmark]
#[bench::robodyn(robodyn::__private::sin_cos as fn(f64) -> (f64, f64), angles())]
#[bench::libm(libm::sincos as fn(f64) -> (f64, f64), angles())]
fn sin_cos(f: fn(f64) -> (f64, f64), angles: &'static [f64; CALLS]) {
    for &x in angles {
        black_box(f(black_box(x)));
    }
}

// The batched call a 6-joint generated function makes (all its angles at
// once): the trigonometric floor under the generated inverse dynamics.
fn joint_angles() -> &'static [[f64; 6]; CALLS] {
    let states = common::states::<6>(6);
    Box::leak(Box::new(std::array::from_fn(|i| std::array::from_fn(|j| states[i].q[j]))))
}

#[library_benchmark]
#[bench::robodyn(joint_angles())]
fn sin_cos_n6(angles: &'static [[f64; 6]; CALLS]) {
    for &x in angles {
        black_box(robodyn::__private::sin_cos_n(black_box(x)));
    }
}

library_benchmark_group!(name = trig; benchmarks = sin_cos, sin_cos_n6);

main!(library_benchmark_groups = seed_arm, puma560, panda_mdh, chain12, trig);

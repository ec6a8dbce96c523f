//! Generated functions and the generic solver never touch the heap: a
//! counting global allocator sees no allocation during the calls.

use robodyn::batch::Batch;
use robodyn::lanes::{F32x8, F64x4};
use robodyn::nalgebra::SVector;
use robodyn::{Dynamics, NewtonEuler, Real, ToolKinematics};
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

struct Counting;

thread_local! {
    // const-initialised: reading it never allocates.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.with(|c| c.set(c.get() + 1));
        // SAFETY: forwarded unchanged to the system allocator.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

#[robodyn::robot_dynamics("robots/puma560.yaml")]
struct Puma560;

#[robodyn::robot_dynamics("robots/chain12.yaml")]
struct Chain12;

/// Calls every dynamics function and returns how many allocations they made.
fn count<const N: usize>(robot: &impl Dynamics<N>) -> usize {
    let q = SVector::<f64, N>::repeat(0.4);
    let qd = SVector::<f64, N>::repeat(-0.7);
    let qdd = SVector::<f64, N>::repeat(1.1);
    let before = allocations();
    let mut sum = 0.0;
    for _ in 0..10 {
        sum += std::hint::black_box(robot.inverse_dynamics(&q, &qd, &qdd)).sum();
        sum += std::hint::black_box(robot.mass_matrix(&q)).sum();
        sum += std::hint::black_box(robot.coriolis(&q, &qd)).sum();
        sum += std::hint::black_box(robot.gravity(&q)).sum();
        sum += std::hint::black_box(robot.friction(&qd)).sum();
        sum += std::hint::black_box(robot.forward_dynamics(&q, &qd, &qdd)).sum();
        sum += std::hint::black_box(robot.mass_matrix_inverse(&q)).sum();
        let (by_q, by_qd) = robot.inverse_dynamics_derivatives(&q, &qd, &qdd);
        sum += std::hint::black_box(by_q).sum() + std::hint::black_box(by_qd).sum();
    }
    let made = allocations() - before;
    assert!(sum.is_finite());
    made
}

#[test]
fn dynamics_functions_do_not_allocate() {
    // The counter works: a Vec is seen.
    let before = allocations();
    let v = std::hint::black_box(vec![1u8; 16]);
    assert_eq!(allocations() - before, 1, "counting allocator is not counting");
    drop(v);

    assert_eq!(count(&Puma560), 0, "generated puma560");
    assert_eq!(count(&Chain12), 0, "generated chain12");
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/puma560.yaml");
    let generic = NewtonEuler::<6>::new(&robodyn::Robot::from_yaml_file(path).expect("loads"))
        .expect("6 joints");
    assert_eq!(count(&generic), 0, "generic NewtonEuler");
    // The generated kinematics too.
    let q = SVector::<f64, 6>::repeat(0.4);
    let before = allocations();
    let pose = std::hint::black_box(Puma560.tool_pose(&q));
    let jacobian = std::hint::black_box(Puma560.tool_jacobian(&q));
    let bias = std::hint::black_box(Puma560.tool_bias_acceleration(&q, &q));
    assert_eq!(allocations() - before, 0, "generated tool kinematics");
    assert!(pose
        .translation
        .vector
        .iter()
        .chain(jacobian.iter())
        .chain(bias.iter())
        .all(|x| x.is_finite()));

    // And every batch function, on every lane type, generated and generic.
    fn batch<const N: usize, S: Real, R: Dynamics<N, S>>(robot: &R, what: &str)
    where
        S::Lane: From<f32>,
    {
        let states = 37;
        let value = |x: f32| S::Lane::from(x);
        let q = vec![SVector::<S::Lane, N>::repeat(value(0.4)); states];
        let qd = vec![SVector::<S::Lane, N>::repeat(value(-0.7)); states];
        let qdd = vec![SVector::<S::Lane, N>::repeat(value(1.1)); states];
        let mut tau = vec![SVector::<S::Lane, N>::zeros(); states];
        let mut m = vec![robodyn::nalgebra::SMatrix::<S::Lane, N, N>::zeros(); states];
        let before = allocations();
        Batch::<S>::inverse_dynamics(robot, &q, &qd, &qdd, &mut tau).expect("lengths");
        Batch::<S>::mass_matrix(robot, &q, &mut m).expect("lengths");
        Batch::<S>::coriolis(robot, &q, &qd, &mut tau).expect("lengths");
        Batch::<S>::gravity(robot, &q, &mut tau).expect("lengths");
        assert_eq!(allocations() - before, 0, "{what}: batch on {}", std::any::type_name::<S>());
    }
    batch::<6, F64x4, _>(&Puma560, "generated puma560");
    batch::<6, F32x8, _>(&Puma560, "generated puma560");
    batch::<12, F64x4, _>(&Chain12, "generated chain12");
    batch::<6, F64x4, _>(&generic, "generic");
    batch::<6, F32x8, _>(&generic, "generic");
}

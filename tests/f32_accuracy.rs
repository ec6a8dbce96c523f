//! How accurate the `f32` dynamics are: generated code of every bundled
//! robot and the generic solver on random robots, in `f32`, against the same
//! functions in `f64` (and, for the PUMA 560 and the Panda, against the
//! reference data of Robotics Toolbox and Pinocchio). The error of a
//! function is the largest entry error over a batch of states relative to
//! the largest magnitude of that quantity over the batch; the bound is 1e-4.
//!
//! `cargo test --release --test f32_accuracy -- --nocapture` prints the
//! table README's "Embedding" section shows.

use robodyn::nalgebra::{SMatrix, SVector};
use robodyn::{Dynamics, NewtonEuler};
use robodyn_testkit::{robot, with_bundled_robots, Rng};
use serde_json::Value;

const BOUND: f64 = 1e-4;
const FUNCTIONS: [&str; 5] = ["inverse_dynamics", "mass_matrix", "coriolis", "gravity", "friction"];

/// The running worst error and scale of one quantity over a batch.
#[derive(Clone, Copy, Default)]
struct Worst {
    error: f64,
    scale: f64,
}

impl Worst {
    fn add<const R: usize, const C: usize>(
        &mut self,
        single: &SMatrix<f32, R, C>,
        double: &SMatrix<f64, R, C>,
    ) {
        for (s, d) in single.iter().zip(double.iter()) {
            assert!(s.is_finite(), "an f32 result is not finite");
            self.error = self.error.max((f64::from(*s) - d).abs());
            self.scale = self.scale.max(d.abs());
        }
    }

    fn relative(&self) -> f64 {
        if self.scale == 0.0 {
            self.error
        } else {
            self.error / self.scale
        }
    }
}

fn to_f32<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> SMatrix<f32, R, C> {
    m.map(|x| x as f32)
}

/// The five functions in `f32` against `f64` on `states` random states (the
/// `f64` run is fed the `f32` inputs widened, so only the arithmetic
/// differs).
fn relative_errors<const N: usize, R>(robot: &R, seed: u64, states: usize) -> [f64; 5]
where
    R: Dynamics<N, f32> + Dynamics<N, f64>,
{
    let mut rng = Rng::new(seed);
    let mut worst = [Worst::default(); 5];
    for _ in 0..states {
        let draw = |rng: &mut Rng, scale: f64| -> SVector<f64, N> {
            SVector::from_fn(|_, _| f64::from(rng.uniform(-scale, scale) as f32))
        };
        let (q, qd, qdd) =
            (draw(&mut rng, std::f64::consts::PI), draw(&mut rng, 3.0), draw(&mut rng, 10.0));
        let (q32, qd32, qdd32) = (to_f32(&q), to_f32(&qd), to_f32(&qdd));
        worst[0].add(
            &Dynamics::<N, f32>::inverse_dynamics(robot, &q32, &qd32, &qdd32),
            &Dynamics::<N, f64>::inverse_dynamics(robot, &q, &qd, &qdd),
        );
        worst[1].add(
            &Dynamics::<N, f32>::mass_matrix(robot, &q32),
            &Dynamics::<N, f64>::mass_matrix(robot, &q),
        );
        worst[2].add(
            &Dynamics::<N, f32>::coriolis(robot, &q32, &qd32),
            &Dynamics::<N, f64>::coriolis(robot, &q, &qd),
        );
        worst[3].add(
            &Dynamics::<N, f32>::gravity(robot, &q32),
            &Dynamics::<N, f64>::gravity(robot, &q),
        );
        worst[4].add(
            &Dynamics::<N, f32>::friction(robot, &qd32),
            &Dynamics::<N, f64>::friction(robot, &qd),
        );
    }
    worst.map(|w| w.relative())
}

fn report(what: &str, errors: &[f64; 5]) {
    let cells: Vec<String> = errors.iter().map(|e| format!("{e:.1e}")).collect();
    println!("| {what} | {} |", cells.join(" | "));
    for (function, error) in FUNCTIONS.iter().zip(errors) {
        assert!(*error < BOUND, "{what}: f32 {function} off by {error:e} (relative)");
    }
}

macro_rules! generated_f32 {
    ($($name:ident => $type:ident, $n:literal, $file:literal;)*) => {
        $(
            #[robodyn::robot_dynamics($file)]
            struct $type;
        )*

        #[test]
        fn generated_f32_against_f64() {
            println!("| robot (generated) | {} |", FUNCTIONS.join(" | "));
            $(
                report(stringify!($name), &relative_errors::<$n, _>(&$type, 0xf32, 1000));
            )*
        }
    };
}

with_bundled_robots!(generated_f32);

#[test]
fn generic_f32_on_random_robots_against_f64() {
    let mut rng = Rng::new(0x05ee_df32);
    println!("| random robot (generic) | {} |", FUNCTIONS.join(" | "));
    for index in 0..8 {
        let convention = if index % 2 == 0 {
            robodyn::Convention::Standard
        } else {
            robodyn::Convention::Modified
        };
        let yaml = rng.robot_yaml(&format!("random{index}"), convention, 6);
        let robot = robodyn::Robot::from_yaml_str(&yaml, "random.yaml").expect("random robot");
        let generic = NewtonEuler::<6>::new(&robot).expect("six joints");
        report(&format!("random{index}"), &relative_errors::<6, _>(&generic, index, 300));
    }
}

/// The reference data's states through generated `f32` code.
fn against_reference<const N: usize, R: Dynamics<N, f32>>(name: &str, robot: &R) -> [f64; 4] {
    let path = format!("{}/tests/data/reference/{name}.json", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let data: Value = serde_json::from_str(&text).expect("reference JSON");
    let vector =
        |v: &Value| -> SVector<f64, N> { SVector::from_fn(|i, _| v[i].as_f64().expect("number")) };
    let matrix = |v: &Value| -> SMatrix<f64, N, N> {
        SMatrix::from_fn(|i, j| v[i][j].as_f64().expect("number"))
    };
    let mut worst = [Worst::default(); 4];
    for state in data["states"].as_array().expect("states") {
        let (q, qd, qdd) = (vector(&state["q"]), vector(&state["qd"]), vector(&state["qdd"]));
        let (q, qd, qdd) = (to_f32(&q), to_f32(&qd), to_f32(&qdd));
        worst[0].add(&robot.inverse_dynamics(&q, &qd, &qdd), &vector(&state["tau"]));
        worst[1].add(&robot.mass_matrix(&q), &matrix(&state["M"]));
        worst[2].add(&robot.coriolis(&q, &qd), &vector(&state["V_rigid"]));
        worst[3].add(&robot.gravity(&q), &vector(&state["G"]));
    }
    worst.map(|w| w.relative())
}

#[test]
fn generated_f32_against_the_reference_data() {
    // The reference states are f64: rounding them to f32 is part of the
    // error here (a joint angle of 3 rad moves by up to 1.2e-7 rad).
    println!("| reference | inverse_dynamics | mass_matrix | coriolis (V) | gravity |");
    for (name, errors) in [
        ("puma560", against_reference::<6, _>("puma560", &Puma560)),
        ("panda_mdh", against_reference::<7, _>("panda_mdh", &PandaMdh)),
    ] {
        let cells: Vec<String> = errors.iter().map(|e| format!("{e:.1e}")).collect();
        println!("| {name} | {} |", cells.join(" | "));
        assert!(errors.iter().all(|e| *e < BOUND), "{name}: {errors:?}");
    }
    // The reference files are the robots' own.
    assert_eq!(robot("puma560").dof(), 6);
}

//! The table of generated functions: what each one is called, what it
//! reads, what it traces and what it returns. [`crate::GeneratedRobot`]
//! emits the table's rows in order, one `impl` block per trait; a new
//! function is a new row (and, if it traces something new, a new
//! [`Function`]). [`ALTERNATIVES`] lists the functions that are traced
//! and written the same way but not emitted: other algorithms for a row.

use crate::expr::Input;
use crate::trace::Function;

/// A trait of the `robodyn` crate that generated code implements, as
/// `impl runtime::Trait<N> for Robot`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Trait {
    /// `robodyn::Dynamics<N>`
    Dynamics,
    /// `robodyn::ToolKinematics<N>`
    ToolKinematics,
}

impl Trait {
    /// The trait's name in the `robodyn` crate.
    pub fn name(self) -> &'static str {
        match self {
            Trait::Dynamics => "Dynamics",
            Trait::ToolKinematics => "ToolKinematics",
        }
    }

    /// The name of the trait's number-type parameter (`S: robodyn::Real`),
    /// if it has one: its functions are emitted once, generic over it.
    pub fn scalar(self) -> Option<&'static str> {
        match self {
            Trait::Dynamics => Some(crate::SCALAR_PARAMETER),
            Trait::ToolKinematics => None,
        }
    }
}

/// One dimension of an output.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dim {
    /// the robot's number of joints `N`
    Joints,
    /// a size of its own (6 for a twist, 4 for a homogeneous transform)
    Fixed(usize),
}

impl Dim {
    /// The size for a robot with `joints` joints.
    pub fn size(self, joints: usize) -> usize {
        match self {
            Dim::Joints => joints,
            Dim::Fixed(size) => size,
        }
    }
}

/// What a generated function returns, and how the traced outputs map to it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// a vector, one traced output per entry
    Vector(Dim),
    /// a symmetric `N x N` matrix, traced in full, row-major; the upper
    /// triangle is bound to names once and mirrored
    Symmetric,
    /// a general `rows x columns` matrix, traced row-major
    Matrix(Dim, Dim),
    /// a rigid transform as an `Isometry3<f64>`, traced as its rotation
    /// matrix row-major and then its translation
    Pose,
    /// two general `rows x columns` matrices, traced one after the other,
    /// each row-major, returned as a pair
    MatrixPair(Dim, Dim),
}

/// One row of the table.
#[derive(Clone, Copy, Debug)]
pub struct FunctionSpec {
    /// the method's name in its trait
    pub name: &'static str,
    /// what it computes, opening its doc comment
    pub doc: &'static str,
    /// the trait it belongs to (for a row of [`ALTERNATIVES`], the trait
    /// whose methods it is written like: generic over the same number type)
    pub trait_: Trait,
    /// its parameters after `&self`, in order, each a `&SVector<f64, N>`
    pub inputs: &'static [Input],
    /// what to trace
    pub traced: Function,
    /// what it returns
    pub shape: Shape,
}

use Input::{Acceleration, Position, Torque, Velocity};

/// Every generated function, in the order the code lists them.
pub const FUNCTIONS: &[FunctionSpec] = &[
    FunctionSpec {
        name: "inverse_dynamics",
        doc: "`M(q) qdd + V(q, qd) + G(q) + friction(qd)`",
        trait_: Trait::Dynamics,
        inputs: &[Position, Velocity, Acceleration],
        traced: Function::InverseDynamics,
        shape: Shape::Vector(Dim::Joints),
    },
    FunctionSpec {
        name: "mass_matrix",
        doc: "Mass matrix `M(q)` (symmetric, reflected motor inertia included)",
        trait_: Trait::Dynamics,
        inputs: &[Position],
        traced: Function::MassMatrix,
        shape: Shape::Symmetric,
    },
    FunctionSpec {
        name: "coriolis",
        doc: "Coriolis and centrifugal torques `V(q, qd)`",
        trait_: Trait::Dynamics,
        inputs: &[Position, Velocity],
        traced: Function::Coriolis,
        shape: Shape::Vector(Dim::Joints),
    },
    FunctionSpec {
        name: "gravity",
        doc: "Gravity torques `G(q)`",
        trait_: Trait::Dynamics,
        inputs: &[Position],
        traced: Function::Gravity,
        shape: Shape::Vector(Dim::Joints),
    },
    FunctionSpec {
        name: "friction",
        doc: "Joint friction `viscous * qd + coulomb * sign(qd)`",
        trait_: Trait::Dynamics,
        inputs: &[Velocity],
        traced: Function::Friction,
        shape: Shape::Vector(Dim::Joints),
    },
    FunctionSpec {
        name: "forward_dynamics",
        doc: "Forward dynamics `qdd = M(q)^-1 (tau - V(q, qd) - G(q) - friction(qd))`",
        trait_: Trait::Dynamics,
        inputs: &[Position, Velocity, Torque],
        traced: Function::ForwardDynamics,
        shape: Shape::Vector(Dim::Joints),
    },
    FunctionSpec {
        name: "mass_matrix_inverse",
        doc: "The inverse mass matrix `M(q)^-1` (symmetric)",
        trait_: Trait::Dynamics,
        inputs: &[Position],
        traced: Function::MassMatrixInverse,
        shape: Shape::Symmetric,
    },
    FunctionSpec {
        name: "inverse_dynamics_derivatives",
        doc: "`(d tau / d q, d tau / d qd)` of the inverse dynamics (friction's sign taken as constant)",
        trait_: Trait::Dynamics,
        inputs: &[Position, Velocity, Acceleration],
        traced: Function::InverseDynamicsDerivatives,
        shape: Shape::MatrixPair(Dim::Joints, Dim::Joints),
    },
    FunctionSpec {
        name: "tool_pose",
        doc: "The tool frame in the world (the file's base and tool included)",
        trait_: Trait::ToolKinematics,
        inputs: &[Position],
        traced: Function::ToolPose,
        shape: Shape::Pose,
    },
    FunctionSpec {
        name: "tool_jacobian",
        doc: "The geometric Jacobian at the tool point (rows `vx vy vz wx wy wz`, world axes)",
        trait_: Trait::ToolKinematics,
        inputs: &[Position],
        traced: Function::ToolJacobian,
        shape: Shape::Matrix(Dim::Fixed(6), Dim::Joints),
    },
    FunctionSpec {
        name: "tool_bias_acceleration",
        doc: "`Jd(q, qd) qd`, the tool's acceleration at `qdd = 0` (world axes)",
        trait_: Trait::ToolKinematics,
        inputs: &[Position, Velocity],
        traced: Function::ToolBiasAcceleration,
        shape: Shape::Vector(Dim::Fixed(6)),
    },
];

/// Another algorithm for a row of [`FUNCTIONS`]: traced, counted and
/// written as a row would be, but emitted by no trait implementation, so
/// that the choice of the emitted one can be checked on any robot
/// ([`crate::alternatives`]).
#[derive(Clone, Copy, Debug)]
pub struct AlternativeSpec {
    /// the function, as a row of [`FUNCTIONS`]
    pub function: FunctionSpec,
    /// what it is, in words (`robodyn generate --stats` prints it)
    pub description: &'static str,
    /// the name of the row of [`FUNCTIONS`] that computes the same
    pub emitted_instead: &'static str,
}

/// Every algorithm traced for comparison and not emitted.
pub const ALTERNATIVES: &[AlternativeSpec] = &[AlternativeSpec {
    function: FunctionSpec {
        name: "forward_dynamics_by_articulated_bodies",
        doc: "Forward dynamics `qdd = M(q)^-1 (tau - V(q, qd) - G(q) - friction(qd))` by the \
              articulated-body algorithm (not emitted: `forward_dynamics` is)",
        trait_: Trait::Dynamics,
        inputs: &[Position, Velocity, Torque],
        traced: Function::ForwardDynamicsByArticulatedBodies,
        shape: Shape::Vector(Dim::Joints),
    },
    description: "forward dynamics by the articulated-body algorithm",
    emitted_instead: "forward_dynamics",
}];

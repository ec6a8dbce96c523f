//! # robodyn-codegen
//!
//! Dynamics code specialised to one robot, from its robot file. The pipeline,
//! one module each:
//!
//! 1. description -> model: `robodyn_core`'s loader and
//!    [`BodyChain`];
//! 2. symbolic trace ([`trace`]): the generic Newton–Euler and
//!    composite-rigid-body algorithms of `robodyn_core`, run on the symbolic
//!    scalar [`expr::Sym`];
//! 3. simplify ([`expr`]): done while the graph is built — constants folded,
//!    zeros and ones eliminated, like terms collected, `cos² + sin² = 1`,
//!    one `sin_cos` per joint angle, shared
//!    subexpressions by hash-consing; then, on the finished trace
//!    ([`linear`]), single-use sums flattened into linear combinations whose
//!    like terms, common factors and rotation identities are collected;
//! 4. emit ([`emit`], [`generate`]): flat, `no_std`, allocation-free Rust,
//!    one function per row of the table [`functions::FUNCTIONS`]
//!    (`inverse_dynamics`, `mass_matrix`, `coriolis`, `gravity` and
//!    `friction`, implementing `robodyn::Dynamics<N>`; `tool_pose`,
//!    `tool_jacobian` and `tool_bias_acceleration`, implementing
//!    `robodyn::ToolKinematics<N>`), its operation counts taken as it is
//!    written.
//!
//! Both [`linear`] and [`emit`] read use counts from one pass ([`usage`]).
//!
//! The proc-macro `#[robot_dynamics]` (crate `robodyn-macros`) and the
//! `robodyn generate` command are thin layers over [`GeneratedRobot`] and
//! [`generate`]; a build script can call [`generate`] directly.
// No panics in library code: an index, `unwrap`, `expect` or `panic!` is
// rewritten so that it cannot fail, or allowed locally with the reason it
// cannot. Tests and benchmarks may still use them.
#![cfg_attr(
    not(test),
    deny(clippy::unwrap_used, clippy::expect_used, clippy::panic, clippy::indexing_slicing)
)]

pub mod emit;
pub mod expr;
pub mod functions;
pub mod linear;
pub mod stats;
pub mod trace;
pub mod usage;

use emit::{emit_body, parameter_name, EmittedBody, Number, Outputs};
use functions::{FunctionSpec, Shape, Trait, FUNCTIONS};
use robodyn_core::body::BodyChain;
use robodyn_core::loader::urdf;
pub use robodyn_core::loader::urdf::UrdfOptions;
use robodyn_core::loader::RobotFormat;
use robodyn_core::{LoadError, MassMatrixDefect, Robot};
use stats::OpCounts;
use std::path::Path;
use trace::{trace_function, Traced};

/// The path generated code names the `robodyn` crate by, unless told
/// otherwise ([`GeneratedRobot::with_runtime_path`]).
pub const DEFAULT_RUNTIME_PATH: &str = "::robodyn";

/// Why code could not be generated.
#[derive(Debug, Clone, PartialEq)]
pub enum GenerateError {
    /// the robot file could not be read or is invalid
    Load(LoadError),
    /// a generated function would need a constant that is not a finite
    /// number: forward dynamics and `M⁻¹` of a singular mass matrix (a
    /// joint that moves no mass and no motor inertia, or only what the
    /// joints after it can move back), or values too large for `f64`
    NotFinite {
        /// the robot's name
        robot: String,
        /// its file, as named by the caller
        source: String,
        /// the function: `forward_dynamics`, `mass_matrix_inverse`, ...
        function: &'static str,
        /// the joint that makes `M(q = 0)` singular, when one does
        singular_joint: Option<SingularJoint>,
    },
    /// a function generic over the number type would need a constant that
    /// `f32` cannot hold (beyond ±`f32::MAX`, 3.4e38): its `f32` results
    /// would be infinite or NaN. A robot file's values, each within
    /// ±[`MAX_MAGNITUDE`](robodyn_core::model::MAX_MAGNITUDE), keep clear
    /// of it; a [`Robot`] built in code may not.
    BeyondF32 {
        /// the robot's name
        robot: String,
        /// its file, as named by the caller
        source: String,
        /// the function: `inverse_dynamics`, `mass_matrix`, ...
        function: &'static str,
        /// the first such constant, in the order the function needs them
        constant: f64,
    },
    /// more joints than [`MAX_GENERATED_JOINTS`]
    TooManyJoints {
        /// the robot's name
        robot: String,
        /// its file, as named by the caller
        source: String,
        /// its joints
        joints: usize,
    },
    /// the generated text did not parse as Rust (a bug in the generator)
    Internal(String),
}

/// The joint of [`GenerateError::NotFinite`] that makes the mass matrix
/// singular.
#[derive(Debug, Clone, PartialEq)]
pub struct SingularJoint {
    /// 1-based
    pub joint: usize,
    /// as the robot file names it
    pub name: String,
    /// what is wrong with it
    pub defect: MassMatrixDefect,
}

/// The most joints code is generated for. The generated derivatives grow as
/// N³ (3.5 MB of Rust at 32 joints, 17 MB and 10 s at 64, out of memory
/// beyond 100); the generic solver ([`robodyn_core::NewtonEuler`]) takes
/// any number.
pub const MAX_GENERATED_JOINTS: usize = 32;

impl std::fmt::Display for GenerateError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            GenerateError::Load(e) => write!(f, "{e}"),
            GenerateError::NotFinite { robot, source, function, singular_joint } => {
                write!(f, "{source}: cannot generate `{function}` of `{robot}`: ")?;
                match singular_joint {
                    Some(SingularJoint { joint, name, defect }) => write!(
                        f,
                        "its mass matrix is singular (at q = 0 joint {joint} ({name}) {}), so \
                         forward dynamics and M⁻¹ do not exist; {}",
                        defect.what_the_joint_does(),
                        defect.remedy()
                    ),
                    None => write!(
                        f,
                        "one of its constants is not a finite number: its mass matrix is \
                         singular, or the robot file's values are too large for f64"
                    ),
                }
            }
            GenerateError::BeyondF32 { robot, source, function, constant } => write!(
                f,
                "{source}: cannot generate `{function}` of `{robot}`: it needs the constant {}, \
                 beyond f32's range (±3.4e38), and the generated functions run on f32 too: \
                 give the robot smaller values (a robot file keeps each within ±{:e})",
                robodyn_core::readable::Readable(*constant),
                robodyn_core::model::MAX_MAGNITUDE
            ),
            GenerateError::TooManyJoints { robot, source, joints } => write!(
                f,
                "{source}: `{robot}` has {joints} joints; robodyn generates code for at most \
                 {MAX_GENERATED_JOINTS} (the generated derivatives grow as N³): use the generic \
                 solver, `robodyn::NewtonEuler`, for longer chains"
            ),
            GenerateError::Internal(e) => write!(f, "robodyn-codegen produced invalid Rust: {e}"),
        }
    }
}

impl std::error::Error for GenerateError {}

impl From<LoadError> for GenerateError {
    fn from(e: LoadError) -> Self {
        GenerateError::Load(e)
    }
}

/// One generated function: its Rust text and its cost.
#[derive(Clone, Debug)]
pub struct GeneratedFunction {
    /// its name in [`functions::FUNCTIONS`]: `inverse_dynamics`, `mass_matrix`, ...
    pub name: &'static str,
    /// the trait it is a method of
    pub trait_: Trait,
    /// the whole `fn` item, doc comment included
    pub code: String,
    /// arithmetic in `code`
    pub counts: OpCounts,
}

/// The generated dynamics of one robot.
#[derive(Clone, Debug)]
pub struct GeneratedRobot {
    /// the robot's `name`
    pub robot: String,
    /// number of joints
    pub dof: usize,
    /// the file it came from, as named by the caller
    pub source: String,
    /// the path the code names the `robodyn` crate by
    pub runtime_path: String,
    /// one per row of [`functions::FUNCTIONS`], in its order
    pub functions: Vec<GeneratedFunction>,
}

impl GeneratedRobot {
    /// Generates the functions of [`functions::FUNCTIONS`] for `robot`,
    /// whose file is `source`, naming the runtime crate `::robodyn`; an
    /// error when one of them would need a constant that is not a finite
    /// number ([`GenerateError::NotFinite`]).
    pub fn new(robot: &Robot, source: &str) -> Result<Self, GenerateError> {
        Self::with_runtime_path(robot, source, DEFAULT_RUNTIME_PATH)
    }

    /// [`new`](Self::new) for code that names the `robodyn` crate
    /// `runtime_path` (a Rust path: `::my_robodyn` when the dependency is
    /// renamed, `crate::reexported` for a re-export).
    pub fn with_runtime_path(
        robot: &Robot,
        source: &str,
        runtime_path: &str,
    ) -> Result<Self, GenerateError> {
        let chain = BodyChain::from_robot(robot);
        if chain.bodies.len() > MAX_GENERATED_JOINTS {
            return Err(GenerateError::TooManyJoints {
                robot: robot.name.clone(),
                source: source.to_string(),
                joints: chain.bodies.len(),
            });
        }
        let context =
            Context { robot: &robot.name, source, dof: chain.bodies.len(), runtime: runtime_path };
        let functions = FUNCTIONS
            .iter()
            .map(|spec| {
                let traced = trace_function(&chain, spec.traced);
                let constants = reachable_constants(&traced);
                if constants.iter().any(|c| !c.is_finite()) {
                    let defect = robodyn_core::DynamicNewtonEuler::new(robot).mass_matrix_defect();
                    let singular_joint = defect.and_then(|defect| {
                        let joint = defect.joint()?;
                        let name = robot.joint_names.get(joint).cloned().unwrap_or_default();
                        Some(SingularJoint { joint: joint + 1, name, defect })
                    });
                    return Err(GenerateError::NotFinite {
                        robot: robot.name.clone(),
                        source: source.to_string(),
                        function: spec.name,
                        singular_joint,
                    });
                }
                let generic = spec.trait_.scalar().is_some();
                let beyond_f32 = constants.into_iter().find(|c| (*c as f32).is_infinite());
                if let (true, Some(constant)) = (generic, beyond_f32) {
                    return Err(GenerateError::BeyondF32 {
                        robot: robot.name.clone(),
                        source: source.to_string(),
                        function: spec.name,
                        constant,
                    });
                }
                Ok(emit_function(spec, &traced, &context))
            })
            .collect::<Result<_, _>>()?;
        Ok(GeneratedRobot {
            robot: robot.name.clone(),
            dof: context.dof,
            source: source.to_string(),
            runtime_path: runtime_path.to_string(),
            functions,
        })
    }

    /// The traits the functions implement, each once, in table order.
    fn traits(&self) -> Vec<Trait> {
        let mut traits = Vec::new();
        for f in &self.functions {
            if !traits.contains(&f.trait_) {
                traits.push(f.trait_);
            }
        }
        traits
    }

    /// `impl RUNTIME::Dynamics<N> for TYPE { ... }` (one `impl` per trait)
    /// and the inherent `DOF` and `NAME` constants, unformatted.
    pub fn impl_items(&self, type_name: &str) -> String {
        let mut code = format!(
            "impl {type_name} {{\n\
             /// Number of joints of `{robot}`.\n\
             pub const DOF: usize = {dof};\n\
             /// The robot's name in `{source}`.\n\
             pub const NAME: &'static str = \"{robot}\";\n}}\n",
            robot = self.robot,
            dof = self.dof,
            source = self.source
        );
        for trait_ in self.traits() {
            let runtime = &self.runtime_path;
            let trait_path = format!("{runtime}::{}", trait_.name());
            code.push_str(&impl_header(trait_, &trait_path, self.dof, runtime, type_name));
            for f in self.functions.iter().filter(|f| f.trait_ == trait_) {
                code.push_str(&f.code);
            }
            code.push_str("}\n");
        }
        code
    }

    /// A whole source file: a unit struct named after the robot and its
    /// implementation, formatted.
    #[cfg(feature = "format")]
    pub fn file(&self) -> Result<String, GenerateError> {
        let type_name = type_name(&self.robot);
        let crate_name = self.runtime_path.trim_start_matches("::");
        let traits: Vec<String> =
            self.traits().iter().map(|t| format!("[`{crate_name}::{}`]", t.name())).collect();
        let code = format!(
            "/// The `{robot}` robot: implements {traits} with code specialised to `{source}`.\n\
             #[derive(Clone, Copy, Debug, Default)]\npub struct {type_name};\n\n{}",
            self.impl_items(&type_name),
            robot = self.robot,
            traits = traits.join(" and "),
            source = self.source,
        );
        // Plain comments (not `//!`) so that the file can be `include!`d.
        Ok(format!(
            "// Dynamics of `{robot}`, generated by robodyn-codegen from `{source}`.\n\
             // Do not edit: regenerate with `robodyn generate {source}`.\n\n{}",
            format_code(&code)?,
            robot = self.robot,
            source = self.source,
        ))
    }
}

/// `impl<S: RUNTIME::Real> TRAIT_PATH<N, S> for TYPE_NAME {` (without the
/// number type for a trait of `f64` alone, as `trait_` has it), lints of
/// generated code allowed, up to the opening brace and its newline.
fn impl_header(
    trait_: Trait,
    trait_path: &str,
    dof: usize,
    runtime: &str,
    type_name: &str,
) -> String {
    let (generics, scalar) = match trait_.scalar() {
        Some(s) => (format!("<{s}: {runtime}::Real>"), format!(", {s}")),
        None => (String::new(), String::new()),
    };
    format!(
        "#[allow(clippy::all, clippy::pedantic, unused_parens)]\n\
         impl{generics} {trait_path}<{dof}{scalar}> for {type_name} {{\n"
    )
}

/// What every generated function's text needs besides its own row.
struct Context<'a> {
    robot: &'a str,
    source: &'a str,
    dof: usize,
    /// the path of the `robodyn` crate
    runtime: &'a str,
}

impl Context<'_> {
    /// `RUNTIME::__private::SVector<ENTRY, LEN>`
    fn vector_type(&self, entry: &str, len: usize) -> String {
        format!("{}::__private::SVector<{entry}, {len}>", self.runtime)
    }

    /// `RUNTIME::__private::SMatrix<ENTRY, ROWS, COLUMNS>`
    fn matrix_type(&self, entry: &str, rows: usize, columns: usize) -> String {
        format!("{}::__private::SMatrix<{entry}, {rows}, {columns}>", self.runtime)
    }
}

/// The constants the outputs of `traced` need, in graph order: each must be
/// a finite number (one that is not has no Rust literal, and would make
/// every result NaN), and in a function generic over the number type one
/// that `f32` holds.
fn reachable_constants(traced: &Traced) -> Vec<f64> {
    let usage = usage::Usage::of(&traced.graph, &traced.outputs);
    let nodes = traced.graph.nodes().iter().zip(usage.reachable);
    nodes
        .filter_map(|(node, reachable)| match node {
            expr::Node::Constant(bits) if reachable => Some(f64::from_bits(*bits)),
            _ => None,
        })
        .collect()
}

/// The `fn` item of one row of the table, from its trace.
fn emit_function(spec: &FunctionSpec, traced: &Traced, context: &Context<'_>) -> GeneratedFunction {
    let (n, runtime) = (context.dof, context.runtime);
    let (graph, outputs) = (&traced.graph, &traced.outputs[..]);
    let (number, entry) = match spec.trait_.scalar() {
        Some(scalar) => (Number::Generic(scalar), scalar),
        None => (Number::F64, "f64"),
    };
    let (body, returns, result) = match spec.shape {
        Shape::Vector(len) => {
            let body = emit_body(graph, outputs, Outputs::Inline, runtime, number);
            let result = format!("{runtime}::__private::vector([{}])", body.outputs.join(", "));
            (body, context.vector_type(entry, len.size(n)), result)
        }
        Shape::Symmetric => {
            // The upper triangle of the row-major trace, row by row: row `i`
            // starts at `i n - i (i - 1) / 2`.
            let upper = |i: usize, j: usize| i * (2 * n + 1 - i) / 2 + (j - i);
            let mut entries = Vec::new();
            let mut names = Vec::new();
            // `max(1)`: `chunks` takes no 0, and with no joint there is no entry.
            for (i, row) in outputs.chunks(n.max(1)).enumerate() {
                for (j, &node) in row.iter().enumerate().skip(i) {
                    entries.push(node);
                    names.push(format!("m{i}_{j}"));
                }
            }
            let body = emit_body(graph, &entries, Outputs::Bound(&names), runtime, number);
            let result = matrix_literal(runtime, n, n, |i, j| {
                output_entry(&body, upper(i.min(j), i.max(j)))
            });
            (body, context.matrix_type(entry, n, n), result)
        }
        Shape::Matrix(rows, columns) => {
            let (rows, columns) = (rows.size(n), columns.size(n));
            let body = emit_body(graph, outputs, Outputs::Inline, runtime, number);
            let result =
                matrix_literal(runtime, rows, columns, |i, j| output_entry(&body, i * columns + j));
            (body, context.matrix_type(entry, rows, columns), result)
        }
        Shape::MatrixPair(rows, columns) => {
            let (rows, columns) = (rows.size(n), columns.size(n));
            let body = emit_body(graph, outputs, Outputs::Inline, runtime, number);
            let half = rows * columns;
            let matrix = |first: usize| {
                matrix_literal(runtime, rows, columns, |i, j| {
                    output_entry(&body, first + i * columns + j)
                })
            };
            let result = format!("({}, {})", matrix(0), matrix(half));
            let returns = context.matrix_type(entry, rows, columns);
            (body, format!("({returns}, {returns})"), result)
        }
        Shape::Pose => {
            let body = emit_body(graph, outputs, Outputs::Inline, runtime, number);
            let rotation = matrix_literal(runtime, 3, 3, |i, j| output_entry(&body, i * 3 + j));
            let translation: Vec<&str> = (9..12).map(|k| output_entry(&body, k)).collect();
            let result = format!(
                "{runtime}::__private::isometry({rotation}, {runtime}::__private::vector([{}]))",
                translation.join(", ")
            );
            (body, format!("{runtime}::__private::Isometry3<f64>"), result)
        }
    };
    let counts = body.counts;
    let parameters: String = spec
        .inputs
        .iter()
        .map(|&input| format!(", {}: &{}", parameter_name(input), context.vector_type(entry, n)))
        .collect();
    let reads: String =
        spec.inputs.iter().map(|&input| read_input(input, n, &body, runtime)).collect();
    let code = format!(
        "/// {doc} of `{robot}` (`{source}`), {n} joints, generated by robodyn-codegen:\n\
         /// {add} additions, {mul} multiplications, {divisions}the sine and cosine of {trig} angle{plural} ({total} operations).\n\
         #[inline]\nfn {name}(&self{parameters}) -> {returns} {{\n{reads}{statements}{result}\n}}\n",
        doc = spec.doc,
        robot = context.robot,
        source = context.source,
        add = counts.add,
        mul = counts.mul,
        divisions = match counts.div {
            0 => String::new(),
            1 => "1 division, ".to_string(),
            d => format!("{d} divisions, "),
        },
        trig = counts.trig,
        plural = if counts.trig == 1 { "" } else { "s" },
        total = counts.total(),
        name = spec.name,
        statements = body.statements,
    );
    GeneratedFunction { name: spec.name, trait_: spec.trait_, code, counts }
}

/// Output entry `index` of a body, row-major. Each row's trace has exactly
/// the entries of its shape, so the entry is there; were it not (a bug in
/// the generator), the code would not compile, and say why.
fn output_entry(body: &EmittedBody, index: usize) -> &str {
    body.outputs.get(index).map_or(
        "compile_error!(\"robodyn-codegen: a traced output is missing (a bug in the generator)\")",
        String::as_str,
    )
}

/// `RUNTIME::__private::matrix([[column 0], ...])` with `entry(i, j)` at
/// row `i`, column `j` (nalgebra stores columns).
fn matrix_literal<'a>(
    runtime: &str,
    rows: usize,
    columns: usize,
    entry: impl Fn(usize, usize) -> &'a str,
) -> String {
    let columns: Vec<String> = (0..columns)
        .map(|j| format!("[{}]", (0..rows).map(|i| entry(i, j)).collect::<Vec<_>>().join(", ")))
        .collect();
    format!("{runtime}::__private::matrix([{}])", columns.join(", "))
}

/// `let [q0, _q1, ...] = RUNTIME::__private::entries(q);`, the inputs the
/// body does not read prefixed by `_`.
fn read_input(input: expr::Input, n: usize, body: &EmittedBody, runtime: &str) -> String {
    let names: Vec<String> = (0..n)
        .map(|i| {
            let unused = if body.inputs.contains(&(input, i)) { "" } else { "_" };
            format!("{unused}{}", emit::input_name(input, i))
        })
        .collect();
    format!(
        "let [{}] = {runtime}::__private::entries({});\n",
        names.join(", "),
        parameter_name(input)
    )
}

/// Another algorithm for one of the generated functions, traced, counted
/// and written as if emitted, so that the choice of the emitted one can be
/// checked on any robot (`robodyn generate --stats` lists the counts) and
/// timed (`benches/articulated_body/` compiles the code through
/// [`alternatives_impl`]). One per row of [`functions::ALTERNATIVES`].
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Alternative {
    /// what it is called in the listing (a key), and the method's name
    pub name: &'static str,
    /// what it is, in words
    pub description: &'static str,
    /// the generated function it computes too
    pub emitted_instead: &'static str,
    /// its operations, as in `code`
    pub counts: OpCounts,
    /// the whole `fn` item, doc comment included, as
    /// [`GeneratedFunction::code`] would have it: generic over
    /// `S: robodyn::Real` like the methods of `robodyn::Dynamics<N, S>`,
    /// naming the runtime crate `::robodyn`
    pub code: String,
}

/// The algorithms not emitted, for `robot` whose file is `source` (named
/// in the doc comments): forward dynamics by the articulated-body
/// algorithm, against the mass matrix and `L D L^T` solve that
/// `forward_dynamics` emits.
pub fn alternatives(robot: &Robot, source: &str) -> Vec<Alternative> {
    let chain = BodyChain::from_robot(robot);
    let context = Context {
        robot: &robot.name,
        source,
        dof: chain.bodies.len(),
        runtime: DEFAULT_RUNTIME_PATH,
    };
    functions::ALTERNATIVES
        .iter()
        .map(|alternative| {
            let spec = &alternative.function;
            let f = emit_function(spec, &trace_function(&chain, spec.traced), &context);
            Alternative {
                name: spec.name,
                description: alternative.description,
                emitted_instead: alternative.emitted_instead,
                counts: f.counts,
                code: f.code,
            }
        })
        .collect()
}

/// The [`alternatives`] of `robot` (file `source`) as methods of a trait
/// that the caller defines, for a benchmark or a test that runs them
/// beside the emitted code: `impl<S: ::robodyn::Real> TRAIT_PATH<N, S> for
/// TYPE_NAME { ... }`, unformatted, with the `fn` item of every
/// alternative. The trait takes the joint count and the number type as
/// `robodyn::Dynamics<N, S>` does and has one method per alternative,
/// named as it is, with the signature of the emitted function it stands
/// for:
///
/// ```text
/// pub trait ArticulatedBodies<const N: usize, S: robodyn::Real = f64> {
///     fn forward_dynamics_by_articulated_bodies(
///         &self,
///         q: &SVector<S, N>,
///         qd: &SVector<S, N>,
///         tau: &SVector<S, N>,
///     ) -> SVector<S, N>;
/// }
/// ```
pub fn alternatives_impl(robot: &Robot, source: &str, trait_path: &str, type_name: &str) -> String {
    let alternatives = alternatives(robot, source);
    let dof = BodyChain::from_robot(robot).bodies.len();
    // Every alternative is written like a method of `Dynamics` (tested).
    let mut code = impl_header(Trait::Dynamics, trait_path, dof, DEFAULT_RUNTIME_PATH, type_name);
    for alternative in &alternatives {
        code.push_str(&alternative.code);
    }
    code.push_str("}\n");
    code
}

/// `puma560` -> `Puma560`, `seed_arm` -> `SeedArm`; `s` -> `SRobot` and
/// `self` -> `SelfRobot`, since `S` is the generated impls' number type
/// parameter ([`SCALAR_PARAMETER`]) and `Self` a keyword.
pub fn type_name(robot: &str) -> String {
    let name = camel_case(robot);
    if name == SCALAR_PARAMETER || name == "Self" {
        name + "Robot"
    } else {
        name
    }
}

/// The name of the number type parameter of the generated impls
/// (`impl<S: Real> Dynamics<N, S> for ...`): no robot type may be named so.
pub const SCALAR_PARAMETER: &str = "S";

/// `seed_arm` -> `SeedArm`.
fn camel_case(robot: &str) -> String {
    robot
        .split('_')
        .filter(|part| !part.is_empty())
        .map(|part| {
            let mut chars = part.chars();
            match chars.next() {
                Some(first) => first.to_ascii_uppercase().to_string() + chars.as_str(),
                None => String::new(),
            }
        })
        .collect()
}

/// Parses and pretty-prints Rust source.
#[cfg(feature = "format")]
pub fn format_code(code: &str) -> Result<String, GenerateError> {
    let file = syn::parse_file(code).map_err(|e| GenerateError::Internal(e.to_string()))?;
    Ok(prettyplease::unparse(&file))
}

/// Loads the robot file at `path`, naming it `name_for_errors` in messages
/// (the macro passes the path as the user wrote it). The format goes by the
/// extension: `.urdf`, or `.yaml` / `.yml`.
pub fn load(path: &Path, name_for_errors: &str) -> Result<Robot, GenerateError> {
    load_with(path, name_for_errors, &UrdfOptions::default())
}

/// [`load`] with the options of a URDF (tip, tool, gravity, non-physical
/// inertias); giving any of them for a YAML file is an error, since a D-H
/// table is already one chain.
pub fn load_with(
    path: &Path,
    name_for_errors: &str,
    options: &UrdfOptions,
) -> Result<Robot, GenerateError> {
    let format = RobotFormat::of(path).map_err(|e| {
        GenerateError::Load(LoadError::nowhere(name_for_errors, e.message().to_string()))
    })?;
    // The loaders' own read: the size limit, and an invalid byte located.
    let text = robodyn_core::loader::read_text_file(path, name_for_errors)?;
    match format {
        RobotFormat::Urdf => Ok(urdf::load(&text, name_for_errors, options)?.robot),
        RobotFormat::Yaml if *options != UrdfOptions::default() => {
            Err(GenerateError::Load(LoadError::nowhere(
                name_for_errors,
                "tip, tool, gravity and accept_nonphysical_inertia apply to URDF files only (a \
                 YAML robot file is one chain and gives its own gravity)"
                    .to_string(),
            )))
        }
        RobotFormat::Yaml => Ok(Robot::from_yaml_str(&text, name_for_errors)?),
    }
}

/// Formatted code for the robot file at `path` (`.yaml`, `.yml` or
/// `.urdf`): a unit struct named after the robot (`puma560` -> `Puma560`)
/// implementing `robodyn::Dynamics<N>`. The output compiles against
/// `robodyn` with `default-features = false`.
#[cfg(feature = "format")]
pub fn generate(path: impl AsRef<Path>) -> Result<String, GenerateError> {
    generate_with(path, &UrdfOptions::default())
}

/// [`generate`] with a URDF's options ([`load_with`]).
#[cfg(feature = "format")]
pub fn generate_with(
    path: impl AsRef<Path>,
    options: &UrdfOptions,
) -> Result<String, GenerateError> {
    let path = path.as_ref();
    let name = path.display().to_string();
    let robot = load_with(path, &name, options)?;
    GeneratedRobot::new(&robot, &name)?.file()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::{trace, Input, Sym};
    use crate::functions::Dim;

    /// `alternatives_impl` writes one `impl` for a trait like `Dynamics`.
    #[test]
    fn alternatives_are_written_like_dynamics() {
        assert!(functions::ALTERNATIVES.iter().all(|a| a.function.trait_ == Trait::Dynamics));
        let names: Vec<&str> = FUNCTIONS.iter().map(|f| f.name).collect();
        for a in functions::ALTERNATIVES {
            assert!(names.contains(&a.emitted_instead), "{}", a.emitted_instead);
            assert!(!names.contains(&a.function.name), "{}", a.function.name);
        }
    }

    /// A general matrix (as a Jacobian will be): row-major trace, the
    /// column-major `matrix` literal of its transpose's rows.
    #[test]
    fn general_matrix_is_written_by_columns() {
        let (graph, outputs) = trace(|| {
            let q: Vec<Sym> = (0..3).map(|i| Sym::variable(Input::Position, i)).collect();
            let rows = [[q[0], q[1], q[2]], [q[0] * q[1], q[1] * q[2], q[0] * q[2]]];
            rows.iter().flatten().map(|s| s.0).collect::<Vec<_>>()
        });
        let spec = FunctionSpec {
            name: "two_by_joints",
            doc: "A test matrix",
            trait_: Trait::ToolKinematics,
            inputs: &[Input::Position],
            traced: trace::Function::Gravity,
            shape: Shape::Matrix(Dim::Fixed(2), Dim::Joints),
        };
        let context = Context { robot: "test", source: "test.yaml", dof: 3, runtime: "::rt" };
        let f = emit_function(&spec, &Traced { graph, outputs }, &context);
        assert!(f.code.contains("fn two_by_joints(&self, q: &::rt::__private::SVector<f64, 3>) -> ::rt::__private::SMatrix<f64, 2, 3> {"), "{}", f.code);
        assert!(
            f.code
                .contains("::rt::__private::matrix([[q0, q0 * q1], [q1, q1 * q2], [q2, q0 * q2]])"),
            "{}",
            f.code
        );
        assert_eq!((f.counts.add, f.counts.mul), (0, 3));
    }
}

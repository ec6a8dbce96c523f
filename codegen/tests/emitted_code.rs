//! What the emitted text says about itself: the operation counts in its doc
//! comments and stats are the operations written in it, and it names the
//! runtime crate by the path it was given.

use robodyn_codegen::GeneratedRobot;
use robodyn_core::Robot;

/// Every robot in `robots/`, and `frictions`.
fn robots() -> Vec<(String, Robot)> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots");
    let mut robots: Vec<(String, Robot)> = std::fs::read_dir(dir)
        .expect("robots/ is readable")
        .map(|entry| entry.expect("directory entry").path())
        .filter(|path| path.extension().is_some_and(|e| e == "yaml"))
        .map(|path| {
            let robot = Robot::from_yaml_file(&path).expect("robot loads");
            (path.display().to_string(), robot)
        })
        .collect();
    assert!(robots.len() >= 5, "robots/ has {} robot files", robots.len());
    robots.push(("frictions".into(), frictions()));
    robots
}

/// Three joints: viscous friction only, Coulomb only, both.
fn frictions() -> Robot {
    let joint = |friction: &str| {
        format!(
            "  - {{type: revolute, a: 0.3, alpha: pi/2, d: 0.1, friction: {friction},\n\
             \x20    link: {{mass: 1.0, com: [0.1, 0, 0], inertia: {{xx: 0.01, yy: 0.01, zz: 0.01}}}}}}\n"
        )
    };
    let yaml = format!(
        "name: frictions\nconvention: standard\ngravity: [0, 0, -9.81]\njoints:\n{}{}{}",
        joint("{viscous: 0.5, coulomb: 0}"),
        joint("{viscous: 0, coulomb: 1.5}"),
        joint("{viscous: 0.25, coulomb: 2.0}"),
    );
    Robot::from_yaml_str(&yaml, "frictions.yaml").expect("frictions loads")
}

/// Additions, multiplications, divisions and `sin_cos` lanes written in a
/// function's code (unformatted: binary operators between spaces, one
/// statement a line).
fn written_operations(code: &str) -> (usize, usize, usize, usize) {
    let body: Vec<&str> = code
        .lines()
        .map(str::trim)
        .filter(|line| !line.starts_with("///") && !line.starts_with("#["))
        .collect();
    let count =
        |pattern: &str| body.iter().map(|line| line.matches(pattern).count()).sum::<usize>();
    // `sign(x)` is the difference of two comparisons: `__private::sign(x)`
    // in `f64` code, `x.sign()` in code generic over the number type.
    // `S::plus_product(a, x, y)` is `a + x * y`: a sum and a product, as
    // are `minus_product`, `product_plus` and `product_minus`.
    let fused = ["plus_product(", "minus_product(", "product_plus(", "product_minus("]
        .iter()
        .map(|f| count(&format!("::{f}")))
        .sum::<usize>();
    let additions =
        count(" + ") + count(" - ") + count("__private::sign(") + count(".sign()") + fused;
    let mut angles = count("__private::sin_cos(") + count("S::sin_cos(");
    for line in &body {
        let call = line.split_once("__private::sin_cos_n([").or(line.split_once("S::sin_cos_n(["));
        if let Some((_, rest)) = call {
            let arguments = rest.split_once("])").expect("sin_cos_n arguments close").0;
            angles += arguments.split(", ").count();
        }
    }
    (additions, count(" * ") + fused, count(" / "), angles)
}

#[test]
fn counts_are_the_operations_written() {
    for (file, robot) in robots() {
        let generated = GeneratedRobot::new(&robot, &file).expect("generates");
        assert_eq!(
            generated.functions.len(),
            robodyn_codegen::functions::FUNCTIONS.len(),
            "{file}"
        );
        for f in &generated.functions {
            let c = f.counts;
            let (add, mul, div, trig) = written_operations(&f.code);
            assert_eq!((c.add, c.mul, c.div, c.trig), (add, mul, div, trig), "{file}: {}", f.name);
            let divisions = match c.div {
                0 => String::new(),
                1 => " 1 division,".to_string(),
                d => format!(" {d} divisions,"),
            };
            let stated = format!("/// {} additions, {} multiplications,{divisions}", c.add, c.mul);
            assert!(f.code.contains(&stated), "{file}: {} states other counts", f.name);
        }
    }
}

#[test]
fn friction_costs_what_its_terms_need() {
    let generated = GeneratedRobot::new(&frictions(), "frictions.yaml").expect("generates");
    let friction = generated.functions.iter().find(|f| f.name == "friction").expect("friction");
    // viscous * qd: 1 product; coulomb * sign(qd): 1 product and the sign's
    // subtraction; both: 2 products, the sign and their sum.
    assert_eq!((friction.counts.add, friction.counts.mul), (1 + 2, 1 + 1 + 2));
}

#[test]
fn generated_code_names_the_given_runtime_path() {
    let robot =
        Robot::from_yaml_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/puma560.yaml"))
            .expect("puma560 loads");
    let generated = GeneratedRobot::with_runtime_path(&robot, "puma560.yaml", "::my_robodyn")
        .expect("generates");
    let code = generated.impl_items("Puma560");
    assert!(!code.contains("::robodyn"), "the default path is still named");
    assert!(code.contains("impl<S: ::my_robodyn::Real> ::my_robodyn::Dynamics<6, S> for Puma560 {"));
    assert!(code.contains("impl ::my_robodyn::ToolKinematics<6> for Puma560 {"));
    let private = code.matches("__private::").count();
    assert!(private > 0);
    assert_eq!(code.matches("::my_robodyn::__private::").count(), private);
    // Still Rust, and a whole file names the crate in its doc link too.
    syn::parse_file(&code).expect("the code parses");
    let file = generated.file().expect("formats");
    assert!(file.contains("implements [`my_robodyn::Dynamics`]"));
    assert!(!file.contains("::robodyn"));
}

/// The algorithms traced for comparison are written like the emitted
/// functions: their counts are what their code has, and
/// `alternatives_impl` is one `impl` of the caller's trait that parses.
#[test]
fn alternatives_are_written_as_counted() {
    for (file, robot) in robots() {
        let alternatives = robodyn_codegen::alternatives(&robot, &file);
        assert_eq!(alternatives.len(), robodyn_codegen::functions::ALTERNATIVES.len(), "{file}");
        for a in &alternatives {
            let c = a.counts;
            assert_eq!(
                (c.add, c.mul, c.div, c.trig),
                written_operations(&a.code),
                "{file}: {}",
                a.name
            );
            assert!(a.code.contains(&format!("fn {}(&self, q: ", a.name)), "{file}: {}", a.name);
        }
    }
    let robot =
        Robot::from_yaml_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/puma560.yaml"))
            .expect("puma560 loads");
    let code = robodyn_codegen::alternatives_impl(
        &robot,
        "puma560.yaml",
        "crate::Alternatives",
        "Puma560",
    );
    assert!(
        code.contains("impl<S: ::robodyn::Real> crate::Alternatives<6, S> for Puma560 {"),
        "{code}"
    );
    assert!(code.contains(
        "fn forward_dynamics_by_articulated_bodies(&self, q: &::robodyn::__private::SVector<S, 6>, \
         qd: &::robodyn::__private::SVector<S, 6>, tau: &::robodyn::__private::SVector<S, 6>) \
         -> ::robodyn::__private::SVector<S, 6> {"
    ));
    syn::parse_file(&code).expect("the code parses");
}

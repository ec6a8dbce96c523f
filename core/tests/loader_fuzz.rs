//! Robustness of the YAML loader: thousands of broken inputs derived from the
//! Puma 560 file (every truncation, random byte mutations, spliced-in
//! hostile values) and random junk. The loader must return, never panic, and
//! every error must name the file and never print `NaN`; every robot it
//! accepts must hold only finite numbers and non-negative masses.
#![cfg(feature = "yaml")]

use robodyn_core::Robot;
use robodyn_testkit::{robot_path, Rng};

const NAME: &str = "fuzz.yaml";

/// The repository's Puma 560 file (the testkit's data rule: the
/// repository's own copy, which `tests/reference.rs` checks against the
/// shared reference set).
fn puma_text() -> String {
    let path = robot_path("puma560");
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn all_finite(r: &Robot) -> bool {
    let mut v: Vec<f64> = Vec::new();
    v.extend(r.gravity);
    v.extend(r.base.xyz);
    v.extend(r.base.rpy);
    v.extend(r.tool.xyz);
    v.extend(r.tool.rpy);
    for l in r.joints.iter().map(|j| &j.link).chain([&r.payload]) {
        v.push(l.mass);
        v.extend(l.com);
        let i = l.inertia;
        v.extend([i.xx, i.yy, i.zz, i.xy, i.xz, i.yz]);
    }
    for j in &r.joints {
        v.extend([j.a, j.alpha, j.d, j.theta, j.offset, j.friction.viscous, j.friction.coulomb]);
        v.extend(j.limits.position.into_iter().flatten());
        v.extend([j.limits.velocity, j.limits.acceleration, j.limits.effort].into_iter().flatten());
        v.extend(j.motor.iter().flat_map(|m| [m.inertia, m.gear_ratio]));
    }
    v.iter().all(|x| x.is_finite())
}

/// Loads `text`; checks the contract; counts Ok and Err.
fn check(text: &str, ok: &mut usize, err: &mut usize) {
    match Robot::from_yaml_str(text, NAME) {
        Ok(r) => {
            assert!(all_finite(&r), "non-finite value accepted from {text:?}");
            assert!(r.joints.iter().all(|j| j.link.mass >= 0.0) && r.payload.mass >= 0.0);
            assert!(!r.joints.is_empty());
            assert_eq!(r.joint_names.len(), r.joints.len());
            *ok += 1;
        }
        Err(e) => {
            let shown = e.to_string();
            assert!(shown.starts_with(NAME), "{shown:?} from {text:?}");
            assert!(!shown.contains("NaN"), "{shown:?} from {text:?}");
            assert!(!e.message().is_empty());
            match (e.line(), e.column()) {
                (Some(l), Some(c)) => {
                    assert!(l >= 1 && c >= 1);
                    assert!(shown.starts_with(&format!("{NAME}:{l}:{c}: ")), "{shown:?}");
                }
                (None, None) => assert!(shown.starts_with(&format!("{NAME}: ")), "{shown:?}"),
                _ => panic!("line without column: {shown:?}"),
            }
            *err += 1;
        }
    }
}

#[test]
fn thousands_of_broken_inputs() {
    let puma = puma_text();
    let bytes = puma.as_bytes();
    let (mut ok, mut err) = (0usize, 0usize);
    let mut count = 0usize;
    let mut rng = Rng::new(0x9E37_79B9_7F4A_7C15);

    // 1. every truncation (about 3,000 inputs)
    for cut in 0..=bytes.len() {
        check(&String::from_utf8_lossy(&bytes[..cut]), &mut ok, &mut err);
        count += 1;
    }
    assert!(ok >= 1, "the whole file must load");

    // 2. random byte mutations: overwrite, insert or delete 1 to 4 bytes
    const SPECIAL: &[u8] = b"[]{}:-,#&*!|>'\"\n \t0123456789.e+/()pidegmk_%@`?~\\\x00\xff\xc3";
    for _ in 0..1500 {
        let mut m = bytes.to_vec();
        for _ in 0..1 + rng.below(4) {
            let at = rng.below(m.len());
            let b = if rng.below(2) == 0 { *rng.pick(SPECIAL) } else { rng.next_u64() as u8 };
            match rng.below(3) {
                0 => m[at] = b,
                1 => m.insert(at, b),
                _ => {
                    m.remove(at);
                }
            }
        }
        check(&String::from_utf8_lossy(&m), &mut ok, &mut err);
        count += 1;
    }

    // 3. a hostile value spliced over a random value
    const VALUES: &[&str] = &[
        ".nan",
        ".inf",
        "-.inf",
        "1e999",
        "\"1/0\"",
        "0/0",
        "-1",
        "-1e-300",
        "1e308*10",
        "~",
        "",
        "[]",
        "{}",
        "[1, 2]",
        "\"((((((((((((((((((((((((((((((((((1))))))))))))))))))))))))))))))))))\"",
        "pi/",
        "90 deg",
        "5 kg",
        "-0",
        "0x7f",
        "99999999999999999999999999999999999999999",
        "true",
        "*nope",
        "&a 1",
        "!!str 1",
        "\"\\u0000\"",
        "-1 deg",
        "1 mm mm",
        "revolute",
        "prismatic",
    ];
    let colons: Vec<usize> = puma.match_indices(": ").map(|(i, _)| i + 2).collect();
    for _ in 0..400 {
        let at = *rng.pick(&colons);
        let end = puma[at..].find(['\n', ',', '}', ']']).map_or(puma.len(), |e| at + e);
        let text = format!("{}{}{}", &puma[..at], rng.pick(VALUES), &puma[end..]);
        check(&text, &mut ok, &mut err);
        count += 1;
    }

    // 4. random junk: YAML punctuation, words of the format, random bytes
    const WORDS: &[&str] = &[
        "name", "joints", "- ", "a", "alpha", "d", "theta", "link", "mass", "inertia", ": ", "\n",
        "  ", "[", "]", "{", "}", ", ", "pi", "deg", "1", "-2.5", "r", "&x ", "*x", "<<: ",
        "---\n", "'", "\"", "#", "|\n", "? ", "!",
    ];
    for _ in 0..600 {
        let mut t = String::new();
        for _ in 0..rng.below(120) {
            if rng.below(8) == 0 {
                t.push(char::from_u32(rng.next_u64() as u32 % 0x3000).unwrap_or('?'));
            } else {
                let w = *rng.pick(WORDS);
                t.push_str(w);
            }
        }
        check(&t, &mut ok, &mut err);
        count += 1;
    }

    assert!(count >= 5000, "only {count} inputs");
    assert_eq!(ok + err, count);
    assert!(err > count / 2, "ok {ok}, err {err}");
}

/// Large inputs stay linear-ish: many joints, many keys, big merges (a
/// quadratic key search would take minutes here in debug mode). Beyond
/// `MAX_JOINTS` the joints are still read (a bad one is reported where it
/// is), then refused for their number.
#[test]
fn large_inputs_stay_fast() {
    let n = 20_000;
    let joints = |count: usize| {
        let mut text = String::from("name: r\njoints:\n");
        for i in 0..count {
            text.push_str(&format!("  - name: j{i}\n"));
        }
        text
    };
    let most = robodyn_core::model::MAX_JOINTS;
    let r = Robot::from_yaml_str(&joints(most), NAME).expect("MAX_JOINTS joints load");
    assert_eq!(r.dof(), most);
    assert_eq!(r.joint_names[most - 1], format!("j{}", most - 1));
    let mut text = joints(n);
    let e = Robot::from_yaml_str(&text, NAME).unwrap_err();
    assert_eq!((e.line(), e.column()), (Some(3), Some(3)), "{e}");
    assert!(e.message().contains("joints lists 20000 joints, more than the 1000"), "{e}");

    // a duplicate name at the very end
    text.push_str("  - name: j0\n");
    let e = Robot::from_yaml_str(&text, NAME).unwrap_err();
    assert_eq!(e.line(), Some(n + 3));
    assert!(e.message().contains("is already the name of joints[0]"), "{e}");

    // a mapping of n keys merged into one of n other keys
    let keys: String = (0..n).map(|i| format!("k{i}: 1, ")).collect();
    let more: String = (0..n).map(|i| format!("m{i}: 1, ")).collect();
    let text = format!("base: &b {{{keys}}}\nx: {{<<: *b, {more}}}\n");
    let e = Robot::from_yaml_str(&text, NAME).unwrap_err();
    assert!(e.message().contains("unknown key"), "{e}");
}

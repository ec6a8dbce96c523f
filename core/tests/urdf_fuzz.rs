//! Robustness of the URDF loader: every truncation of a real URDF, random
//! byte mutations, hostile values spliced into attributes, random XML-ish
//! junk and large inputs. The loader must return, never panic or hang;
//! every error names the file (with a valid position when it has one);
//! every robot it accepts holds only finite numbers, non-negative masses,
//! unit axes and at least one joint.
#![cfg(feature = "yaml")]

use robodyn_core::loader::urdf::{self, UrdfOptions};
use robodyn_testkit::{workspace_dir, Rng};

const NAME: &str = "fuzz.urdf";

fn urdf_text(name: &str) -> String {
    let path = workspace_dir().join(format!("tests/data/urdf/{name}.urdf"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn check(text: &str, options: &UrdfOptions, ok: &mut usize, err: &mut usize) {
    match urdf::load(text, NAME, options) {
        Ok(u) => {
            let r = &u.robot;
            assert!(!r.joints.is_empty());
            assert_eq!(r.joint_names.len(), r.joints.len());
            for j in &r.joints {
                let l = &j.link;
                let i = l.inertia;
                let numbers =
                    [l.mass, l.com[0], l.com[1], l.com[2], i.xx, i.yy, i.zz, i.xy, i.xz, i.yz];
                assert!(numbers.iter().all(|x| x.is_finite()), "{text:?}");
                assert!(l.mass >= 0.0);
                assert!(j.origin.xyz.iter().chain(&j.origin.rpy).all(|x| x.is_finite()));
                let norm = j.axis.iter().map(|a| a * a).sum::<f64>().sqrt();
                assert!((norm - 1.0).abs() < 1e-12, "axis {:?}", j.axis);
            }
            assert!(r.tool.xyz.iter().chain(&r.tool.rpy).all(|x| x.is_finite()));
            *ok += 1;
        }
        Err(e) => {
            let shown = e.to_string();
            assert!(shown.starts_with(NAME), "{shown:?}");
            assert!(!shown.contains("NaN"), "{shown:?}");
            assert!(!e.message().is_empty());
            match (e.line(), e.column()) {
                (Some(l), Some(c)) => {
                    assert!(l >= 1 && c >= 1);
                    assert!(l <= text.lines().count().max(1) + 1, "{shown:?}");
                }
                (None, None) => {}
                _ => panic!("line without column: {shown:?}"),
            }
            *err += 1;
        }
    }
}

#[test]
fn thousands_of_broken_inputs() {
    let panda = urdf_text("panda");
    let ur5 = urdf_text("ur5");
    let options = UrdfOptions { tip: Some("panda_link8".to_owned()), ..UrdfOptions::default() };
    let (mut ok, mut err) = (0usize, 0usize);
    let mut count = 0usize;
    let mut rng = Rng::new(0x0005_EED0_F0DD);

    // 1. truncations: every 5th byte of the Panda (about 3,000 inputs)
    let bytes = panda.as_bytes();
    for cut in (0..=bytes.len()).step_by(5) {
        check(&String::from_utf8_lossy(&bytes[..cut]), &options, &mut ok, &mut err);
        count += 1;
    }
    check(&panda, &options, &mut ok, &mut err);
    count += 1;
    assert!(ok >= 1, "the whole file must load");

    // 2. random byte mutations of the UR5: overwrite, insert or delete 1 to 4 bytes
    const SPECIAL: &[u8] = b"<>/=\"' \n\t0123456789.e+-&;!?[]xyzrpi\x00\xff\xc3";
    let bytes = ur5.as_bytes();
    for _ in 0..2000 {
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
        check(&String::from_utf8_lossy(&m), &UrdfOptions::default(), &mut ok, &mut err);
        count += 1;
    }

    // 3. a hostile value spliced over a random attribute value
    const VALUES: &[&str] = &[
        "nan",
        "inf",
        "-inf",
        "1e999",
        "-1",
        "0 0 0",
        "1 1 1",
        "",
        " ",
        "1 2",
        "1 2 3 4",
        "x",
        "0x10",
        "1e-320",
        "-0",
        "fixed",
        "floating",
        "planar",
        "continuous",
        "prismatic",
        "world",
        "base_link",
        "&amp;",
        "1.57079632679 0 0",
        "3.14159265359 0 0",
        "0 0 1",
        "0 0 -1",
        "0.70710678 0.70710678 0",
        "99999999999999999999999999999999999999999",
    ];
    let values: Vec<usize> = ur5.match_indices("=\"").map(|(i, _)| i + 2).collect();
    for _ in 0..1000 {
        let at = *rng.pick(&values);
        let end = ur5[at..].find('"').map_or(ur5.len(), |e| at + e);
        let text = format!("{}{}{}", &ur5[..at], rng.pick(VALUES), &ur5[end..]);
        check(&text, &UrdfOptions::default(), &mut ok, &mut err);
        count += 1;
    }

    // 4. random junk from URDF's words and XML punctuation
    const WORDS: &[&str] = &[
        "<robot name=\"r\">",
        "</robot>",
        "<link name=\"a\">",
        "<link name=\"b\"/>",
        "</link>",
        "<joint name=\"j\" type=\"revolute\">",
        "<joint name=\"k\" type=\"fixed\">",
        "</joint>",
        "<parent link=\"a\"/>",
        "<child link=\"b\"/>",
        "<child link=\"a\"/>",
        "<parent link=\"b\"/>",
        "<axis xyz=\"0 0 1\"/>",
        "<origin xyz=\"1 0 0\" rpy=\"0 1.5707963 0\"/>",
        "<inertial>",
        "</inertial>",
        "<mass value=\"1\"/>",
        "<inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>",
        "<mimic joint=\"j\"/>",
        "<!--",
        "-->",
        "<![CDATA[",
        "]]>",
        "<?xml version=\"1.0\"?>",
        "&lt;",
        "&#1;",
        "<",
        ">",
        "/",
        "\"",
        "=",
        " ",
        "\n",
    ];
    for _ in 0..1500 {
        let mut t = String::new();
        for _ in 0..rng.below(60) {
            if rng.below(10) == 0 {
                t.push(char::from_u32(rng.next_u64() as u32 % 0x3000).unwrap_or('?'));
            } else {
                let w = *rng.pick(WORDS);
                t.push_str(w);
            }
        }
        check(&t, &UrdfOptions::default(), &mut ok, &mut err);
        count += 1;
    }

    assert!(count >= 5000, "only {count} inputs");
    assert_eq!(ok + err, count);
    assert!(err > count / 2, "ok {ok}, err {err}");
}

/// A chain of 20,000 links loads in linear time (a quadratic search would
/// take minutes in debug mode), with as many movable joints as a robot may
/// have (`MAX_JOINTS`, the rest fixed) or refused at once with more; a deep
/// nesting or a huge attribute is an error or a robot, not a stack
/// overflow.
#[test]
fn large_inputs_stay_fast() {
    let n = 20_000;
    let snake = |movable_every: usize| {
        let mut text = String::from("<robot name=\"snake\">\n<link name=\"l0\"/>\n");
        for i in 1..=n {
            text.push_str(&format!(
                "<link name=\"l{i}\"><inertial><mass value=\"0.1\"/>\
                 <inertia ixx=\"1e-3\" iyy=\"1e-3\" izz=\"1e-3\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>\n\
                 <joint name=\"j{i}\" type=\"{}\"><parent link=\"l{}\"/><child link=\"l{i}\"/>\
                 <origin xyz=\"0 0 0.01\" rpy=\"0 1.57079632679 0\"/><axis xyz=\"0 0 1\"/></joint>\n",
                if i % movable_every == 1 { "revolute" } else { "fixed" },
                i - 1
            ));
        }
        text.push_str("</robot>\n");
        text
    };
    let every = n / robodyn_core::model::MAX_JOINTS;
    let started = std::time::Instant::now();
    let loaded = urdf::load(&snake(every), NAME, &UrdfOptions::default()).expect("loads");
    assert_eq!(loaded.robot.dof(), robodyn_core::model::MAX_JOINTS);
    // l0 to the tip l19981, the last link a revolute joint moves.
    assert_eq!(loaded.chain.len(), n - every + 2);
    let e = urdf::load(&snake(2), NAME, &UrdfOptions::default()).expect_err("too many joints");
    assert!(e.message().contains("has 10000 movable joints, more than the 1000"), "{e}");
    assert!(started.elapsed().as_secs() < 60, "{:?}", started.elapsed());

    let deep =
        format!("<robot name=\"r\">{}{}</robot>", "<a>".repeat(50_000), "</a>".repeat(50_000));
    let mut ok = 0;
    let mut err = 0;
    check(&deep, &UrdfOptions::default(), &mut ok, &mut err);
    let wide = format!("<robot name=\"{}\"><link name=\"a\"/></robot>", "x".repeat(1 << 20));
    check(&wide, &UrdfOptions::default(), &mut ok, &mut err);
    assert_eq!(err, 2);
}

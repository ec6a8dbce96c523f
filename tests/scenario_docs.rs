//! `docs/scenario.md` against the binary: every YAML block in it is a
//! scenario that `robodyn analyze` runs as written, a block marked
//! `<!-- file: PATH -->` is that file to the byte, and every key and profile
//! kind the scenario reader accepts (as its own error messages list them) is
//! documented.

#[path = "analyze_support.rs"]
mod support;

use robodyn::loader::yaml::{self, Kind, Node};
use std::path::Path;
use support::{assert_all_finite, fails, json, ok, run, run_in, temp_dir, write, ROOT};

const DOC: &str = "docs/scenario.md";
/// A key no reader takes: its rejection lists the keys that are taken.
const UNKNOWN: &str = "zzz_unknown";

fn doc() -> String {
    std::fs::read_to_string(Path::new(ROOT).join(DOC)).expect("docs/scenario.md")
}

/// A fenced ```yaml block of the document.
struct Block {
    /// 1-based line of the opening fence
    line: usize,
    /// the file the block claims to be (`<!-- file: PATH -->` on the line before)
    file: Option<String>,
    text: String,
}

fn yaml_blocks(doc: &str) -> Vec<Block> {
    let mut blocks = Vec::new();
    let mut lines = doc.lines().enumerate();
    let mut marker: Option<String> = None;
    while let Some((i, line)) = lines.next() {
        if let Some(rest) = line.strip_prefix("<!-- file: ") {
            let file = rest.strip_suffix("-->").expect("`<!-- file: PATH -->`").trim();
            marker = Some(file.to_owned());
        } else if line.trim_end() == "```yaml" {
            let mut text = String::new();
            loop {
                let (_, l) = lines.next().unwrap_or_else(|| panic!("{DOC}:{}: unclosed", i + 1));
                if l.trim_end() == "```" {
                    break;
                }
                text.push_str(l);
                text.push('\n');
            }
            blocks.push(Block { line: i + 1, file: marker.take(), text });
        } else {
            marker = None;
        }
    }
    blocks
}

/// The value of `key` in the mapping `n`.
fn get<'n>(n: &'n Node, key: &str) -> Option<&'n Node> {
    match &n.kind {
        Kind::Map(entries) => entries.iter().find(|(k, _)| k.text() == Some(key)).map(|(_, v)| v),
        _ => None,
    }
}

/// The load names a scenario's `loads` gives, with the documented defaults.
fn load_names(root: &Node) -> Vec<String> {
    let Some(loads) = get(root, "loads") else {
        return vec!["unloaded".to_owned()];
    };
    let Kind::Seq(items) = &loads.kind else { panic!("loads is not a list") };
    items
        .iter()
        .enumerate()
        .map(|(i, item)| match get(item, "name").and_then(Node::text) {
            Some(name) => name.trim().to_owned(),
            None => format!("load {}", i + 1),
        })
        .collect()
}

#[test]
fn every_yaml_block_runs_and_the_examples_are_the_files() {
    let doc = doc();
    let blocks = yaml_blocks(&doc);
    // The two examples the page promises: a line and a joint path.
    for file in ["scenarios/seed_paper.yaml", "scenarios/puma_joint.yaml"] {
        assert!(
            blocks.iter().any(|b| b.file.as_deref() == Some(file)),
            "{DOC} has no block marked `<!-- file: {file} -->`"
        );
    }

    // Blocks run from `scenarios/` of a copy of `robots/`, as the files do.
    let dir = temp_dir("scenario-docs");
    std::fs::create_dir_all(dir.join("robots")).expect("robots dir");
    std::fs::create_dir_all(dir.join("scenarios")).expect("scenarios dir");
    for entry in std::fs::read_dir(Path::new(ROOT).join("robots")).expect("robots/") {
        let path = entry.expect("entry").path();
        if path.extension().is_some_and(|e| e == "yaml") {
            std::fs::copy(&path, dir.join("robots").join(path.file_name().expect("name")))
                .expect("copy robot");
        }
    }

    let mut kinds = Vec::new();
    for block in &blocks {
        let at = format!("{DOC}:{}", block.line);
        if let Some(file) = &block.file {
            let actual = std::fs::read_to_string(Path::new(ROOT).join(file))
                .unwrap_or_else(|e| panic!("{at}: {file}: {e}"));
            assert_eq!(block.text, actual, "{at}: the block is not {file} as it is");
        }
        let name = format!("doc_line_{}.yaml", block.line);
        let path = write(&dir.join("scenarios"), &name, &block.text);
        let path = path.to_str().expect("UTF-8 path");
        let report = json(&ok(&run_in(&dir, &["analyze", path, "--json"])));
        assert_all_finite(&report, &at);

        let root = yaml::parse(&block.text, &name).unwrap_or_else(|e| panic!("{at}: {e}"));
        let path_node = get(&root, "path").unwrap_or_else(|| panic!("{at}: no path"));
        let kind = ["line", "joint"]
            .into_iter()
            .find(|k| get(path_node, k).is_some())
            .unwrap_or_else(|| panic!("{at}: path has neither line nor joint"));
        assert_eq!(report["path"]["kind"], kind, "{at}");
        kinds.push(kind);
        if let Some(samples) = get(&root, "samples").and_then(Node::text) {
            let samples: u64 = samples.parse().unwrap_or_else(|e| panic!("{at}: samples: {e}"));
            assert_eq!(report["samples"], samples, "{at}");
        }
        let names: Vec<&str> = report["loads"]
            .as_array()
            .unwrap_or_else(|| panic!("{at}: no loads in the report"))
            .iter()
            .map(|l| l["name"].as_str().expect("load name"))
            .collect();
        assert_eq!(names, load_names(&root), "{at}");
    }
    assert!(kinds.contains(&"line") && kinds.contains(&"joint"), "{kinds:?}");
}

/// A small Puma 560 scenario that runs (checked in
/// `every_key_the_reader_takes_is_documented`) with its part `replace` set
/// to `value`, added if the scenario has no such part (nothing changes for
/// an empty `replace`).
fn scenario(replace: &str, value: &str) -> String {
    let robot = Path::new(ROOT).join("robots/puma560.yaml");
    let robot = robot.to_str().expect("UTF-8 path").to_owned();
    let mut parts: Vec<(&str, String)> = vec![
        ("robot", robot),
        ("path", "{joint: {from: [0, 0, 0, 0, 0, 0], to: [1, 0, 0, 0, 0, 0]}}".to_owned()),
        ("profile", "{kind: quintic, duration: 1}".to_owned()),
        ("samples", "11".to_owned()),
        ("loads", "[{name: a}]".to_owned()),
    ];
    match parts.iter_mut().find(|(k, _)| *k == replace) {
        Some(part) => part.1 = value.to_owned(),
        None if !replace.is_empty() => parts.push((replace, value.to_owned())),
        None => {}
    }
    parts.iter().map(|(k, v)| format!("{k}: {v}\n")).collect()
}

/// `robodyn analyze` on `text`: `None` if it runs, else its error line.
fn outcome(text: &str) -> Option<String> {
    let dir = temp_dir("scenario-docs-cases");
    let path = write(&dir, "s.yaml", text);
    let o = run(&["analyze", path.to_str().expect("UTF-8 path")]);
    if o.status.success() {
        None
    } else {
        Some(fails(&o))
    }
}

/// The error line of `robodyn analyze` on `text`, which must fail.
fn error_of(text: &str) -> String {
    outcome(text).unwrap_or_else(|| panic!("expected an error from:\n{text}"))
}

/// The keys the rejection of an unknown key lists.
fn keys_taken(replace: &str, value: &str) -> Vec<String> {
    let err = error_of(&scenario(replace, value));
    assert!(err.contains(&format!("unknown key `{UNKNOWN}`")), "{err}");
    let (_, list) = err.split_once("expected one of: ").unwrap_or_else(|| panic!("{err}"));
    list.split(", ").map(str::to_owned).collect()
}

#[test]
fn every_key_the_reader_takes_is_documented() {
    // The scenario the cases start from runs: each error is the case's.
    assert_eq!(outcome(&scenario("", "")), None);
    let doc = doc();
    let unknown = format!("{{{UNKNOWN}: 1}}");
    let cases = [
        (UNKNOWN, "1".to_owned()),
        ("base", unknown.clone()),
        ("path", unknown.clone()),
        ("path", format!("{{line: {unknown}}}")),
        ("path", format!("{{joint: {unknown}}}")),
        ("profile", unknown.clone()),
        ("loads", format!("[{unknown}]")),
        ("loads", format!("[{{payload: {unknown}}}]")),
        ("loads", format!("[{{payload: {{mass: 1, inertia: {unknown}}}}}]")),
        ("simulation", unknown.clone()),
    ];
    for (replace, value) in &cases {
        let keys = keys_taken(replace, value);
        assert!(!keys.is_empty(), "{replace}: {value}");
        for key in keys {
            assert!(
                doc.contains(&format!("`{key}`")),
                "{DOC} does not name `{key}` ({replace}: {value})"
            );
        }
    }
}

#[test]
fn every_profile_kind_and_its_keys_are_documented() {
    let doc = doc();
    let err = error_of(&scenario("profile", &format!("{{kind: {UNKNOWN}}}")));
    let list = err
        .split_once("must be one of ")
        .and_then(|(_, rest)| rest.split_once(", found"))
        .unwrap_or_else(|| panic!("{err}"))
        .0;
    let kinds: Vec<&str> = list.split(", ").collect();
    assert!(!kinds.is_empty(), "{err}");
    let keys: Vec<String> = keys_taken("profile", &format!("{{{UNKNOWN}: 1}}"))
        .into_iter()
        .filter(|k| k != "kind")
        .collect();
    assert!(!keys.is_empty());
    for kind in kinds {
        let rows: String = doc
            .lines()
            .filter(|l| l.starts_with(&format!("| `{kind}` |")))
            .collect::<Vec<_>>()
            .join("\n");
        assert!(!rows.is_empty(), "{DOC} has no profile table row for `{kind}`");
        for key in &keys {
            let result = outcome(&scenario("profile", &format!("{{kind: {kind}, {key}: 1}}")));
            let used = result.as_ref().is_none_or(|err| !err.contains("is not used by"));
            assert_eq!(
                rows.contains(&format!("`{key}`")),
                used,
                "the table row of `{kind}` and the binary disagree on `{key}` ({result:?})"
            );
        }
    }
}

#[test]
fn analyze_help_and_readme_point_to_the_doc() {
    doc(); // exists
    for command in ["analyze", "simulate"] {
        let help = ok(&run(&[command, "--help"]));
        assert!(help.contains(DOC), "{command}: {help}");
    }
    let readme = std::fs::read_to_string(Path::new(ROOT).join("README.md")).expect("README.md");
    assert!(readme.contains(&format!("({DOC})")), "README.md does not link {DOC}");
}

//! The `semdyn` binary: output snapshots (insta) and error handling.

use std::process::Command;

fn semdyn(args: &[&str]) -> (bool, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_semdyn"))
        .args(args)
        .output()
        .expect("the semdyn binary runs");
    (
        out.status.success(),
        String::from_utf8(out.stdout).expect("utf-8 stdout"),
        String::from_utf8(out.stderr).expect("utf-8 stderr"),
    )
}

#[test]
fn rules_prints_the_whole_table() {
    let (ok, stdout, stderr) = semdyn(&["rules"]);
    assert!(ok, "{stderr}");
    // One line per rule of the library's table, plus header and summary.
    for rule in semdyn::semantics::RULES {
        assert!(
            stdout
                .lines()
                .any(|l| l.starts_with(rule.id.as_str()) && l.contains(rule.title)),
            "{} missing",
            rule.id
        );
    }
    insta::assert_snapshot!("rules_text", stdout);
}

#[test]
fn rules_markdown_and_one_rule() {
    let (ok, markdown, _) = semdyn(&["rules", "--format", "markdown"]);
    assert!(ok);
    insta::assert_snapshot!("rules_markdown", markdown);
    let (ok, t2, _) = semdyn(&["rules", "t2"]);
    assert!(ok);
    insta::assert_snapshot!("rules_t2", t2);
}

#[test]
fn an_unknown_rule_is_an_error_naming_it() {
    let (ok, stdout, stderr) = semdyn(&["rules", "Z9"]);
    assert!(!ok);
    assert!(stdout.is_empty());
    assert_eq!(
        stderr.trim(),
        "semdyn: no rule \"Z9\"; `semdyn rules` lists them (IDs such as P2, T2, I1)"
    );
}

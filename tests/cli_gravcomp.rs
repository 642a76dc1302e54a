//! `semdyn gravcomp` end to end on the in-process emulated arm: it refuses a model
//! that `semdyn check` does not verify, saying why and writing no report; on the
//! store model it holds the arm and writes the report.

use std::process::Command;

fn semdyn(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_semdyn"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("semdyn runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
    )
}

#[test]
fn an_unverified_model_is_refused_with_the_reason() {
    let dir = std::env::temp_dir().join(format!("semdyn-gc-refuse-{}", std::process::id()));
    let report = dir.join("r.md");
    let (code, out) = semdyn(&[
        "gravcomp",
        "--model",
        "tests/data/bad/negative_mass.urdf",
        "--report",
        report.to_str().expect("path"),
    ]);
    assert_eq!(code, 1, "{out}");
    assert!(
        out.contains("verdict: not verified (1 lint errors"),
        "{out}"
    );
    assert!(
        out.contains("refusing to start: tests/data/bad/negative_mass.urdf is not verified"),
        "{out}"
    );
    assert!(!report.exists(), "no run, no report");
}

#[test]
fn the_store_model_holds_the_arm_and_the_report_is_written() {
    let dir = std::env::temp_dir().join(format!("semdyn-gc-run-{}", std::process::id()));
    let report = dir.join("gravcomp.md");
    let (code, out) = semdyn(&[
        "gravcomp",
        "--duration",
        "2",
        "--pose",
        "reach",
        "--report",
        report.to_str().expect("path"),
    ]);
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("verdict: verified"), "{out}");
    let text = std::fs::read_to_string(&report).expect("the report");
    assert!(text.contains("2000 cycles; no fault."), "{text}");
    // Every joint's drift is in the table, and under a milliradian.
    for line in text.lines().filter(|l| l.starts_with("| J")) {
        let drift: f64 = line
            .split('|')
            .nth(4)
            .expect("drift")
            .trim()
            .parse()
            .expect("mrad");
        assert!(drift < 1.0, "{line}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

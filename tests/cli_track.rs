//! `semdyn track` end to end on the in-process emulated arm: the verdict as exit code
//! and JSON, the per-cycle record, the report with its plots, and the refusals.

#[path = "support/bin.rs"]
mod bin;

use bin::semdyn;

fn temp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("semdyn-track-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn a_short_check_passes_writes_its_report_and_records_every_cycle() {
    let dir = temp("pass");
    let report = dir.join("t.md");
    let record = dir.join("run.csv");
    let (code, out, err) = semdyn(&[
        "track",
        "--duration",
        "2",
        "--approach-velocity",
        "1.5",
        "--json",
        "--report",
        report.to_str().unwrap(),
        "--record",
        record.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{out}\n{err}");
    let json: serde_json::Value = serde_json::from_str(out.trim()).expect(&out);
    assert_eq!(json["verdict"], "pass");
    let joints = json["joints"].as_array().unwrap();
    assert_eq!(joints.len(), 2);
    assert_eq!(joints[0]["name"], "J4");
    assert!(joints[0]["max_abs_error"].as_f64().unwrap() < 0.05);
    assert!(
        joints[1]["rms_error"].as_f64().unwrap() <= joints[1]["max_abs_error"].as_f64().unwrap()
    );
    assert_eq!(json["track_cycles"], 2000);
    let cycles = json["cycles"].as_u64().unwrap() as usize;
    let csv = std::fs::read_to_string(&record).unwrap();
    let mut lines = csv.lines();
    let header = lines.next().unwrap();
    assert!(header.starts_with("t,phase,q_d1,") && header.ends_with(",current5"));
    assert_eq!(header.split(',').count(), 2 + 7 * 5);
    assert_eq!(lines.clone().count(), cycles);
    assert!(lines.any(|l| l.contains(",track,")));
    let text = std::fs::read_to_string(&report).unwrap();
    assert!(text.contains("Verdict: **pass**") && text.contains("| J4 |"));
    for plot in ["J4-position", "J4-error", "J5-torque"] {
        let svg = std::fs::read_to_string(dir.join(format!("t-plots/{plot}.svg"))).unwrap();
        assert!(svg.starts_with("<svg") && svg.contains("<polyline"));
    }
}

#[test]
fn a_check_beyond_its_tolerance_fails_with_exit_1() {
    let dir = temp("fail");
    let (code, out, _) = semdyn(&[
        "track",
        "--duration",
        "1",
        "--approach-velocity",
        "1.5",
        "--tolerance",
        "0",
        "--json",
        "--report",
        dir.join("t.md").to_str().unwrap(),
    ]);
    assert_eq!(code, 1, "{out}");
    let json: serde_json::Value = serde_json::from_str(out.trim()).unwrap();
    assert_eq!(json["verdict"], "fail");
    assert_eq!(json["faults"].as_array().unwrap().len(), 0);
}

#[test]
fn an_unverified_model_is_refused() {
    let dir = temp("refuse");
    let (code, out, _) = semdyn(&[
        "track",
        "--model",
        "tests/data/bad/negative_mass.urdf",
        "--report",
        dir.join("t.md").to_str().unwrap(),
    ]);
    assert_eq!(code, 1, "{out}");
    assert!(out.contains("refusing to start"), "{out}");
}

#[test]
fn bad_options_are_refused_before_anything_runs() {
    for args in [
        &["track", "--joints", "6"][..],
        &["track", "--joints", "4,4"],
        &["track", "--joints", ""],
        &["track", "--duration", "0"],
        &["track", "--tolerance", "nan"],
        &["track", "--plant-latency", "1000"],
        &["track", "--plant-encoder-counts", "0"],
        &["track", "--plant-current-step", "0"],
        &["track", "--plant-rotor-inertia", "-1"],
        &["track", "--gains", "tests/data/bad/negative_mass.urdf"],
        &["track", "--bus", "ethercat"],
    ] {
        let (code, out, err) = semdyn(args);
        assert_eq!(code, 2, "{args:?}: {out}\n{err}");
        assert!(
            !out.contains("semdyn check:"),
            "{args:?}: refused before the check: {out}"
        );
    }
}

//! `semdyn identify` end to end: a `semdyn track --record` run of all five joints on
//! the Fourier excitation identified against the store model, the identified model
//! written in the prior's format and readable by `semdyn check`, the report and JSON;
//! and the refusals of unusable input, each with exit 2 and a message naming it.

#[path = "support/bin.rs"]
mod bin;

use bin::semdyn;

fn temp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("semdyn-identify-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn store() -> String {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("models/youbot/store.urdf")
        .display()
        .to_string()
}

/// A record of `trajectory` on all joints (computed torque, the data sheet's armature,
/// Coulomb and viscous compensation), `seconds` long.
fn track(dir: &std::path::Path, name: &str, trajectory: &str, seconds: &str) -> String {
    let record = dir.join(format!("{name}.csv"));
    let report = dir.join(format!("{name}.md"));
    let (code, out, err) = semdyn(&[
        "track",
        "--model",
        &store(),
        "--joints",
        "all",
        "--trajectory",
        trajectory,
        "--controller",
        "computed-torque",
        "--armature",
        "datasheet",
        "--friction-comp",
        "coulomb",
        "--friction-viscous",
        "--duration",
        seconds,
        "--json",
        "--record",
        record.to_str().unwrap(),
        "--report",
        report.to_str().unwrap(),
    ]);
    assert!(code <= 1, "{out}\n{err}");
    record.display().to_string()
}

#[test]
fn a_recorded_excitation_identifies_a_model_that_checks() {
    let dir = temp("run");
    let data = track(&dir, "fourier", "fourier", "20");
    let holdout = track(&dir, "sine", "sine", "10");
    let out_model = dir.join("identified.urdf");
    let report = dir.join("id.md");
    let (code, out, err) = semdyn(&[
        "identify",
        "--model",
        &store(),
        "--data",
        &data,
        "--holdout",
        &holdout,
        "--truth",
        &store(),
        "--out",
        out_model.to_str().unwrap(),
        "--json",
        "--no-diagnose",
    ]);
    assert_eq!(code, 0, "{out}\n{err}");
    let json: serde_json::Value = serde_json::from_str(out.trim()).expect(&out);
    assert_eq!(json["method"], "physical");
    assert_eq!(json["rank"], json["structural_rank"]);
    assert_eq!(json["model"]["lint_errors"], 0);
    assert_eq!(json["model"]["verified"], true);
    assert!(json["warnings"].as_array().unwrap().is_empty());
    for b in json["bodies"].as_array().unwrap() {
        assert_eq!(b["identified"]["physical"], true, "{b}");
    }
    // The held-out prediction: far better than the prior's, close to the truth's.
    let h = &json["holdout"];
    for j in 0..5 {
        let id = h["identified"][j]["band"].as_f64().unwrap();
        let prior = h["prior"][j]["band"].as_f64().unwrap();
        let floor = json["noise_floor"][j].as_f64().unwrap();
        assert!(
            id < 0.1 * prior,
            "J{}: {id} against the prior's {prior}",
            j + 1
        );
        assert!(
            id < 2.0 * floor,
            "J{}: {id} against the floor {floor}",
            j + 1
        );
    }
    // Friction recovered (the plant's Coulomb torque is 0.8 × breakaway).
    let coulomb1 = json["parameters"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == "fc1")
        .unwrap()["value"]
        .as_f64()
        .unwrap();
    assert!((coulomb1 - 1.008).abs() < 0.05 * 1.008, "{coulomb1}");
    // The written model: URDF, with the friction, and `semdyn check` passes it.
    let text = std::fs::read_to_string(&out_model).unwrap();
    assert!(text.contains("<robot") && text.contains("<dynamics"));
    let (code, out, err) = semdyn(&["check", out_model.to_str().unwrap(), "--states", "50"]);
    assert_eq!(code, 0, "{out}\n{err}");
    // youbot_description (raw angles, a gripper with two fingers beyond the arm): the arm's
    // chain is identified and written back into the whole model.
    let description = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("models/youbot/description.urdf")
        .display()
        .to_string();
    let whole = dir.join("description-identified.urdf");
    let (code, out, err) = semdyn(&[
        "identify",
        "--model",
        &description,
        "--model-angles",
        "raw",
        "--data",
        &data,
        "--holdout",
        &holdout,
        "--out",
        whole.to_str().unwrap(),
        "--json",
        "--no-diagnose",
    ]);
    assert_eq!(code, 0, "{out}\n{err}");
    let json: serde_json::Value = serde_json::from_str(out.trim()).expect(&out);
    for j in 0..5 {
        let id = json["holdout"]["identified"][j]["band"].as_f64().unwrap();
        let prior = json["holdout"]["prior"][j]["band"].as_f64().unwrap();
        assert!(id < 0.05 * prior, "J{}: {id} against {prior}", j + 1);
    }
    let links = |p: &str| std::fs::read_to_string(p).unwrap().matches("<link").count();
    assert_eq!(links(whole.to_str().unwrap()), links(&description));

    // The Markdown report with its plots.
    let (code, out, err) = semdyn(&[
        "identify",
        "--model",
        &store(),
        "--data",
        &data,
        "--method",
        "ols",
        "--friction",
        "coulomb",
        "--report",
        report.to_str().unwrap(),
    ]);
    assert!(code <= 1, "{out}\n{err}");
    let md = std::fs::read_to_string(&report).unwrap();
    assert!(md.contains("Method **ols**") && md.contains("## Base parameters"));
    assert!(md.contains("## The identified model against the prior"));
    assert!(!md.contains("fv1"), "no viscous terms were asked for");
    let svg = std::fs::read_to_string(dir.join("id-plots/J2-torque.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.contains("<polyline"));
}

#[test]
fn unusable_input_is_refused_with_exit_2() {
    let dir = temp("bad");
    let missing = dir.join("missing.csv");
    let (code, out, _) = semdyn(&[
        "identify",
        "--model",
        &store(),
        "--data",
        missing.to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(out.contains("missing.csv"), "{out}");

    let broken = dir.join("broken.csv");
    let mut text = String::from("t,phase");
    for name in ["q_d", "qd_d", "q", "qd", "tau", "tau_model", "current"] {
        for j in 1..=5 {
            text.push_str(&format!(",{name}{j}"));
        }
    }
    text.push_str("\n0.000,track");
    for _ in 0..35 {
        text.push_str(",0.1");
    }
    text.push_str("\n0.001,track");
    for k in 0..35 {
        text.push_str(if k == 10 { ",NaN" } else { ",0.1" });
    }
    text.push('\n');
    std::fs::write(&broken, &text).unwrap();
    let (code, out, _) = semdyn(&[
        "identify",
        "--model",
        &store(),
        "--data",
        broken.to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(out.contains("line 3") && out.contains("q1"), "{out}");

    // A phase the record does not have.
    let still = dir.join("still.csv");
    let rows: String = text.lines().take(2).collect::<Vec<_>>().join("\n") + "\n";
    let mut more = rows.clone();
    more.push_str("0.001,track");
    for _ in 0..35 {
        more.push_str(",0.1");
    }
    more.push('\n');
    std::fs::write(&still, &more).unwrap();
    let (code, out, _) = semdyn(&[
        "identify",
        "--model",
        &store(),
        "--data",
        still.to_str().unwrap(),
        "--phase",
        "approach",
    ]);
    assert_eq!(code, 2);
    assert!(out.contains("approach"), "{out}");

    for (flag, value) in [
        ("--ridge", "-1"),
        ("--reversal-band", "NaN"),
        ("--decimate", "0"),
        ("--truth-scale", "0"),
    ] {
        let arg = format!("{flag}={value}");
        let (code, out, _) = semdyn(&[
            "identify",
            "--model",
            &store(),
            "--data",
            still.to_str().unwrap(),
            &arg,
        ]);
        assert_eq!(code, 2, "{flag} {value}: {out}");
        assert!(out.contains(flag), "{out}");
    }
}

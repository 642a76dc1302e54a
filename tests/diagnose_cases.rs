//! The real cases, shipped as reports (`reports/mismatch-*.md`, written by this test):
//!
//! - youbot_description against the store model: the CoMs of links 2–4 copied from
//!   the store's joint frames into the URDF's link frames, and link 1's mistyped z,
//!   named link by link;
//! - a gravity-compensation run on the emulated arm with youbot_description as the
//!   controller's model and the store model as the plant, diagnosed from the run's own
//!   log of q and commanded τ: the log is the description's gravity without the
//!   gripper, and the description differs from the plant as above;
//! - KDL's and Pinocchio's golden numbers for a model with a root inertia and one with
//!   inertial rpy: they agree, and the root inertia KDL drops has no effect on a fixed
//!   base.

#[path = "support/bin.rs"]
mod bin;

use serde_json::Value;

fn json(args: &[&str]) -> (i32, Value) {
    let (code, out, err) = bin::semdyn(args);
    let v = serde_json::from_str(&out).unwrap_or_else(|e| panic!("{e}: {out}\n{err}"));
    (code, v)
}

fn link<'a>(v: &'a Value, name: &str) -> &'a Value {
    v["links"]
        .as_array()
        .unwrap()
        .iter()
        .find(|l| l["link"] == name)
        .unwrap_or_else(|| panic!("{name} in {}", v["links"]))
}

#[test]
fn youbot_description_against_the_store_names_the_wrong_frames_and_the_typo() {
    let args = [
        "diagnose",
        "models/youbot/description.urdf",
        "--against",
        "models/youbot/store.urdf",
    ];
    let (code, v) = json(&[&args[..], &["--json"]].concat());
    assert_eq!(code, 1);
    for l in ["arm_link_2", "arm_link_3", "arm_link_4"] {
        let e = &link(&v, l)["explanation"];
        assert_eq!(e["kind"], "com_in_wrong_frame", "{l}: {e}");
        // The numbers are within 23 mm of the store's; the physical CoMs 108–149 mm apart.
        assert!(e["parameters"]["numbers_apart"].as_f64().unwrap() < 0.025);
        assert!(link(&v, l)["distance"].as_f64().unwrap() > 0.1);
    }
    let e = &link(&v, "arm_link_1")["explanation"];
    assert_eq!(e["kind"], "com_mistyped");
    assert_eq!(e["parameters"]["component"], "z");
    assert_eq!(e["parameters"]["value"], 0.00213);
    assert_eq!(e["parameters"]["expected"], 0.03105);
    let (code, _, _) = bin::semdyn(
        &[
            &args[..],
            &["--report", "reports/mismatch-youbot-description.md"],
        ]
        .concat(),
    );
    assert_eq!(code, 1);
}

#[test]
fn the_drifting_gravity_compensation_run_is_explained_from_its_log() {
    let log = "reports/mismatch-gravcomp-log.csv";
    let (_, out, err) = bin::semdyn(&[
        "gravcomp",
        "--pose",
        "lean",
        "--duration",
        "10",
        "--model",
        "models/youbot/description.urdf",
        "--model-angles",
        "raw",
        "--log",
        log,
        "--log-every",
        "10",
        "--report",
        "target/mismatch-gravcomp-run.md",
    ]);
    assert!(out.contains("stopped by a fault"), "{out}\n{err}");
    let args = [
        "diagnose",
        "models/youbot/store.urdf",
        "--against",
        log,
        "--table-angles",
        "raw",
        "--against",
        "models/youbot/description.urdf",
    ];
    let (code, v) = json(&[&args[..], &["--json"]].concat());
    assert_eq!(code, 1);
    // The plant's gravity against what the controller commanded: over 1 N·m apart, and
    // more than the catalogue's four mistakes.
    assert_eq!(v["verdict"], "unexplained");
    assert!(v["max_abs_difference"].as_f64().unwrap() > 1.0);
    // The log is the description's gravity with the gripper left out (the controller's
    // chain ends at arm_link_5).
    let c = v["comparisons"]
        .as_array()
        .unwrap()
        .iter()
        .find(|c| c["first"] == "models/youbot/description.urdf")
        .expect("the description against the log");
    assert_eq!(c["verdict"], "explained");
    assert_eq!(c["causes"][0]["kind"], "links_beyond_tip_dropped");
    assert_eq!(c["causes"][0]["subject"], serde_json::json!(["arm_link_5"]));
    // And the description differs from the plant's model link by link.
    let d = &v["diagnoses"][1];
    for l in ["arm_link_2", "arm_link_3", "arm_link_4"] {
        assert_eq!(link(d, l)["explanation"]["kind"], "com_in_wrong_frame");
    }
    let (code, _, _) = bin::semdyn(
        &[
            &args[..],
            &["--report", "reports/mismatch-gravcomp-description.md"],
        ]
        .concat(),
    );
    assert_eq!(code, 1);
}

/// The golden file's states with one library's τ, g and M, as a CSV table.
fn golden_table(case: &str, library: &str) -> String {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join(format!("conformance/golden/{case}.json"));
    let g: Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let joints: Vec<String> = serde_json::from_value(g["joints"].clone()).unwrap();
    let results = g["oracles"][library]["results"].as_array().unwrap();
    let mut rows = Vec::new();
    for (s, r) in g["states"].as_array().unwrap().iter().zip(results) {
        let m: Vec<Vec<f64>> = serde_json::from_value(r["m"].clone()).unwrap();
        rows.push(semdyn::formats::table::StateRow {
            q: serde_json::from_value(s["q"].clone()).unwrap(),
            qd: serde_json::from_value(s["qd"].clone()).unwrap(),
            qdd: serde_json::from_value(s["qdd"].clone()).unwrap(),
            tau: Some(serde_json::from_value(r["tau"].clone()).unwrap()),
            g: Some(serde_json::from_value(r["g"].clone()).unwrap()),
            m: Some(m.concat()),
            external: Vec::new(),
        });
    }
    semdyn::formats::table::StateTable { joints, rows }
        .to_csv()
        .unwrap()
}

#[test]
fn kdl_and_pinocchio_golden_numbers_agree_and_the_dropped_root_inertia_does_nothing() {
    std::fs::create_dir_all(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("target/mismatch"),
    )
    .unwrap();
    for (case, model) in [
        (
            "synthetic_root_inertia",
            "models/synthetic/root_inertia.urdf",
        ),
        (
            "synthetic_inertial_rpy",
            "models/synthetic/inertial_rpy.urdf",
        ),
    ] {
        let mut paths = Vec::new();
        for library in ["kdl", "pinocchio"] {
            let p = format!("target/mismatch/{case}-{library}.csv");
            std::fs::write(
                std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(&p),
                golden_table(case, library),
            )
            .unwrap();
            paths.push(p);
        }
        let args = [
            "diagnose",
            model,
            "--against",
            &paths[0],
            "--against",
            &paths[1],
        ];
        let (code, v) = json(&[&args[..], &["--json"]].concat());
        assert_eq!(code, 0, "{case}: {v}");
        for d in v["diagnoses"].as_array().unwrap() {
            assert_eq!(d["verdict"], "agree");
            assert_eq!(d["quantities"], serde_json::json!(["tau", "g", "M"]));
            assert!(d["max_abs_difference"].as_f64().unwrap() < 1e-9);
        }
        if case == "synthetic_root_inertia" {
            let none = v["no_effect"].as_array().unwrap();
            assert!(
                none.iter().any(|e| e["kind"] == "root_inertia_dropped"),
                "{}",
                v["no_effect"]
            );
        }
        let report = format!(
            "reports/mismatch-kdl-pinocchio-{}.md",
            case.trim_start_matches("synthetic_")
        );
        let (code, _, _) = bin::semdyn(&[&args[..], &["--report", &report]].concat());
        assert_eq!(code, 0);
    }
}

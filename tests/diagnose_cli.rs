//! `semdyn diagnose` on the command line: exit codes, the JSON fields, the report
//! and its plots, references given as tables (CSV and JSON) and as models.

#[path = "support/bin.rs"]
mod bin;

use semdyn::diagnose::{predict, sample_states};
use semdyn::model::LinkInertial;
use semdyn::semantics::InertiaCoords;

fn temp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("semdyn-diagnose-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

const PLANAR: &str = "models/synthetic/planar2.urdf";

fn planar() -> semdyn::model::Model {
    semdyn::formats::read(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join(PLANAR)
            .as_ref(),
        None,
    )
    .unwrap()
}

/// The planar arm with link1's CoM read in millimetres.
fn millimetre_model() -> semdyn::model::Model {
    let model = planar();
    let l = model.link_id("link1").unwrap();
    let i = model.link(l).inertial().effective();
    let mut wrong = model.clone();
    wrong.assume_inertial(
        l,
        LinkInertial::Authored(InertiaCoords::from_com(
            i.mass,
            &(i.com().unwrap() * 1000.0),
            &i.about_com(),
        )),
    );
    wrong
}

/// Its table on 8 states.
fn millimetre_table(static_only: bool) -> semdyn::formats::table::StateTable {
    let states = sample_states(&planar(), 8, 3, static_only);
    predict::table(&millimetre_model(), &states, false).unwrap()
}

#[test]
fn a_csv_table_is_explained_with_the_json_fields() {
    let path = temp("mm.csv");
    std::fs::write(&path, millimetre_table(false).to_csv().unwrap()).unwrap();
    let (code, out, _) = bin::semdyn(&[
        "diagnose",
        PLANAR,
        "--against",
        path.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(code, 1, "{out}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["verdict"], "explained");
    assert!(v["tolerance"].as_f64().unwrap() > 0.0);
    assert!(v["max_abs_difference"].as_f64().unwrap() > 1.0);
    let top = &v["causes"][0];
    assert_eq!(top["kind"], "com_in_millimetres");
    assert_eq!(top["subject"], serde_json::json!(["link1"]));
    assert_eq!(top["parameters"]["scale"], 1000.0);
    assert!(top["residual_after"]["max"].as_f64().unwrap() < 1e-9);
    assert!(top["residual_before"]["max"].as_f64().unwrap() > 1.0);
    assert!(top["indistinguishable_from"].is_array());
    assert_eq!(top["residual_after"]["per_joint"][0]["joint"], "shoulder");
}

#[test]
fn gravity_alone_is_enough_and_the_report_has_a_plot_per_joint() {
    let mut t = millimetre_table(true);
    for r in &mut t.rows {
        r.tau = None; // g only
    }
    let path = temp("mm-g.csv");
    std::fs::write(&path, t.to_csv().unwrap()).unwrap();
    let report = temp("mm.md");
    let (code, out, _) = bin::semdyn(&[
        "diagnose",
        PLANAR,
        "--against",
        path.to_str().unwrap(),
        "--report",
        report.to_str().unwrap(),
    ]);
    assert_eq!(code, 1);
    assert!(out.contains("`com_in_millimetres` on `link1`"), "{out}");
    let md = std::fs::read_to_string(&report).unwrap();
    assert!(md.contains("Verdict: **explained**"));
    for j in ["shoulder", "elbow"] {
        let svg = report.with_file_name(format!("mm-plots/0-{j}.svg"));
        let text = std::fs::read_to_string(&svg).unwrap();
        assert!(text.contains("<polyline"), "{}", svg.display());
        assert!(md.contains(&format!("mm-plots/0-{j}.svg")));
    }
}

#[test]
fn the_same_model_agrees_with_exit_zero() {
    let (code, out, _) = bin::semdyn(&["diagnose", PLANAR, "--against", PLANAR, "--json"]);
    assert_eq!(code, 0, "{out}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["verdict"], "agree");
    assert!(v["max_abs_difference"].as_f64().unwrap() <= v["tolerance"].as_f64().unwrap());
}

#[test]
fn a_json_table_works_and_a_bad_table_exits_two() {
    let t = millimetre_table(false);
    let states: Vec<serde_json::Value> = t
        .rows
        .iter()
        .map(|r| serde_json::json!({"q": r.q, "qd": r.qd, "qdd": r.qdd, "tau": r.tau}))
        .collect();
    let path = temp("mm.json");
    std::fs::write(
        &path,
        serde_json::json!({"joints": t.joints, "states": states}).to_string(),
    )
    .unwrap();
    let (code, out, _) = bin::semdyn(&[
        "diagnose",
        PLANAR,
        "--against",
        path.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(code, 1);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["causes"][0]["kind"], "com_in_millimetres");

    let bad = temp("bad.csv");
    std::fs::write(&bad, "q.shoulder,q.nope,tau.shoulder\n0,0,1\n").unwrap();
    let (code, _, err) = bin::semdyn(&["diagnose", PLANAR, "--against", bad.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("q.nope"), "{err}");
    let nothing = temp("nothing.csv");
    std::fs::write(&nothing, "q.shoulder,q.elbow\n0,0\n").unwrap();
    let (code, _, err) = bin::semdyn(&["diagnose", PLANAR, "--against", nothing.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert!(err.contains("no `tau`, `g` or `M`"), "{err}");
}

#[test]
fn two_tables_are_diagnosed_against_each_other() {
    let model = planar();
    let states = sample_states(&model, 8, 3, false);
    let right = temp("right.csv");
    std::fs::write(
        &right,
        predict::table(&model, &states, false)
            .unwrap()
            .to_csv()
            .unwrap(),
    )
    .unwrap();
    let wrong = temp("wrong.csv");
    let mm = millimetre_model();
    std::fs::write(
        &wrong,
        predict::table(&mm, &states, false)
            .unwrap()
            .to_csv()
            .unwrap(),
    )
    .unwrap();
    let (code, out, _) = bin::semdyn(&[
        "diagnose",
        PLANAR,
        "--against",
        wrong.to_str().unwrap(),
        "--against",
        right.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(code, 1);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["diagnoses"].as_array().unwrap().len(), 2);
    assert_eq!(v["diagnoses"][1]["verdict"], "agree");
    let c = &v["comparisons"][0];
    assert_eq!(c["verdict"], "explained");
    assert_eq!(c["causes"][0]["kind"], "com_in_millimetres");
}

//! Conformance against the real libraries: every golden file under
//! `conformance/golden/` (written by `conformance/regenerate` from Pinocchio, Orocos
//! KDL and MuJoCo; see `conformance/README.md`) checked with
//! `semdyn::report::conformance`: all three engines against every library's τ, τ
//! with an external wrench, g, C·q̇, M and FD, each library's own link inertias
//! against semdyn's prediction of them, its refusals predicted; and the committed
//! `reports/conformance.md` is the report of exactly these files.

use std::path::PathBuf;

use semdyn::report::conformance::{
    CaseReport, check_all, check_case, golden_files, markdown, read_golden,
};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn reports() -> Vec<CaseReport> {
    check_all(&root().join("conformance/golden"), &root()).expect("every golden file reads")
}

#[test]
fn every_engine_agrees_with_every_library_and_every_difference_is_predicted() {
    let reports = reports();
    assert!(reports.len() >= 20, "only {} cases", reports.len());
    let failures: Vec<String> = reports
        .iter()
        .flat_map(|r| r.failures.iter().map(move |f| format!("{}: {f}", r.case)))
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // Every library computed (or refused, predicted) on every case; all three semdyn
    // engines ran against each on the chains, two on the trees.
    for r in &reports {
        for oracle in ["pinocchio", "kdl", "mujoco"] {
            assert!(
                r.quirks.contains_key(oracle),
                "{}: no {oracle} record",
                r.case
            );
        }
        let engines = |oracle: &str| {
            let mut e: Vec<&str> = r
                .rows
                .iter()
                .filter(|x| x.oracle == oracle && x.subject.starts_with("semdyn"))
                .map(|x| x.subject.as_str())
                .collect();
            e.dedup();
            e.len()
        };
        assert!(engines("pinocchio") >= 2, "{}", r.case);
        for row in r.rows.iter().filter(|x| x.subject.starts_with("semdyn")) {
            assert_eq!(row.states, r.states, "{}: {row:?}", r.case);
        }
    }
    let compared: usize = reports
        .iter()
        .flat_map(|r| &r.rows)
        .filter(|x| x.subject.starts_with("semdyn"))
        .map(|x| x.states)
        .sum();
    assert!(compared > 3000, "{compared} comparisons");
}

#[test]
fn the_known_differences_are_findings_not_failures() {
    let reports = reports();
    let case = |name: &str| {
        reports
            .iter()
            .find(|r| r.case == name)
            .unwrap_or_else(|| panic!("no case {name}"))
    };
    let has = |name: &str, needle: &str| {
        let r = case(name);
        assert!(
            r.findings.iter().any(|f| f.contains(needle)),
            "{name}: no finding with {needle:?} in {:#?}",
            r.findings
        );
    };
    // MuJoCo refuses a moving body without mass (M5), as the lint predicts (L35).
    has("synthetic_massless_moving", "mujoco refuses the model");
    has("synthetic_massless_moving", "lint L35");
    // KDL cannot hold a tree whose moving joints are on two branches.
    has("youbot_description", "kdl refuses the model");
    has("synthetic_tree", "kdl refuses the model");
    // KDL's chain drops the gripper's second finger; predicted on the same chain.
    has("youbot_store_gripper", "drops gripper_finger_link_r");
    // The root link's inertia: dropped by KDL, kept on Pinocchio's universe.
    has("youbot_store", "kdl_parser drops it (K1)");
    assert!(reports.iter().all(CaseReport::agrees));
}

#[test]
fn a_corrupted_golden_value_is_a_failure_naming_it() {
    let path = golden_files(&root().join("conformance/golden"))
        .expect("files")
        .into_iter()
        .find(|p| p.ends_with("panda7.json"))
        .expect("panda7.json");
    let mut golden = read_golden(&path).expect("golden");
    golden.oracles.get_mut("kdl").expect("kdl").results[3].g[2] += 1e-6;
    let r = check_case(&golden, &root()).expect("checks");
    assert!(!r.agrees());
    assert!(
        r.failures.iter().any(|f| f.contains("vs kdl: g differs")),
        "{:#?}",
        r.failures
    );
}

#[test]
fn the_committed_report_is_the_report_of_the_golden_files() {
    let committed = std::fs::read_to_string(root().join("reports/conformance.md"))
        .expect("reports/conformance.md is committed");
    let now = markdown(&reports());
    assert!(
        committed == now,
        "reports/conformance.md is stale: regenerate it with \
         `cargo run --release -- conformance --report reports/conformance.md`"
    );
}

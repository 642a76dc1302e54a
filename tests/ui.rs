//! Compile-time enforcement: every rule that can be violated in code is a compile error
//! whose message names the rule (trybuild, pinned `.stderr` in `tests/ui/`), and the
//! correct forms compile (`tests/ui/pass/`); the sealing holds (`tests/soundness/`); the
//! typed youBot chain checks every link (`tests/chain_ui/`).
//!
//! The snapshots are exact compiler output of the pinned toolchain
//! (`rust-toolchain.toml`). After an intended change of a message, regenerate them with
//! `TRYBUILD=overwrite cargo test --test ui` and review the diff.

use std::collections::BTreeSet;
use std::fs;
use std::path::Path;

use semdyn::semantics::{Enforcement, RULES, RuleId};

#[test]
fn compile_fail_and_pass_cases() {
    let cases = trybuild::TestCases::new();
    cases.compile_fail("tests/ui/*.rs");
    cases.pass("tests/ui/pass/*.rs");
    // Soundness: the doors that would let a wrong relation compile are shut.
    cases.compile_fail("tests/soundness/*.rs");
    // Model and format conversions written with the role markers: a conversion whose
    // frames do not chain does not compile.
    cases.compile_fail("tests/formats_ui/*.rs");
    // A robot's chain written with a marker per link (the youBot arm): handing a
    // joint's step another link's values does not compile.
    cases.compile_fail("tests/chain_ui/*.rs");
}

/// The stems of the compile-fail cases, e.g. `T2_point_mismatch`.
fn case_stems() -> Vec<String> {
    let mut stems: Vec<String> = fs::read_dir("tests/ui")
        .expect("tests/ui exists")
        .filter_map(|e| {
            let path = e.ok()?.path();
            (path.extension()? == "rs").then(|| path.file_stem()?.to_str().map(str::to_owned))?
        })
        .collect();
    stems.sort();
    stems
}

#[test]
fn every_compile_time_rule_has_a_case_named_after_it() {
    let stems = case_stems();
    assert!(stems.len() >= 25, "only {} compile-fail cases", stems.len());
    for rule in RULES {
        // G3 is the typed/checked boundary: runtime only by nature.
        if rule.enforcement != Enforcement::Checked || rule.id == RuleId::G3 {
            continue;
        }
        let prefix = format!("{}_", rule.id);
        assert!(
            stems.iter().any(|s| s.starts_with(&prefix)),
            "rule {} has no compile-fail case tests/ui/{prefix}*.rs",
            rule.id
        );
    }
    for stem in &stems {
        let id = stem.split('_').next().unwrap_or_default();
        assert!(
            RuleId::parse(id).is_some(),
            "{stem}.rs is not named after a rule"
        );
    }
}

#[test]
fn every_witness_is_exercised_and_every_snapshot_names_its_rule() {
    let mut seen = BTreeSet::new();
    for stem in case_stems() {
        let stderr_path = Path::new("tests/ui").join(format!("{stem}.stderr"));
        let stderr = fs::read_to_string(&stderr_path)
            .unwrap_or_else(|_| panic!("{} is missing", stderr_path.display()));
        let id = stem.split('_').next().unwrap_or_default();
        assert!(
            stderr
                .lines()
                .any(|l| l.starts_with("error") && l.contains(id)),
            "{stem}.stderr has no error message naming {id}"
        );
        for rule in RULES {
            for check in rule.checks {
                if stderr.contains(&format!("`{}<", check.witness))
                    || stderr.contains(&format!("`{}`", check.witness))
                {
                    let _ = seen.insert(check.witness);
                }
            }
        }
    }
    let missing: Vec<_> = RULES
        .iter()
        .flat_map(|r| r.checks)
        .map(|c| c.witness)
        .filter(|w| !seen.contains(w))
        .collect();
    assert!(
        missing.is_empty(),
        "witnesses with no compile-fail case: {missing:?}"
    );
}

#[test]
fn every_compile_fail_case_has_a_runtime_twin() {
    let twins = fs::read_to_string("tests/twin.rs").expect("tests/twin.rs exists");
    for stem in case_stems() {
        let name = format!("fn {}()", stem.to_lowercase());
        assert!(
            twins.contains(&name),
            "tests/twin.rs has no `{name}` for tests/ui/{stem}.rs"
        );
    }
}

//! The adversarial suite: one-mistake programs written as a user would write them
//! (`tests/adversarial/*.rs`), each refused by the compiler with an error that names
//! the rule it breaks (its `.stderr` is pinned), and the legitimate programs those
//! refusals could break (`tests/adversarial/pass/*.rs`), which compile and run.
//! `tests/adversarial/mismatch/` holds the mistakes that are a false claim in a type
//! annotation (a result annotated with the wrong relation, a value retagged by a
//! `let`): the compiler refuses them as a type mismatch naming both relations, not a
//! rule, since no operation is involved. The mistakes the checked twin refuses at
//! runtime are tests of `tests/twin.rs` and `tests/adversarial_runtime.rs`.
//!
//! After an intended change of a message: `TRYBUILD=overwrite cargo test --test
//! adversarial`, then review the diff.

use std::fs;
use std::path::Path;

#[test]
fn every_mistake_is_refused_and_every_legitimate_use_compiles() {
    let cases = trybuild::TestCases::new();
    cases.compile_fail("tests/adversarial/*.rs");
    cases.compile_fail("tests/adversarial/mismatch/*.rs");
    cases.pass("tests/adversarial/pass/*.rs");
}

/// Whether `word` is a rule ID (`T2`, `A1`) or starts with one followed by a name
/// (`T1Negation`, `T7EmptySum<…>`, the bounds the refusals are made of).
fn is_rule(word: &str, named: bool) -> bool {
    let b = word.as_bytes();
    let id = b.len() >= 2 && b[0].is_ascii_uppercase() && b[1].is_ascii_digit();
    if named {
        id && b.get(2).is_some_and(u8::is_ascii_uppercase)
    } else {
        id && b.len() == 2
    }
}

/// Whether compiler output names a rule: an error message starting with rule IDs
/// (`T2:`, `A1/I1:`, `evaluation panicked: G4:`), or a bound named after one in
/// backticks (`T1Negation`) where the compiler shows no custom message.
fn names_a_rule(stderr: &str) -> bool {
    stderr.lines().any(|line| {
        let message = line
            .strip_prefix("error")
            .and_then(|rest| rest.split_once(": "))
            .map(|(_, m)| m.strip_prefix("evaluation panicked: ").unwrap_or(m));
        let by_message = message
            .and_then(|m| m.split_once(':'))
            .is_some_and(|(head, _)| head.split('/').all(|w| is_rule(w, false)));
        let by_bound = line
            .split('`')
            .skip(1)
            .step_by(2)
            .any(|quoted| is_rule(quoted.split('<').next().unwrap_or(""), true));
        by_message || by_bound
    })
}

#[test]
fn every_refusal_names_its_rule() {
    let dir = Path::new("tests/adversarial");
    let mut stems = Vec::new();
    for entry in fs::read_dir(dir).expect("tests/adversarial exists") {
        let path = entry.expect("readable").path();
        if path.extension().is_some_and(|e| e == "rs") {
            stems.push(path.file_stem().unwrap().to_string_lossy().into_owned());
        }
    }
    stems.sort();
    assert!(
        stems.len() >= 100,
        "only {} adversarial programs",
        stems.len()
    );
    for stem in &stems {
        let stderr = fs::read_to_string(dir.join(format!("{stem}.stderr")))
            .unwrap_or_else(|_| panic!("tests/adversarial/{stem}.stderr is missing"));
        assert!(
            names_a_rule(&stderr),
            "tests/adversarial/{stem}.stderr names no rule"
        );
    }
}

#[test]
fn the_mismatches_name_no_rule_and_the_detector_tells_them_apart() {
    // A type annotation that makes a false claim is refused as a type mismatch (or an
    // inference or conversion error) with both relations spelled out; if one of these
    // starts naming a rule it belongs with the others.
    let dir = Path::new("tests/adversarial/mismatch");
    let mut n = 0;
    for entry in fs::read_dir(dir).expect("tests/adversarial/mismatch exists") {
        let path = entry.expect("readable").path();
        if path.extension().is_some_and(|e| e == "stderr") {
            let stderr = fs::read_to_string(&path).expect("readable");
            assert!(stderr.starts_with("error"), "{}", path.display());
            assert!(!names_a_rule(&stderr), "{} names a rule", path.display());
            n += 1;
        }
    }
    assert!(n > 0);
    assert!(names_a_rule(
        "error[E0277]: T2: velocity reference points differ"
    ));
    assert!(names_a_rule(
        "error[E0080]: evaluation panicked: G4: the runtime name"
    ));
    assert!(names_a_rule(
        "note: `Twist<P>` does not implement `T1Negation`"
    ));
    assert!(!names_a_rule("error[E0308]: mismatched types"));
}

//! `semdyn conformance --engine-cmd`: the external protocol with a program that needs
//! no Python (tests/data/referee/planar2_gravity.sh, in sh and awk): a right program
//! conforms (exit 0), a wrong one is caught and named (exit 1), and a program that
//! exits, hangs, prints something else or answers another request is an error naming
//! the command (exit 2), never a hang or a panic. The same protocol against the real
//! Pinocchio is CI's live job (conformance/referee/check-live).

#[path = "support/bin.rs"]
mod bin;

use bin::semdyn;

const ENGINE: &str = "tests/data/referee/planar2_gravity.sh";

#[test]
fn a_right_program_conforms() {
    let (code, out, err) = semdyn(&[
        "conformance",
        "--engine-cmd",
        ENGINE,
        "--case",
        "synthetic_planar2",
    ]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(
        out.contains(
            "`planar2 in awk` against semdyn on `synthetic_planar2` (20 states): conforms"
        ),
        "{out}"
    );
    assert!(
        out.contains("not computed: tau, M, c, fd, pose, jacobian"),
        "{out}"
    );
    // On seeded states of a model file too.
    let (code, out, err) = semdyn(&[
        "conformance",
        "--engine-cmd",
        ENGINE,
        "--model",
        "models/synthetic/planar2.urdf",
        "--states",
        "6",
    ]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.contains("(6 states): conforms"), "{out}");
}

#[test]
fn a_wrong_program_is_caught_and_named() {
    let cmd = format!("{ENGINE} 1000");
    let (code, out, err) = semdyn(&[
        "conformance",
        "--engine-cmd",
        &cmd,
        "--case",
        "synthetic_planar2",
        "--json",
    ]);
    assert_eq!(code, 1, "{out}{err}");
    let j: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(j["passed"], false);
    assert_eq!(j["finding"]["kind"], "model");
    let cause = &j["finding"]["diagnosis"]["causes"][0];
    assert_eq!(cause["kind"], "mass_in_grams");
    assert_eq!(cause["subject"][0], "link2");
    assert_eq!(cause["parameters"]["scale"], 1000.0);
    assert!(cause["residual_after"]["max"].as_f64().unwrap() < 1e-9);
    // Each library's numbers are there for the case's states.
    let oracles = j["checks"][0]["oracles"].as_array().unwrap();
    assert_eq!(oracles.len(), 3);
}

fn fails_with(command: &str, extra: &[&str], expected: &str) {
    let mut args = vec![
        "conformance",
        "--engine-cmd",
        command,
        "--case",
        "synthetic_planar2",
    ];
    args.extend_from_slice(extra);
    let (code, out, err) = semdyn(&args);
    assert_eq!(code, 2, "{command}: {out}{err}");
    assert!(err.contains(expected), "{command}: {err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn a_broken_program_is_an_error_naming_it() {
    fails_with(
        "true",
        &[],
        "`true` closed its output before answering the hello",
    );
    fails_with(
        "echo hello",
        &[],
        "`echo hello`, line 1 of its output: not JSON",
    );
    fails_with("echo '[1]'", &[], "not a JSON object");
    fails_with(
        r#"echo '{"angles": "grad"}'"#,
        &[],
        "field `angles` must be \"rad\" or \"deg\"",
    );
    fails_with(
        r#"echo '{"computes": ["torque"]}'"#,
        &[],
        "field `computes` must be names among",
    );
    fails_with(
        "sleep 30",
        &["--timeout", "1"],
        "`sleep 30` did not answer the hello within 1 s",
    );
    // Answers, then stops: the first request is not answered.
    fails_with(
        r#"echo '{}'; sleep 30"#,
        &["--timeout", "1"],
        "did not answer request 0 within 1 s",
    );
    fails_with(
        r#"echo '{}'; read -r a; read -r b; echo '{"id": 5, "value": [0, 0]}'"#,
        &[],
        "answers request 5, not 0",
    );
    // What it said on its standard error comes with the error.
    fails_with(
        "echo 'ImportError: No module named pinocchio' >&2; exit 1",
        &[],
        "its standard error ended with:\nImportError: No module named pinocchio",
    );
    fails_with(
        "/no/such/program",
        &[],
        "closed its output before answering the hello",
    );
}

/// A program that computes g and answers every request `{"id": ID<answer>}`, on
/// planar2's golden states.
fn answering(answer: &str) -> (i32, String, String) {
    let cmd = format!(
        r#"read -r hello; echo '{{"computes": ["g"]}}'; while read -r l; do id=$(echo "$l" | sed 's/.*"id":\([0-9]*\).*/\1/'); echo "{{\"id\": $id{answer}}}"; done"#
    );
    semdyn(&[
        "conformance",
        "--engine-cmd",
        &cmd,
        "--case",
        "synthetic_planar2",
    ])
}

#[test]
fn a_program_that_fails_a_request_is_reported() {
    // The program's own error for a request is a problem of the report (exit 1).
    let (code, out, err) = answering(r#", \"error\": \"no gravity here\""#);
    assert_eq!(code, 1, "{out}{err}");
    assert!(out.contains("no gravity here"), "{out}");
}

#[test]
fn python_s_nan_and_float_ids_are_read() {
    // Python's json writes NaN; some JSON libraries write every number as a float.
    let (code, out, err) = answering(r#".0, \"value\": [NaN, -Infinity]"#);
    assert_eq!(code, 1, "{out}{err}");
    assert!(out.contains("g at state 0 is not finite"), "{out}");
    let (code, _, err) = semdyn(&[
        "conformance",
        "--engine-cmd",
        ENGINE,
        "--case",
        "ur5",
        "--timeout",
        "0",
    ]);
    assert_eq!(code, 2, "{err}");
}

#[test]
fn the_model_must_be_named() {
    let (code, _, err) = semdyn(&["conformance", "--engine-cmd", ENGINE]);
    assert_eq!(code, 2);
    assert!(
        err.contains("--engine-cmd needs --model FILE or --case NAME") && err.contains("ur5"),
        "{err}"
    );
    let (code, _, err) = semdyn(&["conformance", "--engine-cmd", ENGINE, "--case", "nope"]);
    assert_eq!(code, 2);
    assert!(err.contains("no shipped case is named `nope`"), "{err}");
}

//! Replays the fuzz corpora (`fuzz/corpus/TARGET/`), the inputs of every crash the
//! fuzzer found (`fuzz/regressions/TARGET/`) and the generated seeds through the
//! same target functions AFL++ runs (`fuzz/src/targets.rs`, included here), so a
//! crash found once stays fixed and CI needs no fuzzer. See `fuzz/README.md`.

#[path = "../fuzz/src/targets.rs"]
#[allow(dead_code)]
mod targets;

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn inputs(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|d| {
            d.flatten()
                .map(|e| e.path())
                .filter(|p| p.is_file())
                .collect()
        })
        .unwrap_or_default();
    files.sort();
    files
}

/// Runs every input, returning the ones that panicked with the message.
fn replay(
    target: targets::Target,
    inputs: impl IntoIterator<Item = (String, Vec<u8>)>,
) -> Vec<String> {
    let mut failed = Vec::new();
    for (name, bytes) in inputs {
        if let Err(e) = catch_unwind(AssertUnwindSafe(|| target(&bytes))) {
            let message = e
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            failed.push(format!("{name}: {message}"));
        }
    }
    failed
}

#[test]
fn every_corpus_and_regression_input_runs_without_a_panic() {
    let mut failed = Vec::new();
    let mut counts = Vec::new();
    for (name, target) in targets::TARGETS {
        let mut files = inputs(&root().join("fuzz/corpus").join(name));
        files.extend(inputs(&root().join("fuzz/regressions").join(name)));
        counts.push((name, files.len()));
        let read = files.into_iter().filter_map(|p| {
            let bytes = std::fs::read(&p).ok()?;
            Some((p.display().to_string(), bytes))
        });
        failed.extend(replay(target, read));
    }
    assert!(
        failed.is_empty(),
        "{} inputs panicked:\n{}",
        failed.len(),
        failed.join("\n")
    );
    // Every target has a corpus from the campaign (an empty directory would make
    // this test pass without replaying anything).
    for (name, n) in counts {
        assert!(
            n > 0,
            "fuzz target {name} has no corpus or regression inputs"
        );
    }
}

#[test]
fn the_seeds_run_without_a_panic_and_cover_every_target() {
    let seeds = targets::seeds(&root());
    for (name, target) in targets::TARGETS {
        let mine: Vec<(String, Vec<u8>)> = seeds
            .iter()
            .filter(|(t, _, _)| *t == name)
            .map(|(_, n, b)| (n.clone(), b.clone()))
            .collect();
        assert!(!mine.is_empty(), "no seed for fuzz target {name}");
        let failed = replay(target, mine);
        assert!(failed.is_empty(), "{name}: {}", failed.join("\n"));
    }
}

#[test]
fn the_bring_up_seed_reaches_op_and_the_recorded_frames_hold_both_directions() {
    // The frame targets' seeds are a real bring-up: the master's frames and the
    // devices' replies, in order.
    for firmware in [
        semdyn::youbot::pdo::JointFirmware::V1_48,
        semdyn::youbot::pdo::JointFirmware::V2_00,
    ] {
        let log = targets::recorded_frames(firmware);
        let sent = log.iter().filter(|(reply, _)| !reply).count();
        let replies = log.len() - sent;
        assert!(sent > 50, "{firmware:?}: only {sent} frames sent");
        assert_eq!(replies, sent, "{firmware:?}: every frame is answered");
    }
}

//! `semdyn track --bus ethercat --iface IF` end to end through the kernel: `semdyn
//! emulate --realistic` serves the arm on one end of a veth pair, the tracking check
//! runs over the other at 1 kHz of the wall clock, in a user and network namespace of
//! its own (`unshare -Urn`: no root, nothing of the machine's network touched). The
//! emulator's time moves 1 ms per process-data frame, so a loaded machine slows the
//! check but does not change its physics. Skipped, saying why, where the machine
//! forbids user namespaces.

use std::process::{Command, Stdio};
use std::time::Duration;

const INNER: &str = "SEMDYN_TRACK_VETH_INNER";
const TEST: &str = "the_tracking_check_runs_over_a_veth_pair";

#[path = "support/veth.rs"]
mod veth;

#[test]
fn the_tracking_check_runs_over_a_veth_pair() {
    if !veth::inside(TEST, INNER) {
        return;
    }
    let bin = env!("CARGO_BIN_EXE_semdyn");
    let root = env!("CARGO_MANIFEST_DIR");
    let mut emulator = Command::new(bin)
        .args([
            "emulate",
            "--iface",
            "ecs0",
            "--pose",
            "candle",
            "--commutated",
            "--clock",
            "frames",
            "--realistic",
            "--seconds",
            "120",
        ])
        .current_dir(root)
        .stdout(Stdio::null())
        .spawn()
        .expect("semdyn emulate starts");
    std::thread::sleep(Duration::from_millis(300));
    let report = std::env::temp_dir().join(format!("semdyn-track-veth-{}.md", std::process::id()));
    let out = Command::new(bin)
        .args([
            "track",
            "--bus",
            "ethercat",
            "--iface",
            "ecm0",
            "--duration",
            "3",
            "--approach-velocity",
            "1.5",
            // The emulator shares this (maybe 2-core, loaded) machine.
            "--cycle-budget-ms",
            "100",
            "--json",
            "--report",
            report.to_str().unwrap(),
        ])
        .current_dir(root)
        .output()
        .expect("semdyn track runs");
    let _ = emulator.kill();
    let _ = emulator.wait();
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stdout}\n{stderr}");
    let json: serde_json::Value = serde_json::from_str(stdout.trim()).expect(&stdout);
    assert_eq!(json["verdict"], "pass", "{json}");
    assert_eq!(json["track_cycles"], 3000);
    for j in json["joints"].as_array().unwrap() {
        assert!(j["max_abs_error"].as_f64().unwrap() < 0.05, "{j}");
    }
}

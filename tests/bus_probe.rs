//! The first contact with an arm (`bus::probe`, `semdyn probe`) against the
//! in-process emulated arm: every device's name, identity, state and layout, the
//! joints' firmware versions, the bus back in INIT, and no command reaching a joint.
//! And the identity the bring-up enforces, pinned from a probe.

#[path = "support/bin.rs"]
mod bin;

use std::sync::{Arc, Mutex};

use semdyn::bus::ethercat::{BringUpOptions, EthercatArm};
use semdyn::bus::probe::probe;
use semdyn::bus::{AlState, ArmIdentity, BusError, Device, ProductIdentity};
use semdyn::sim::esc::sii::youbot::JointFirmware;
use semdyn::sim::in_process::InProcess;
use semdyn::sim::{ArmConfig, YoubotArm};
use semdyn::youbot::ArmJoint;

fn emulated(firmware: JointFirmware) -> Arc<Mutex<YoubotArm>> {
    Arc::new(Mutex::new(
        YoubotArm::new(ArmConfig::new(firmware)).expect("the arm"),
    ))
}

fn options() -> BringUpOptions {
    BringUpOptions {
        eeprom_timeout: std::time::Duration::from_secs(2),
        pdu_timeout: std::time::Duration::from_secs(1),
        ..BringUpOptions::default()
    }
}

#[test]
fn the_probe_reports_every_device_and_leaves_the_arm_untouched_in_init() {
    for (firmware, revision, inputs, version) in [
        (JointFirmware::V1_48, 148, 20, "1610V1.48"),
        (JointFirmware::V2_00, 200, 32, "1610V2.00"),
    ] {
        let sim = emulated(firmware);
        let p = probe(InProcess::new(Arc::clone(&sim)), options()).expect("probe");
        assert_eq!(p.devices.len(), 6);
        let board = &p.devices[0];
        assert_eq!(board.found.name, "KR-843");
        assert_eq!(
            (
                board.found.vendor,
                board.found.product,
                board.found.revision
            ),
            (0x5942_0000, 843, 1)
        );
        assert_eq!((board.sizes, board.firmware.clone()), ((0, 0), None));
        for (k, d) in p.devices.iter().enumerate().skip(1) {
            assert_eq!(d.position, k);
            assert_eq!(d.found.name, "TMCM-1610");
            assert_eq!((d.found.product, d.found.revision), (1610, revision));
            assert_eq!(d.found.serial, k as u32 + 1, "the authored serials");
            assert_eq!(d.sizes, (inputs, 5), "{firmware:?} joint {k}");
            assert_eq!(d.state, AlState::SafeOp);
            assert_eq!(d.firmware, Some(Ok(version.to_string())));
        }
        assert_eq!(p.final_states, vec![AlState::Init; 6]);
        assert_eq!(p.layouts(), vec![Ok(firmware); 5]);
        // Nothing reached a joint: no process-data command latched, ever.
        let mut arm = sim.lock().expect("the emulator");
        for j in ArmJoint::ALL {
            assert_eq!(
                arm.joint_commands(j).expect("a module").commands,
                0,
                "{j:?}"
            );
        }
        assert!(p.check(Some(ArmIdentity::emulated())).is_ok());
    }
}

#[test]
fn an_identity_pinned_from_a_probe_is_enforced_by_the_bring_up() {
    let p = probe(InProcess::new(emulated(JointFirmware::V2_00)), options()).expect("probe");
    let pinned = p.identity().expect("a youBot arm whose joints agree");
    assert_eq!(
        pinned,
        ArmIdentity {
            joint: ProductIdentity {
                product: 1610,
                revision: Some(200),
            },
            ..ArmIdentity::emulated()
        }
    );
    assert_eq!(ArmIdentity::from_toml(&pinned.to_toml()), Ok(pinned));
    let bring_up = |firmware, identity| {
        EthercatArm::bring_up(
            InProcess::new(emulated(firmware)),
            BringUpOptions {
                identity: Some(identity),
                ..options()
            },
        )
    };
    assert!(bring_up(JointFirmware::V2_00, pinned).is_ok());
    // The arm's joints re-flashed to 1.48 (revision 148): refused, naming joint 1
    // and both revisions.
    match bring_up(JointFirmware::V1_48, pinned) {
        Err(BusError::Identity {
            device: Device::Joint(ArmJoint::J1),
            revision: 148,
            expected:
                ProductIdentity {
                    revision: Some(200),
                    ..
                },
            ..
        }) => {}
        other => panic!("{other:?}"),
    }
    // The probe itself reports a mismatch instead of refusing.
    let p = probe(InProcess::new(emulated(JointFirmware::V1_48)), options()).expect("probe");
    let e = p.check(Some(pinned)).expect_err("revision 148 against 200");
    assert!(e.to_string().contains("revision 148"), "{e}");
}

#[test]
fn semdyn_probe_prints_writes_the_identity_and_exits_by_the_verdict() {
    let dir = std::env::temp_dir().join(format!("semdyn-probe-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let id = dir.join("arm.toml");
    let (code, text, err) =
        bin::semdyn(&["probe", "--write-identity", id.to_str().expect("utf-8")]);
    assert_eq!(code, 0, "{text}{err}");
    assert!(
        text.contains("TMCM-1610") && text.contains("1610V2.00"),
        "{text}"
    );
    assert!(text.contains("verdict: the arm expected"), "{text}");
    let written = std::fs::read_to_string(&id).expect("the identity file");
    assert!(written.contains("revision = 200"), "{written}");
    // The 1.48 arm against the 2.00 arm's identity: exit 1, the joint and the
    // revisions named.
    let (code, text, err) = bin::semdyn(&[
        "probe",
        "--firmware",
        "1.48",
        "--identity",
        id.to_str().expect("utf-8"),
        "--json",
    ]);
    assert_eq!(code, 1, "{text}{err}");
    let v: serde_json::Value = serde_json::from_str(&text).expect("JSON");
    let why = v["verdict"]["not_expected"].as_str().expect("a reason");
    assert!(
        why.starts_with("joint 1 (TMCM-1610)") && why.contains("revision 148"),
        "{why}"
    );
    assert_eq!(v["devices"].as_array().map(Vec::len), Some(6));
    // A broken identity file, and ethercat without an interface: exit 2.
    std::fs::write(&id, "vendor = 1\n").expect("write");
    let (code, text, _) = bin::semdyn(&["probe", "--identity", id.to_str().expect("utf-8")]);
    assert_eq!(code, 2, "{text}");
    assert!(text.contains("not an arm identity file"), "{text}");
    let (code, text, _) = bin::semdyn(&["probe", "--bus", "ethercat"]);
    assert_eq!(code, 2, "{text}");
    let _ = std::fs::remove_dir_all(&dir);
}

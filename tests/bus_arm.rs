//! The arm over EtherCAT ([`EthercatArm`]) against the emulated segment: bring-up
//! with both firmware generations, discovery errors, TMCL through the raw mailbox,
//! commands and states in SI units, and every bus fault detected as a typed error
//! naming the joint or device, the next cycle working again.
//!
//! The joints run a small stand-in firmware defined here (TMCL parameters, position
//! mode as a perfect servo, settable flags): the full joint model is `semdyn::sim`'s
//! own and is tested there.

#[path = "support/first_error.rs"]
mod first_error;
use first_error::first_error;

use std::collections::HashMap;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use semdyn::bus::AlState;
use semdyn::bus::ethercat::{BringUpOptions, EthercatArm};
use semdyn::bus::{ArmBus, BusError, Device, DeviceFault, JointCommand};
use semdyn::sim::esc::sii::youbot::{self, JointFirmware};
use semdyn::sim::esc::{AlStatusCode, CycleInfo, Esc, Fault, Firmware, NoFirmware, Segment};
use semdyn::sim::in_process::InProcess;
use semdyn::youbot::ArmJoint;
use semdyn::youbot::flags::ErrorFlags;
use semdyn::youbot::modes::ControllerMode;
use semdyn::youbot::pdo::{self, JointFirmware as Layout, JointInputs};
use semdyn::youbot::tmcl::{TmclCommand, TmclReply, TmclRequest, TmclStatus, axis};

/// A joint that answers TMCL from a parameter table, moves towards a commanded
/// position at 1000 ticks a cycle (about 0.01 rad) or by 10 ticks a cycle in velocity
/// mode (reporting 150 rpm), and reports the flags (and encoder jumps) it is told to;
/// it refuses SAFE-OP → OP with 0x001D (invalid output configuration) when told to.
#[derive(Debug)]
struct StandIn {
    layout: Layout,
    parameters: HashMap<u8, i32>,
    position: i32,
    flags: Arc<Mutex<ErrorFlags>>,
    jump: Arc<Mutex<i32>>,
    refuse_op: Arc<Mutex<bool>>,
    initialising: u32,
    initialise_requested: bool,
}

impl Firmware for StandIn {
    fn al_request(&mut self, from: AlState, to: AlState) -> Result<(), AlStatusCode> {
        if (from, to) == (AlState::SafeOp, AlState::Op) && *self.refuse_op.lock().expect("refuse") {
            return Err(AlStatusCode::INVALID_OUTPUT_CONFIG);
        }
        Ok(())
    }

    fn cycle(&mut self, _: CycleInfo, outputs: &[u8], inputs: &mut [u8]) {
        if let Ok(o) = pdo::decode_outputs(outputs) {
            match o.mode {
                ControllerMode::Position => {
                    self.position += (o.value - self.position).clamp(-1000, 1000)
                }
                ControllerMode::Velocity => self.position += 10 * o.value.signum(),
                _ => {}
            }
            // Commutation initialisation takes three cycles here: in mode 7, in
            // velocity mode on fw 2.00, or after SAP 15 := 1 (fw 1.48).
            if self.initialise_requested
                || o.mode == ControllerMode::Initialize
                || (o.mode == ControllerMode::Velocity && self.layout == Layout::V2_00)
            {
                self.initialising += 1;
                if self.initialising >= 3 {
                    let mut f = self.flags.lock().expect("flags");
                    *f |= ErrorFlags::MODULE_INITIALIZED;
                }
            }
        }
        self.position += std::mem::take(&mut *self.jump.lock().expect("jump"));
        let flags = *self.flags.lock().expect("flags");
        // 10 ticks a 1 ms cycle is 150 motor rpm.
        let rpm = match pdo::decode_outputs(outputs) {
            Ok(o) if o.mode == ControllerMode::Velocity => 150 * o.value.signum(),
            _ => 0,
        };
        let i = match self.layout {
            Layout::V1_48 => JointInputs::v1_48(self.position, 0, rpm, flags, 0),
            _ => JointInputs::v2_00(self.position, 0, rpm, flags, [0; 4]),
        };
        let _ = pdo::encode_inputs(&i, inputs);
    }

    fn mailbox(&mut self, request: &[u8]) -> Option<Vec<u8>> {
        let r = TmclRequest::decode(request).ok()?;
        let version: &[u8] = match self.layout {
            Layout::V1_48 => b"1610V1.48",
            _ => b"1610V2.00",
        };
        let (status, value) = match r.command {
            TmclCommand::FirmwareVersion => return Some(version.to_vec()),
            TmclCommand::GetAxisParameter => match self.parameters.get(&r.type_number) {
                Some(v) => (TmclStatus::Ok, *v),
                None => (TmclStatus::WrongType, 0),
            },
            TmclCommand::SetAxisParameter => {
                if r.type_number == axis::INITIALIZE_JOINT && r.value == 1 {
                    self.initialise_requested = true;
                }
                let _ = self.parameters.insert(r.type_number, r.value);
                (TmclStatus::Ok, r.value)
            }
            _ => (TmclStatus::InvalidCommand, 0),
        };
        Some(TmclReply::answer(&r, 2, status, value).to_bytes().to_vec())
    }
}

/// No overrun in process; wall-time limits that only catch hangs (a loaded test
/// machine is slow). The PDU timeout stays ethercrab's: the fault tests drop replies.
fn options() -> BringUpOptions {
    BringUpOptions {
        cycle_budget: Duration::from_secs(1),
        eeprom_timeout: Duration::from_secs(2),
        ..BringUpOptions::default()
    }
}

struct Rig {
    arm: EthercatArm<InProcess>,
    segment: Arc<Mutex<Segment>>,
    flags: Vec<Arc<Mutex<ErrorFlags>>>,
    jumps: Vec<Arc<Mutex<i32>>>,
    refuse_op: Vec<Arc<Mutex<bool>>>,
}

fn rig(firmware: JointFirmware) -> Rig {
    let layout = match firmware {
        JointFirmware::V1_48 => Layout::V1_48,
        _ => Layout::V2_00,
    };
    let flags: Vec<Arc<Mutex<ErrorFlags>>> = (0..5)
        .map(|_| Arc::new(Mutex::new(ErrorFlags::MODULE_INITIALIZED)))
        .collect();
    let jumps: Vec<Arc<Mutex<i32>>> = (0..5).map(|_| Arc::new(Mutex::new(0))).collect();
    let refuse_op: Vec<Arc<Mutex<bool>>> = (0..5).map(|_| Arc::new(Mutex::new(false))).collect();
    let (f, j, o) = (flags.clone(), jumps.clone(), refuse_op.clone());
    let segment = Arc::new(Mutex::new(
        Segment::youbot_arm(firmware, |i| {
            Box::new(StandIn {
                layout,
                parameters: HashMap::from([(axis::MAXIMUM_MOTOR_CURRENT, 2000)]),
                position: 0,
                flags: Arc::clone(&f[i - 1]),
                jump: Arc::clone(&j[i - 1]),
                refuse_op: Arc::clone(&o[i - 1]),
                initialising: 0,
                initialise_requested: false,
            })
        })
        .expect("the arm"),
    ));
    let arm =
        EthercatArm::bring_up(InProcess::new(Arc::clone(&segment)), options()).expect("bring-up");
    Rig {
        arm,
        segment,
        flags,
        jumps,
        refuse_op,
    }
}

const HOLD: [JointCommand; 5] = [JointCommand::Stop; 5];

/// The first error of up to `cycles` cycles of `commands` (a fault must show within
/// that many).
#[test]
fn bring_up_picks_the_layout_from_the_input_size() {
    for (firmware, layout) in [
        (JointFirmware::V1_48, Layout::V1_48),
        (JointFirmware::V2_00, Layout::V2_00),
    ] {
        let mut r = rig(firmware);
        assert_eq!(r.arm.firmware(), layout);
        let s = r.arm.cycle(&HOLD).expect("a clean cycle");
        assert_eq!(s.working_counter, 15);
        println!(
            "{layout:?}: bring-up {:?}, cycle {:?}",
            r.arm.bring_up_time, s.round_trip
        );
    }
}

#[test]
fn an_arm_with_four_joints_is_refused_listing_what_was_found() {
    let mut seg = Segment::new();
    seg.push(Esc::new(youbot::power_board(1).expect("sii"), Box::new(NoFirmware)).expect("esc"));
    for i in 0..4 {
        seg.push(
            Esc::new(
                youbot::joint(JointFirmware::V1_48, 10 + i).expect("sii"),
                Box::new(NoFirmware),
            )
            .expect("esc"),
        );
    }
    let wire = InProcess::new(Arc::new(Mutex::new(seg)));
    match EthercatArm::bring_up(wire, options()) {
        Err(e @ BusError::Discovery { .. }) => {
            let text = e.to_string();
            assert!(
                text.contains("found KR-843, TMCM-1610, TMCM-1610, TMCM-1610, TMCM-1610"),
                "{text}"
            );
        }
        other => panic!("{other:?}"),
    }
}

/// A device that refuses one state change with an AL status code.
#[derive(Debug)]
struct Refuses(AlState, AlStatusCode);

impl Firmware for Refuses {
    fn al_request(&mut self, _: AlState, to: AlState) -> Result<(), AlStatusCode> {
        if to == self.0 { Err(self.1) } else { Ok(()) }
    }
    fn cycle(&mut self, _: CycleInfo, _: &[u8], _: &mut [u8]) {}
    fn mailbox(&mut self, _: &[u8]) -> Option<Vec<u8>> {
        None
    }
}

#[test]
fn a_device_that_refuses_a_state_is_named_with_its_code() {
    // Joint 3 (position 3) refuses PRE-OP, as a module would whose mailbox is set up
    // against its EEPROM; ethercrab waits its state timeout, and the error reads the
    // states back instead of a bare timeout.
    let seg = Segment::youbot_arm(JointFirmware::V1_48, |i| -> Box<dyn Firmware> {
        if i == 3 {
            Box::new(Refuses(
                AlState::PreOp,
                AlStatusCode::INVALID_MAILBOX_CONFIG,
            ))
        } else {
            Box::new(NoFirmware)
        }
    })
    .expect("arm");
    let options = BringUpOptions {
        state_timeout: Duration::from_millis(200),
        ..options()
    };
    match EthercatArm::bring_up(InProcess::new(Arc::new(Mutex::new(seg))), options) {
        Err(e @ BusError::StateTimeout { .. }) => {
            let BusError::StateTimeout { during, devices } = &e else {
                unreachable!()
            };
            assert_eq!(*during, "discovery");
            assert_eq!(devices.len(), 6, "{devices:?}");
            let refusing: Vec<_> = devices.iter().filter(|d| d.error).collect();
            assert_eq!(refusing.len(), 1, "{devices:?}");
            assert_eq!(
                (refusing[0].position, refusing[0].state, refusing[0].code),
                (3, AlState::Init, 0x0016)
            );
            let text = e.to_string();
            assert!(
                text.contains(
                    "during discovery, a state change did not complete in time: device 3 refused, in INIT with AL status code 0x0016"
                ),
                "{text}"
            );
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn an_arm_of_another_identity_is_refused_naming_the_device() {
    use semdyn::bus::{ArmIdentity, ProductIdentity};
    let expect = |product, revision| ArmIdentity {
        joint: ProductIdentity { product, revision },
        ..ArmIdentity::emulated()
    };
    let bring_up = |identity| {
        let seg = Segment::youbot_arm(JointFirmware::V2_00, |_| Box::new(NoFirmware)).expect("arm");
        let options = BringUpOptions {
            identity: Some(identity),
            ..options()
        };
        EthercatArm::bring_up(InProcess::new(Arc::new(Mutex::new(seg))), options)
    };
    assert!(bring_up(ArmIdentity::emulated()).is_ok());
    // Firmware 2.00's joints carry the placeholder revision 200.
    assert!(bring_up(expect(1610, Some(200))).is_ok());
    match bring_up(expect(1611, None)) {
        Err(
            e @ BusError::Identity {
                device: Device::Joint(ArmJoint::J1),
                product: 1610,
                expected: ProductIdentity { product: 1611, .. },
                ..
            },
        ) => {
            let text = e.to_string();
            assert!(
                text.starts_with("joint 1 (TMCM-1610) has vendor") && text.contains("product 1611"),
                "{text}"
            );
        }
        other => panic!("{other:?}"),
    }
    // The revision, where pinned, is checked too.
    match bring_up(expect(1610, Some(148))) {
        Err(e @ BusError::Identity { revision: 200, .. }) => {
            let text = e.to_string();
            assert!(
                text.contains("revision 200, expected vendor 0x59420000 product 1610 revision 148"),
                "{text}"
            );
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn tmcl_reads_writes_and_refusals_go_through_the_mailbox() {
    let mut r = rig(JointFirmware::V2_00);
    let v = r.arm.firmware_version(3).expect("version");
    assert_eq!((v.controller_type(), v.version()), (1610, "2.00"));
    assert_eq!(
        r.arm
            .get_parameter(2, axis::MAXIMUM_MOTOR_CURRENT)
            .expect("GAP"),
        2000
    );
    r.arm
        .set_parameter(2, axis::MAXIMUM_MOTOR_CURRENT, 1500)
        .expect("SAP");
    assert_eq!(
        r.arm
            .get_parameter(2, axis::MAXIMUM_MOTOR_CURRENT)
            .expect("GAP"),
        1500
    );
    // The other joints keep theirs.
    assert_eq!(
        r.arm
            .get_parameter(4, axis::MAXIMUM_MOTOR_CURRENT)
            .expect("GAP"),
        2000
    );
    match r.arm.get_parameter(5, 42) {
        Err(BusError::Tmcl { joint: 5, error }) => {
            assert!(error.to_string().contains("3"), "{error}");
        }
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        r.arm.get_parameter(6, 6),
        Err(BusError::NoJoint(6))
    ));
    // Cycles still run after mailbox traffic.
    let _ = r.arm.cycle(&HOLD).expect("cycle");
}

#[test]
fn a_position_command_comes_back_in_radians() {
    let mut r = rig(JointFirmware::V1_48);
    let mut cmd = HOLD;
    cmd[0] = JointCommand::Position(0.5);
    cmd[3] = JointCommand::Position(-1.2);
    let mut s = r.arm.cycle(&cmd).expect("cycle");
    for _ in 0..400 {
        s = r.arm.cycle(&cmd).expect("cycle");
    }
    // One encoder tick is about 1e-5 rad on the arm joints.
    assert!(
        (s.joints[0].position - 0.5).abs() < 2e-5,
        "{}",
        s.joints[0].position
    );
    assert!(
        (s.joints[3].position + 1.2).abs() < 2e-5,
        "{}",
        s.joints[3].position
    );
    assert_eq!(s.joints[1].position, 0.0);
    let bad = [JointCommand::Velocity(f64::NAN); 5];
    assert!(matches!(
        r.arm.cycle(&bad),
        Err(BusError::Command { joint: 1, .. })
    ));
}

#[test]
fn every_bus_fault_is_named_and_the_next_cycle_works() {
    let mut r = rig(JointFirmware::V2_00);
    let _ = r.arm.cycle(&HOLD).expect("clean");
    // A corrupted working counter.
    r.segment
        .lock()
        .expect("segment")
        .inject(Fault::WkcOffset {
            frames: 1,
            delta: -3,
        })
        .expect("fault");
    assert!(matches!(
        r.arm.cycle(&HOLD),
        Err(BusError::WorkingCounter {
            expected: 15,
            got: 12
        })
    ));
    let _ = r.arm.cycle(&HOLD).expect("recovered");
    // A lost reply: ethercrab times the cycle out; the loop lives on.
    r.segment
        .lock()
        .expect("segment")
        .inject(Fault::DropReplies { frames: 1 })
        .expect("fault");
    assert!(matches!(r.arm.cycle(&HOLD), Err(BusError::Ethercat(_))));
    let _ = r.arm.cycle(&HOLD).expect("recovered after a lost reply");
    // A joint's fault flag.
    *r.flags[2].lock().expect("flags") = ErrorFlags::MODULE_INITIALIZED | ErrorFlags::OVER_CURRENT;
    // The inputs of the cycle that sets the flag are read in the next frame.
    let seen = first_error(&mut r.arm, &HOLD, 2);
    match seen {
        Some(BusError::JointFault {
            joint: 3, flags, ..
        }) => {
            assert_eq!(flags, ErrorFlags::OVER_CURRENT)
        }
        other => panic!("{other:?}"),
    }
    *r.flags[2].lock().expect("flags") = ErrorFlags::MODULE_INITIALIZED;
    let _ = r.arm.cycle(&HOLD);
    let _ = r.arm.cycle(&HOLD).expect("flag cleared");
    // A device that falls to SAFE-OP.
    r.segment
        .lock()
        .expect("segment")
        .force_state(4, AlState::SafeOp, AlStatusCode(0x001b))
        .expect("fault");
    let seen = first_error(&mut r.arm, &HOLD, 2);
    match seen {
        Some(
            e @ BusError::DeviceState {
                device: Device::Joint(ArmJoint::J4),
                state: AlState::SafeOp,
            },
        ) => assert_eq!(e.to_string(), "joint 4 is in SAFE-OP, not OP"),
        other => panic!("{other:?}"),
    }
}

#[test]
fn recovery_names_the_device_and_the_state_it_is_stuck_in() {
    let mut r = rig(JointFirmware::V2_00);
    let _ = r.arm.cycle(&HOLD).expect("clean");
    let force = |r: &Rig, device, state, code| {
        r.segment
            .lock()
            .expect("segment")
            .force_state(device, state, code)
            .expect("fault");
    };
    // Joint 3 falls to SAFE-OP and its firmware refuses OP: it stays in SAFE-OP.
    *r.refuse_op[2].lock().expect("refuse") = true;
    force(&r, 3, AlState::SafeOp, AlStatusCode::SM_WATCHDOG);
    match r.arm.recover() {
        Err(
            e @ BusError::Recovery {
                device: Device::Joint(ArmJoint::J3),
                state: AlState::SafeOp,
                code: 0x001D,
                needs_bring_up: false,
            },
        ) => assert_eq!(
            e.to_string(),
            "cannot bring joint 3 back to OP: it is in SAFE-OP (AL status code 0x001d)"
        ),
        other => panic!("{other:?}"),
    }
    // Allowed again, it comes back; found with the refusal's code. (Recovery reads
    // every joint's flags, GAP 156: the stand-in answers it from its table.)
    *r.refuse_op[2].lock().expect("refuse") = false;
    for joint in 1..=5 {
        r.arm
            .set_parameter(joint, axis::ERROR_AND_STATUS, 0)
            .expect("SAP");
    }
    let recovery = r.arm.recover().expect("recovery");
    assert_eq!(
        recovery.devices,
        [DeviceFault {
            device: Device::Joint(ArmJoint::J3),
            state: AlState::SafeOp,
            code: 0x001D,
        }]
    );
    let _ = r.arm.cycle(&HOLD).expect("back in OP");
    // Fallen to INIT, a device has lost its SyncManager configuration: only a new
    // bring-up helps, and recovery says so without touching it.
    force(&r, 2, AlState::Init, AlStatusCode::SM_WATCHDOG);
    match r.arm.recover() {
        Err(
            e @ BusError::Recovery {
                device: Device::Joint(ArmJoint::J2),
                state: AlState::Init,
                code: 0x001B,
                needs_bring_up: true,
            },
        ) => assert!(
            e.to_string().ends_with(
                "it is in INIT (AL status code 0x001b); its configuration is gone, bring the arm up again"
            ),
            "{e}"
        ),
        other => panic!("{other:?}"),
    }
    // A state the ETG does not define, on the power board, is named by its code.
    let mut r = rig(JointFirmware::V1_48);
    force(&r, 0, AlState::Unknown(0x6), AlStatusCode::NONE);
    match r.arm.recover() {
        Err(
            e @ BusError::Recovery {
                device: Device::PowerBoard,
                state: AlState::Unknown(0x6),
                needs_bring_up: true,
                ..
            },
        ) => assert!(
            e.to_string().starts_with(
                "cannot bring the power board back to OP: it is in an unknown state 0x6"
            ),
            "{e}"
        ),
        other => panic!("{other:?}"),
    }
}

#[test]
fn an_encoder_jump_and_frozen_inputs_are_caught_within_two_cycles() {
    let mut r = rig(JointFirmware::V1_48);
    let _ = r.arm.cycle(&HOLD).expect("clean");
    let _ = r.arm.cycle(&HOLD).expect("clean");
    // Joint 2's encoder jumps by 20000 ticks (about 0.2 rad in a 1 ms cycle).
    *r.jumps[1].lock().expect("jump") = 20_000;
    let seen = first_error(&mut r.arm, &HOLD, 2);
    match seen {
        Some(BusError::EncoderJump {
            joint: 2,
            rad,
            limit,
            ..
        }) => assert!(rad > limit),
        other => panic!("{other:?}"),
    }
    let _ = r.arm.cycle(&HOLD).expect("after the jump");
    // Joint 3 is driven in velocity mode: its inputs change every cycle, until the
    // device's inputs freeze.
    let mut drive = HOLD;
    drive[2] = JointCommand::Velocity(0.2);
    for _ in 0..5 {
        let _ = r.arm.cycle(&drive).expect("moving");
    }
    let freeze = |frozen| Fault::FreezeInputs { device: 3, frozen };
    r.segment
        .lock()
        .expect("segment")
        .inject(freeze(true))
        .expect("fault");
    let seen = first_error(&mut r.arm, &drive, 3);
    assert!(
        matches!(seen, Some(BusError::StaleInputs { joint: 3, .. })),
        "{seen:?}"
    );
    // Released, the inputs are fresh again one cycle later (the firmware writes
    // them after the frame that read them); at rest, unchanging inputs are no fault.
    r.segment
        .lock()
        .expect("segment")
        .inject(freeze(false))
        .expect("fault");
    let _ = r.arm.cycle(&HOLD);
    for _ in 0..5 {
        let _ = r.arm.cycle(&HOLD).expect("at rest");
    }
}

#[test]
fn commutation_is_initialised_only_where_needed_and_only_when_asked() {
    let mut r = rig(JointFirmware::V2_00);
    for k in [1, 4] {
        *r.flags[k].lock().expect("flags") = ErrorFlags::EMPTY;
    }
    let _ = r.arm.cycle(&HOLD).expect("cycle");
    let cycles = r.arm.initialise_commutation(50).expect("initialised");
    assert!((3..10).contains(&cycles), "{cycles}");
    let s = r.arm.cycle(&HOLD).expect("cycle");
    assert!(
        s.joints
            .iter()
            .all(|j| j.flags.contains(ErrorFlags::MODULE_INITIALIZED))
    );
    // A joint that never initialises is named.
    let mut r = rig(JointFirmware::V1_48);
    *r.flags[2].lock().expect("flags") = ErrorFlags::EMPTY;
    match r.arm.initialise_commutation(2) {
        Err(BusError::NotInitialised {
            joint: 3,
            cycles: 2,
        }) => {}
        other => panic!("{other:?}"),
    }
}

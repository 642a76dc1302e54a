//! The fuzz targets: one function per parser, each taking arbitrary bytes and
//! required never to panic, hang or abort. The AFL++ binary (`src/main.rs`) runs
//! them under coverage guidance; `tests/fuzz_replay.rs` in the main crate includes
//! this file and replays every corpus and regression input through them, so a
//! crash found once stays fixed.
//!
//! Only semdyn's public API is used: what a fuzzer reaches, a user reaches.

use std::pin::pin;
use std::sync::{Arc, Mutex};
use std::task::{Context, Waker};
use std::time::Duration;

use semdyn::bus::ethercat::{BringUpOptions, EthercatArm};
use semdyn::bus::io_loop::Wire;
use semdyn::formats::table::StateTable;
use semdyn::formats::{self, Format};
use semdyn::identify::record::Record;
use semdyn::model::lint::{self, LintOptions, Severity};
use semdyn::sim::esc::sii::{SiiImage, youbot as sii_youbot};
use semdyn::sim::esc::{Esc, Firmware, NoFirmware, Segment};
use semdyn::sim::in_process::InProcess;
use semdyn::sim::{ArmConfig, JointConfig, JointModule, SingleInertia, YoubotArm};
use semdyn::youbot::ArmJoint;
use semdyn::youbot::pdo::{self, JointFirmware};
use semdyn::youbot::tmcl::{FirmwareVersion, TmclReply, TmclRequest};

/// A fuzz target: arbitrary bytes in, no panic out.
pub type Target = fn(&[u8]);

/// Every target by name, in the order of `fuzz/README.md`.
pub const TARGETS: [(&str, Target); 14] = [
    ("urdf", urdf),
    ("kdl", kdl),
    ("featherstone", featherstone),
    ("store", store),
    ("dh", dh),
    ("table", table),
    ("record", record),
    ("gains", gains),
    ("esc_frame", esc_frame),
    ("master_rx", master_rx),
    ("pdo", pdo_layouts),
    ("tmcl", tmcl),
    ("sii", sii),
    ("bring_up", bring_up),
];

/// The target named `name`.
pub fn find(name: &str) -> Option<Target> {
    TARGETS.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
}

fn text(data: &[u8]) -> Option<&str> {
    std::str::from_utf8(data).ok()
}

/// A model read in `format`, then linted; a model the lint passes is verified on
/// a few random states (every engine built and run on it).
fn model(data: &[u8], format: Format) {
    let Some(t) = text(data) else { return };
    let _ = Format::detect(t);
    let Ok(model) = formats::read_str(t, format) else {
        return;
    };
    let report = lint::lint(&model, &LintOptions::default());
    if report.count(Severity::Error) == 0 {
        let options = semdyn::verify::VerifyOptions::default().states(2);
        let _ = semdyn::verify::examine(&model, &options, |_| {});
    }
    // Writing back must not panic either (it may refuse).
    let _ = formats::write(&model, format);
}

/// URDF (XML).
pub fn urdf(data: &[u8]) {
    model(data, Format::Urdf);
}

/// KDL chain (TOML).
pub fn kdl(data: &[u8]) {
    model(data, Format::Kdl);
}

/// Featherstone model (TOML).
pub fn featherstone(data: &[u8]) {
    model(data, Format::Featherstone);
}

/// youBot-store table (TOML).
pub fn store(data: &[u8]) {
    model(data, Format::YoubotStore);
}

/// DH table (TOML).
pub fn dh(data: &[u8]) {
    model(data, Format::Dh);
}

/// The `eval`/`diagnose` state tables, CSV or JSON; a table read must read again
/// from its own CSV with the same states.
pub fn table(data: &[u8]) {
    let Some(t) = text(data) else { return };
    let Ok(table) = StateTable::parse(t) else {
        return;
    };
    let _ = table.moves();
    let _ = table.in_order(&table.joints);
    // A table with no joint names, or names a CSV column cannot hold, has no CSV
    // (a typed refusal).
    let Ok(csv) = table.to_csv() else {
        return;
    };
    let again = match StateTable::parse(&csv) {
        Ok(again) => again,
        Err(e) => panic!("the table's own CSV does not read back: {e}\n{csv}"),
    };
    assert_eq!(again.joints, table.joints, "joints lost in the CSV\n{csv}");
    assert_eq!(again.rows.len(), table.rows.len(), "states lost\n{csv}");
    for (a, b) in again.rows.iter().zip(&table.rows) {
        let same = a.q == b.q
            && a.qd == b.qd
            && a.qdd == b.qdd
            && a.tau == b.tau
            && a.g == b.g
            && a.m == b.m;
        assert!(same, "a state changed through the CSV\n{csv}");
    }
}

/// A recorded run (`semdyn track --record`), the input of `semdyn identify`.
pub fn record(data: &[u8]) {
    let Some(t) = text(data) else { return };
    let Ok(record) = Record::from_csv(t) else {
        return;
    };
    let _ = record.dt();
    for j in 0..semdyn::youbot::JOINT_COUNT {
        let _ = record.motor_torque(j);
    }
}

/// A tracking gains file (TOML).
pub fn gains(data: &[u8]) {
    let Some(t) = text(data) else { return };
    if let Ok(g) = semdyn::control::tracking::Gains::from_toml(t) {
        let _ = g.cascade();
        let again = semdyn::control::tracking::Gains::from_toml(&g.to_toml());
        assert!(again.is_ok(), "the gains' own TOML does not read back");
    }
}

/// Splits `data` into frames: each a little-endian u16 length and that many bytes
/// (the last one takes what is left).
fn frames(data: &[u8]) -> impl Iterator<Item = &[u8]> {
    let mut rest = data;
    std::iter::from_fn(move || {
        if rest.is_empty() {
            return None;
        }
        if rest.len() < 2 {
            let f = rest;
            rest = &[];
            return Some(f);
        }
        let n = usize::from(u16::from_le_bytes([rest[0], rest[1]])).min(rest.len() - 2);
        let f = &rest[2..2 + n];
        rest = &rest[2 + n..];
        Some(f)
    })
}

/// The emulated arm's frame and datagram parser and everything behind it (the
/// ESCs' registers, SII engine, mailboxes, FMMUs, the joint firmware): a sequence
/// of frames (see [`frames`]) into a whole emulated arm, 1 ms of virtual time with
/// each process-data frame. The first byte picks the firmware generation.
pub fn esc_frame(data: &[u8]) {
    let Some((&first, rest)) = data.split_first() else {
        return;
    };
    let firmware = firmware_of(first);
    // Time moves 1 ms with each process-data frame, as when a master cycles.
    let config = ArmConfig::new(firmware).time_per_cycle(Duration::from_millis(1));
    let Ok(mut arm) = YoubotArm::new(config) else {
        panic!("the default emulated arm does not build");
    };
    for frame in frames(rest) {
        let mut buf = frame.to_vec();
        let _ = arm.process_frame(&mut buf);
    }
}

/// The firmware generation a fuzzed byte picks (its lowest bit).
fn firmware_of(byte: u8) -> JointFirmware {
    if byte & 1 == 0 {
        JointFirmware::V1_48
    } else {
        JointFirmware::V2_00
    }
}

/// ethercrab's storage, split once per thread and kept: its receive path is what
/// is fuzzed, not its set-up.
struct Master {
    md: ethercrab::MainDevice<'static>,
    tx: ethercrab::PduTx<'static>,
    rx: ethercrab::PduRx<'static>,
}

thread_local! {
    static MASTER: std::cell::RefCell<Option<Master>> = const { std::cell::RefCell::new(None) };
}

fn master() -> Master {
    let storage: &'static ethercrab::PduStorage<4, { ethercrab::PduStorage::element_size(1100) }> =
        Box::leak(Box::new(ethercrab::PduStorage::new()));
    let Ok((tx, rx, pdu_loop)) = storage.try_split() else {
        panic!("a new PduStorage splits");
    };
    let md = ethercrab::MainDevice::new(
        pdu_loop,
        ethercrab::Timeouts::default(),
        ethercrab::MainDeviceConfig::default(),
    );
    Master { md, tx, rx }
}

/// The master's receive path: one datagram sent by ethercrab (the command picked by
/// the first byte), and a reply made from the input fed back into ethercrab's
/// `PduRx` and the datagram's future polled for its answer. The second byte picks
/// how the reply is made: the input as the whole frame, or the sent frame as a
/// device would return it with the input's (offset, value) pairs written over it,
/// cut to a length; bit 2 feeds the same reply twice (a duplicate).
pub fn master_rx(data: &[u8]) {
    let [command, mode, cut, edits @ ..] = data else {
        return;
    };
    MASTER.with(|m| {
        let mut m = m.borrow_mut();
        let m = m.get_or_insert_with(master);
        let mut cx = Context::from_waker(Waker::noop());
        macro_rules! exchange {
            ($fut:expr) => {{
                let mut fut = pin!($fut);
                if fut.as_mut().poll(&mut cx).is_ready() {
                    return;
                }
                let mut sent = Vec::new();
                while let Some(frame) = m.tx.next_sendable_frame() {
                    let _ = frame.send_blocking(|bytes| {
                        sent = bytes.to_vec();
                        Ok(bytes.len())
                    });
                }
                let reply = reply_from(&sent, *mode, *cut, edits);
                let _ = m.rx.receive_frame(&reply);
                let _ = fut.as_mut().poll(&mut cx);
                if mode & 4 != 0 {
                    let _ = m.rx.receive_frame(&reply);
                }
                // Dropping the future gives its frame slot back, answered or not.
            }};
        }
        use ethercrab::Command;
        match command % 4 {
            0 => exchange!(Command::fprd(0x1001, 0x0130).receive::<u16>(&m.md)),
            1 => exchange!(Command::brd(0x0000).receive_slice(&m.md, 2)),
            2 => exchange!(Command::fprd(0x1002, 0x1000).receive::<[u8; 32]>(&m.md)),
            _ => exchange!(
                Command::lrw(0)
                    .with_wkc(15)
                    .send_receive_slice(&m.md, [0u8; 74])
            ),
        }
    });
}

fn reply_from(sent: &[u8], mode: u8, cut: u8, edits: &[u8]) -> Vec<u8> {
    if mode & 1 == 0 || sent.len() < 14 {
        return edits.to_vec();
    }
    let mut reply = sent.to_vec();
    // A device sets the U/L bit of the source address on the way (ethercrab ignores
    // its own frames otherwise).
    reply[6] |= 0x02;
    for pair in edits.chunks_exact(2) {
        let at = usize::from(pair[0]) % reply.len();
        reply[at] = pair[1];
    }
    if mode & 2 != 0 {
        reply.truncate(usize::from(cut) % (reply.len() + 1));
    }
    reply
}

/// The joints' process data, both layouts, both ways: what the master decodes every
/// cycle and what the emulated module reads.
pub fn pdo_layouts(data: &[u8]) {
    for firmware in [JointFirmware::V1_48, JointFirmware::V2_00] {
        if let Ok(inputs) = pdo::decode_inputs(data, firmware) {
            let mut out = vec![0u8; data.len()];
            if pdo::encode_inputs(&inputs, &mut out).is_ok() {
                assert_eq!(
                    pdo::decode_inputs(&out, firmware).ok(),
                    Some(inputs),
                    "joint inputs do not round-trip"
                );
            }
        }
    }
    let _ = JointFirmware::from_input_len(data.len());
    if let Ok(outputs) = pdo::decode_outputs(data) {
        let mut out = vec![0u8; data.len()];
        if pdo::encode_outputs(&outputs, &mut out).is_ok() {
            assert_eq!(
                pdo::decode_outputs(&out).ok(),
                Some(outputs),
                "joint outputs do not round-trip"
            );
        }
    }
}

/// The TMCL mailbox: requests and replies decoded and checked as the master does,
/// the firmware-version string parsed, and the input given to an emulated joint
/// module's mailbox as a request (each 8-byte chunk in turn).
pub fn tmcl(data: &[u8]) {
    let request = TmclRequest::decode(data);
    if let Ok(reply) = TmclReply::decode(data)
        && let Ok(request) = &request
    {
        let _ = reply.check(request);
    }
    let _ = FirmwareVersion::parse(data).map(|v| (v.firmware(), v.version().len()));
    let Some((&first, rest)) = data.split_first() else {
        return;
    };
    let firmware = firmware_of(first);
    let joint = ArmJoint::from_index(usize::from(first >> 1) % 5).unwrap_or(ArmJoint::J1);
    let mut module = JointModule::new(
        joint,
        firmware,
        JointConfig::arm(joint),
        Box::new(SingleInertia::new(joint, 0.01, 0.0)),
    );
    for chunk in rest.chunks(8) {
        if let Some(reply) = module.mailbox(chunk) {
            let _ = TmclReply::decode(&reply);
        }
        module.advance(Duration::from_millis(1), Duration::from_millis(1));
    }
}

/// The SII/EEPROM image reader: every accessor on an arbitrary image, and an ESC
/// built on it.
pub fn sii(data: &[u8]) {
    let Ok(image) = SiiImage::from_bytes(data) else {
        return;
    };
    let _ = (image.alias(), image.identity(), image.mailbox());
    let _ = image.categories().count();
    let _ = image.sync_managers();
    for kind in [0x32, 0x33] {
        for pdo in image.pdos(kind) {
            let _ = image.pdo_bytes(kind, pdo.sync_manager);
        }
    }
    let _ = image.strings();
    let mut out = [0u8; 8];
    image.read_into(image.as_bytes().len() / 2, &mut out);
    let _ = Esc::new(image, Box::new(NoFirmware));
}

/// The master's SII reader and bring-up checks (ethercrab's EEPROM reads, semdyn's
/// names, identities and layouts) against an emulated arm one of whose devices has
/// the input as its EEPROM (the first byte picks the device). Bring-up must end in
/// an arm or a typed error.
pub fn bring_up(data: &[u8]) {
    let Some((&first, image)) = data.split_first() else {
        return;
    };
    let Ok(fuzzed) = SiiImage::from_bytes(image) else {
        return;
    };
    let firmware = JointFirmware::V1_48;
    let position = usize::from(first) % 6;
    let mut segment = Segment::new();
    for i in 0..6 {
        let sii = if i == position {
            fuzzed.clone()
        } else if i == 0 {
            sii_youbot::power_board(1).expect("the authored power board image builds")
        } else {
            sii_youbot::joint(firmware, i as u32 + 1).expect("the authored joint image builds")
        };
        let firmware: Box<dyn Firmware> = if i == 0 {
            Box::new(NoFirmware)
        } else {
            let joint = ArmJoint::from_index(i - 1).unwrap_or(ArmJoint::J1);
            Box::new(JointModule::new(
                joint,
                firmware,
                JointConfig::arm(joint),
                Box::new(SingleInertia::new(joint, 0.01, 0.0)),
            ))
        };
        let Ok(esc) = Esc::new(sii, firmware) else {
            return;
        };
        segment.push(esc);
    }
    let wire = InProcess::new(Arc::new(Mutex::new(segment)));
    let options = BringUpOptions {
        pdu_timeout: Duration::from_millis(5),
        eeprom_timeout: Duration::from_millis(20),
        // The emulated devices change state within a frame or two; a fuzzed image
        // that leaves one short of a state would otherwise wait ethercrab's 5 s.
        state_timeout: Duration::from_millis(200),
        ..BringUpOptions::default()
    };
    let _ = EthercatArm::bring_up(wire, options);
}

/// A wire that records every frame sent and every reply received, for the seeds
/// of the frame targets.
pub struct Recording<W: Wire> {
    inner: W,
    /// The frames, in order: `true` for a reply.
    pub log: Arc<Mutex<Vec<(bool, Vec<u8>)>>>,
}

impl<W: Wire> Recording<W> {
    /// Records what passes through `inner`.
    pub fn new(inner: W) -> Self {
        Recording {
            inner,
            log: Arc::new(Mutex::new(Vec::new())),
        }
    }
}

impl<W: Wire> Wire for Recording<W> {
    fn send(&mut self, frame: &[u8]) -> std::io::Result<()> {
        if let Ok(mut log) = self.log.lock() {
            log.push((false, frame.to_vec()));
        }
        self.inner.send(frame)
    }

    fn receive(&mut self, buf: &mut [u8]) -> std::io::Result<Option<usize>> {
        let n = self.inner.receive(buf)?;
        if let (Some(n), Ok(mut log)) = (n, self.log.lock()) {
            log.push((true, buf[..n].to_vec()));
        }
        Ok(n)
    }
}

/// The frames of a real bring-up of the emulated arm on `firmware` and 20 cycles,
/// as (reply?, bytes).
pub fn recorded_frames(firmware: JointFirmware) -> Vec<(bool, Vec<u8>)> {
    use semdyn::bus::{ArmBus, JointCommand};
    let arm = YoubotArm::new(ArmConfig::new(firmware).time_per_cycle(Duration::from_millis(1)))
        .expect("the default emulated arm builds");
    let wire = Recording::new(InProcess::new(Arc::new(Mutex::new(arm))));
    let log = Arc::clone(&wire.log);
    let mut bus =
        EthercatArm::bring_up(wire, BringUpOptions::default()).expect("the emulated arm comes up");
    for _ in 0..20 {
        let _ = bus.cycle(&[JointCommand::Stop; semdyn::youbot::JOINT_COUNT]);
    }
    drop(bus);
    log.lock().map(|l| l.clone()).unwrap_or_default()
}

/// Seeds for every target, as (target, name, bytes): the model files and tables
/// under `tests/data/` and `models/` (found from `root`, the main crate), frames
/// recorded from a bring-up, the authored SII images, TMCL requests.
pub fn seeds(root: &std::path::Path) -> Vec<(&'static str, String, Vec<u8>)> {
    let mut out = Vec::new();
    let mut files = Vec::new();
    for dir in ["tests/data", "models"] {
        collect(&root.join(dir), &mut files);
    }
    files.sort();
    for path in files {
        let Ok(bytes) = std::fs::read(&path) else {
            continue;
        };
        let name = path
            .strip_prefix(root)
            .unwrap_or(&path)
            .display()
            .to_string()
            .replace('/', "_");
        let p = path.to_string_lossy();
        let target = if p.ends_with(".urdf") || p.ends_with(".xml") {
            "urdf"
        } else if p.ends_with(".kdl.toml") {
            "kdl"
        } else if p.ends_with(".featherstone.toml") {
            "featherstone"
        } else if p.ends_with(".store.toml") {
            "store"
        } else if p.ends_with(".dh.toml") {
            "dh"
        } else if p.ends_with(".toml") {
            match std::str::from_utf8(&bytes).ok().and_then(Format::detect) {
                Some(Format::YoubotStore) => "store",
                Some(Format::Kdl) => "kdl",
                Some(Format::Featherstone) => "featherstone",
                Some(Format::Dh) => "dh",
                _ => continue,
            }
        } else if p.ends_with(".csv") || p.ends_with(".json") {
            // Large tables cut to a few states, as CSV: AFL++ wants small seeds.
            let Some(mut t) = text(&bytes).and_then(|t| StateTable::parse(t).ok()) else {
                continue;
            };
            t.rows.truncate(3);
            if bytes.len() < 16 * 1024 {
                out.push(("table", name.clone(), bytes));
            }
            if let Ok(csv) = t.to_csv() {
                out.push(("table", format!("{name}.cut.csv"), csv.into_bytes()));
            }
            continue;
        } else {
            continue;
        };
        out.push((target, name, bytes));
    }
    for (name, table) in [
        ("gravity.csv", "q.a,q.b,g.a,g.b\n0.1,0.2,-1.5,-0.5\n"),
        (
            "full.csv",
            "# a comment\nq.a,q.b,qd.a,qd.b,qdd.a,qdd.b,tau.a,tau.b,M.a.a,M.a.b,M.b.a,M.b.b,w.l2.fx,w.l2.mz\n\
             0.1,0.2,0.3,0.4,0.5,0.6,1,2,3,0.1,0.1,1,0.5,-0.25\n-1,1e-3,0,0,0,0,1.5,-2.5,2,0,0,2,0,0\n",
        ),
        (
            "states.json",
            r#"{"joints":["a","b"],"states":[{"q":[1,2],"qd":[0,1],"qdd":[1,0],"tau":[3,4],"g":[3,4],"M":[[1,0],[0,2]],"external":[{"link":"l2","force":[0,0,1],"moment":[0,1,0]}]},{"q":[0,0],"M":[1,0,0,1]}]}"#,
        ),
    ] {
        out.push(("table", name.into(), table.as_bytes().to_vec()));
    }
    let mut record = String::from("t,phase");
    for quantity in ["q_d", "qd_d", "q", "qd", "tau", "tau_model", "current"] {
        for j in 1..=5 {
            record.push_str(&format!(",{quantity}{j}"));
        }
    }
    record.push('\n');
    for k in 0..4 {
        record.push_str(&format!("{:.3},track", f64::from(k) * 1e-3));
        for c in 0..35 {
            record.push_str(&format!(
                ",{:.3}",
                0.1 * f64::from(c % 7) + 0.01 * f64::from(k)
            ));
        }
        record.push('\n');
    }
    out.push(("record", "four_rows.csv".into(), record.into_bytes()));
    out.push((
        "gains",
        "thesis.toml".into(),
        semdyn::control::tracking::Gains::thesis()
            .to_toml()
            .into_bytes(),
    ));
    for firmware in [JointFirmware::V1_48, JointFirmware::V2_00] {
        let tag = if firmware == JointFirmware::V1_48 {
            "v148"
        } else {
            "v200"
        };
        let log = recorded_frames(firmware);
        // The master's frames in order, as one session for the emulator.
        let mut session = vec![u8::from(firmware == JointFirmware::V2_00)];
        for (_, f) in log.iter().filter(|(reply, _)| !reply) {
            session.extend_from_slice(&(f.len() as u16).to_le_bytes());
            session.extend_from_slice(f);
        }
        out.push(("esc_frame", format!("bring_up_{tag}"), session));
        // Replies as whole frames for the master's receive path.
        for (k, (_, f)) in log.iter().filter(|(reply, _)| *reply).take(40).enumerate() {
            let mut input = vec![k as u8, 0, 0];
            input.extend_from_slice(f);
            out.push(("master_rx", format!("reply_{tag}_{k:03}"), input));
            if f.len() >= 30 && f.len() <= 200 {
                out.push(("pdo", format!("payload_{tag}_{k:03}"), f[30..].to_vec()));
            }
        }
        let image = sii_youbot::joint(firmware, 2).expect("the authored joint image builds");
        out.push(("sii", format!("joint_{tag}"), image.as_bytes().to_vec()));
        let mut b = vec![1u8];
        b.extend_from_slice(image.as_bytes());
        out.push(("bring_up", format!("joint_{tag}"), b));
    }
    let board = sii_youbot::power_board(1).expect("the authored power board image builds");
    out.push(("sii", "power_board".into(), board.as_bytes().to_vec()));
    for k in 0..4u8 {
        out.push(("master_rx", format!("edit_{k}"), vec![k, 1, 0, 8, 0x55]));
    }
    out.push((
        "pdo",
        "outputs".into(),
        pdo::JointOutputs::new(semdyn::youbot::ControllerMode::Position, 0)
            .to_bytes()
            .to_vec(),
    ));
    use semdyn::youbot::tmcl::TmclCommand;
    let mut tmcl = vec![0u8];
    for (command, parameter, value) in [
        (TmclCommand::FirmwareVersion, 0, 0),
        (TmclCommand::GetAxisParameter, 1, 0),
        (TmclCommand::SetAxisParameter, 158, 1),
        (TmclCommand::SetAxisParameter, 29, 0),
        (TmclCommand::GetAxisParameter, 248, 0),
    ] {
        tmcl.extend_from_slice(&TmclRequest::new(1, command, parameter, 0, value).to_bytes());
    }
    out.push(("tmcl", "requests".into(), tmcl));
    out
}

fn collect(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            collect(&p, out);
        } else {
            out.push(p);
        }
    }
}

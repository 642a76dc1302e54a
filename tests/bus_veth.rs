//! The bus through the kernel: ethercrab's MainDevice and semdyn's I/O loop on one
//! end of a veth pair (an `AF_PACKET` socket, [`RawSocket`]), a stand-in device on
//! the other, in a user + network namespace of their own (`unshare -Urn`, so no root
//! is needed and nothing of the machine's network is touched). 2000 broadcast reads
//! at 1 kHz; the round trips are printed (p50, p99, max), not asserted.
//!
//! Where the machine forbids user namespaces the test says why and passes without
//! running (ETHERCAT.md §4.2).

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use ethercrab::{Command, MainDevice, MainDeviceConfig, PduStorage, Timeouts};
use semdyn::bus::io_loop::{IoLoop, Wire};
use semdyn::bus::raw_socket::RawSocket;

#[path = "support/ethercat_answer.rs"]
mod device;

const INNER: &str = "SEMDYN_VETH_INNER";
const TEST: &str = "a_thousand_hertz_through_a_veth_pair";

fn run(cmd: &str, args: &[&str]) {
    let out = std::process::Command::new(cmd)
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("{cmd}: {e}"));
    assert!(
        out.status.success(),
        "{cmd} {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn a_thousand_hertz_through_a_veth_pair() {
    if std::env::var_os(INNER).is_none() {
        // Re-run this test alone inside a new user + network namespace.
        let exe = std::env::current_exe().expect("test binary");
        let out = std::process::Command::new("unshare")
            .args(["-Urn", "--"])
            .arg(&exe)
            .args([TEST, "--exact", "--nocapture", "--test-threads=1"])
            .env(INNER, "1")
            .output();
        let out = match out {
            Ok(o) => o,
            Err(e) => {
                eprintln!("skipped: cannot run unshare ({e})");
                return;
            }
        };
        let stderr = String::from_utf8_lossy(&out.stderr);
        let stdout = String::from_utf8_lossy(&out.stdout);
        if !out.status.success() && stderr.contains("unshare failed") {
            eprintln!(
                "skipped: this machine forbids user namespaces ({})",
                stderr.trim()
            );
            return;
        }
        eprintln!("{stdout}{stderr}");
        assert!(out.status.success(), "the namespaced run failed");
        assert!(stdout.contains("1 passed"), "the inner test did not run");
        return;
    }
    run(
        "ip",
        &[
            "link", "add", "ecm0", "type", "veth", "peer", "name", "ecs0",
        ],
    );
    run("ip", &["link", "set", "ecm0", "up"]);
    run("ip", &["link", "set", "ecs0", "up"]);

    // The device end.
    let stop = Arc::new(AtomicBool::new(false));
    let mut dev = RawSocket::open("ecs0").expect("AF_PACKET on ecs0");
    let halt = Arc::clone(&stop);
    let device = std::thread::spawn(move || {
        let mut buf = vec![0u8; 1600];
        while !halt.load(Ordering::Relaxed) {
            match dev.receive(&mut buf) {
                Ok(Some(n)) => dev
                    .send(&device::answer(&buf[..n], 5, 0x08))
                    .expect("device send"),
                Ok(None) => dev.idle(Duration::from_micros(100)),
                Err(e) => panic!("device receive: {e}"),
            }
        }
    });

    // The master end.
    let storage: &'static PduStorage<8, { PduStorage::element_size(64) }> =
        Box::leak(Box::new(PduStorage::new()));
    let (tx, rx, pdu_loop) = storage.try_split().expect("split");
    let wire = RawSocket::open("ecm0").expect("AF_PACKET on ecm0");
    let io = IoLoop::spawn(tx, rx, wire, Duration::from_micros(50)).expect("io thread");
    let md = MainDevice::new(
        pdu_loop,
        Timeouts {
            pdu: Duration::from_millis(100),
            ..Timeouts::default()
        },
        MainDeviceConfig::default(),
    );
    let mut rtt: Vec<f64> = Vec::with_capacity(2000);
    let start = Instant::now();
    for k in 0..2000u32 {
        // 1 kHz: each read starts on its millisecond.
        let due = start + Duration::from_millis(u64::from(k));
        if let Some(wait) = due.checked_duration_since(Instant::now()) {
            std::thread::sleep(wait);
        }
        let t = Instant::now();
        let v: u8 = futures_lite::future::block_on(Command::brd(0x0130).with_wkc(5).receive(&md))
            .unwrap_or_else(|e| panic!("read {k}: {e}"));
        rtt.push(t.elapsed().as_secs_f64() * 1e6);
        assert_eq!(v, 0x08);
    }
    stop.store(true, Ordering::Relaxed);
    device.join().expect("device thread");
    rtt.sort_by(f64::total_cmp);
    let q = |p: f64| rtt[((rtt.len() - 1) as f64 * p) as usize];
    println!(
        "veth round trip at 1 kHz, {} reads: p50 {:.1} µs, p99 {:.1} µs, max {:.1} µs; rejected replies {}",
        rtt.len(),
        q(0.5),
        q(0.99),
        rtt[rtt.len() - 1],
        io.stats.rejected.load(Ordering::Relaxed)
    );
    assert_eq!(io.stats.received.load(Ordering::Relaxed), 2000);
}

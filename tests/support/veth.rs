//! A test in a user and network namespace of its own (`unshare -Urn`: no root,
//! nothing of the machine's network touched), with a veth pair `ecm0` (the master's
//! end) and `ecs0` (the devices') up in it.

/// Called first in a test named `test`: outside the namespace, re-runs the test alone
/// inside a new one (marked by the environment variable `inner`) and checks that it
/// passed, then returns `false` (the caller returns); inside, makes the veth pair and
/// returns `true` (the caller runs its body). Where the machine forbids user
/// namespaces it says so and returns `false`: the test passes without running.
pub fn inside(test: &str, inner: &str) -> bool {
    if std::env::var_os(inner).is_some() {
        ip(&[
            "link", "add", "ecm0", "type", "veth", "peer", "name", "ecs0",
        ]);
        ip(&["link", "set", "ecm0", "up"]);
        ip(&["link", "set", "ecs0", "up"]);
        return true;
    }
    let exe = std::env::current_exe().expect("test binary");
    let out = std::process::Command::new("unshare")
        .args(["-Urn", "--"])
        .arg(&exe)
        .args([test, "--exact", "--nocapture", "--test-threads=1"])
        .env(inner, "1")
        .output();
    let out = match out {
        Ok(o) => o,
        Err(e) => {
            eprintln!("skipped: cannot run unshare ({e})");
            return false;
        }
    };
    let stderr = String::from_utf8_lossy(&out.stderr);
    let stdout = String::from_utf8_lossy(&out.stdout);
    if !out.status.success() && stderr.contains("unshare failed") {
        eprintln!(
            "skipped: this machine forbids user namespaces ({})",
            stderr.trim()
        );
        return false;
    }
    eprintln!("{stdout}{stderr}");
    assert!(out.status.success(), "the namespaced run failed");
    assert!(stdout.contains("1 passed"), "the inner test did not run");
    false
}

fn ip(args: &[&str]) {
    let out = std::process::Command::new("ip")
        .args(args)
        .output()
        .unwrap_or_else(|e| panic!("ip: {e}"));
    assert!(
        out.status.success(),
        "ip {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

"""SOEM (through pysoem) as the master of `semdyn emulate` on a veth end: discovery,
SII identities, the process-data mapping of the firmware given, INIT -> PRE-OP ->
SAFE-OP -> OP, CYCLES cycles at 1 kHz with the working counter checked every cycle,
back to INIT. Prints one JSON object; exits 1 on the first check that fails.

Every cycle waits up to RECEIVE_US for its reply, so that the working counter checks
the emulator's answer and not the machine's scheduling: the emulator is a user-space
process, and on a loaded machine a reply may come later than the 2 ms a stock SOEM
master waits (EC_TIMEOUTRET). How many replies took longer than 1 ms and than 2 ms is
reported with the round-trip times; a reply that never comes is a wrong counter (-1).

    python3 master.py IFACE FIRMWARE(1.48|2.00) [CYCLES]
"""

import json
import statistics
import struct
import sys
import time

import pysoem

# The emulated arm's identities (placeholders: no public source gives the youBot's).
VENDOR = 0x59420000
PRODUCTS = {"KR-843": 843, "TMCM-1610": 1610}
REVISIONS = {"1.48": 148, "2.00": 200}
INPUTS = {"1.48": 20, "2.00": 32}
OUTPUTS = 5
RECEIVE_US = 100_000


def fail(report, why):
    report["failed"] = why
    print(json.dumps(report))
    sys.exit(1)


def main():
    iface, firmware = sys.argv[1], sys.argv[2]
    cycles = int(sys.argv[3]) if len(sys.argv) > 3 else 3000
    report = {"firmware": firmware, "master": "SOEM " + pysoem.__version__}
    m = pysoem.Master()
    m.open(iface)
    try:
        n = m.config_init()
        report["found"] = n
        if n != 6:
            fail(report, f"{n} devices found, expected 6")
        devices = []
        for k, s in enumerate(m.slaves):
            d = {"name": s.name, "vendor": s.man, "product": s.id, "revision": s.rev}
            devices.append(d)
            name = "KR-843" if k == 0 else "TMCM-1610"
            want = (VENDOR, PRODUCTS[name], 1 if k == 0 else REVISIONS[firmware])
            if (s.name, s.man, s.id, s.rev) != (name,) + want:
                fail(report | {"devices": devices}, f"device {k}: {d}, expected {name} {want}")
        report["devices"] = devices
        if m.read_state() != pysoem.PREOP_STATE:
            fail(report, f"not in PRE-OP after discovery: {m.read_state():#x}")
        report["iomap"] = m.config_map()
        for k, s in enumerate(m.slaves[1:], start=1):
            if (len(s.input), len(s.output)) != (INPUTS[firmware], OUTPUTS):
                fail(report, f"joint {k}: {len(s.input)}/{len(s.output)} bytes, expected "
                     f"{INPUTS[firmware]}/{OUTPUTS}")
        if m.state_check(pysoem.SAFEOP_STATE, 500_000) != pysoem.SAFEOP_STATE:
            fail(report, "SAFE-OP not reached")
        # Every joint commanded zero velocity (mode 2): nothing moves.
        for s in m.slaves[1:]:
            s.output = struct.pack("<iB", 0, 2)
        m.state = pysoem.OP_STATE
        m.send_processdata()
        m.receive_processdata(RECEIVE_US)
        m.write_state()
        deadline = time.monotonic() + 5
        while m.state_check(pysoem.OP_STATE, 50_000) != pysoem.OP_STATE:
            m.send_processdata()
            m.receive_processdata(RECEIVE_US)
            if time.monotonic() > deadline:
                fail(report, "OP not reached")
        expected = m.expected_wkc
        report["expected_wkc"] = expected
        wrong, rtt, wrong_values = 0, [], {}
        positions = []
        start = time.monotonic()
        for k in range(cycles):
            due = start + k * 1e-3
            # Sleep to within 0.3 ms of the cycle's start, then spin to it.
            left = due - time.monotonic()
            if left > 3e-4:
                time.sleep(left - 3e-4)
            while time.monotonic() < due:
                pass
            t0 = time.perf_counter()
            m.send_processdata()
            wkc = m.receive_processdata(RECEIVE_US)
            rtt.append((time.perf_counter() - t0) * 1e6)
            if wkc != expected:
                wrong += 1
                wrong_values[str(wkc)] = wrong_values.get(str(wkc), 0) + 1
            positions = [struct.unpack_from("<i", s.input, 0)[0] for s in m.slaves[1:]]
        report["cycles"] = cycles
        report["wrong_wkc"] = wrong
        report["wrong_wkc_values"] = wrong_values
        report["later_than_1ms"] = sum(t > 1000 for t in rtt)
        report["later_than_2ms"] = sum(t > 2000 for t in rtt)
        report["positions"] = positions
        rtt.sort()
        q = lambda p: rtt[min(len(rtt) - 1, int(p * len(rtt)))]
        report["round_trip_us"] = {"p50": q(0.5), "p99": q(0.99), "p999": q(0.999),
                                   "max": rtt[-1], "mean": statistics.fmean(rtt)}
        if wrong:
            fail(report, f"{wrong} of {cycles} cycles with a working counter other than "
                 f"{expected}: {wrong_values}")
        m.state = pysoem.INIT_STATE
        m.write_state()
        if m.state_check(pysoem.INIT_STATE, 2_000_000) != pysoem.INIT_STATE:
            fail(report, "INIT not reached")
        report["final_state"] = "INIT"
        print(json.dumps(report))
    finally:
        m.close()


if __name__ == "__main__":
    main()

"""How long this machine takes a spinning thread away: reads the clock in a loop for
SECONDS and reports the gaps between two reads (p50 is the loop's own step). A gap
is time the thread did not run: the kernel's or, in a virtual machine, the host's.
No process on this CPU can answer faster than this floor. Prints one JSON object.

    python3 stalls.py SECONDS
"""

import json
import sys
import time


def main():
    seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 3.0
    end = time.perf_counter_ns() + int(seconds * 1e9)
    last = time.perf_counter_ns()
    gaps = []
    while last < end:
        now = time.perf_counter_ns()
        if now - last > 50_000:
            gaps.append(now - last)
        last = now
    gaps.sort()
    print(json.dumps({
        "seconds": seconds,
        "gaps_over_50us": len(gaps),
        "gaps_over_1ms": sum(g > 1_000_000 for g in gaps),
        "max_us": gaps[-1] / 1000 if gaps else 0.0,
    }))


if __name__ == "__main__":
    main()

#!/usr/bin/env bash
# Deterministic companion of `cargo bench --bench typed_vs_raw`: instructions executed
# per call of the typed and the raw chain, counted by callgrind (wall time on a shared
# 2-core machine is noisy; instruction counts are not). Needs valgrind.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=$(cargo bench --bench typed_vs_raw --no-run --message-format=json 2>/dev/null |
    python3 -c 'import sys, json
for line in sys.stdin:
    m = json.loads(line)
    if m.get("reason") == "compiler-artifact" and m["target"]["name"] == "typed_vs_raw" and m.get("executable"):
        print(m["executable"])')
out=$(mktemp)
valgrind --tool=callgrind --callgrind-out-file="$out" "$bin" --bench --profile-time 2 >/dev/null 2>&1
python3 - "$out" <<'PY'
import re, subprocess, sys
path = sys.argv[1]
text = subprocess.run(["callgrind_annotate", "--inclusive=yes", path], capture_output=True, text=True).stdout
calls = {}
names, pending = {}, None
for line in open(path):
    m = re.match(r"^c?fn=\((\d+)\)(?: (.*))?", line)
    if m and m.group(2):
        names[m.group(1)] = m.group(2)
    m = re.match(r"^cfn=\((\d+)\)", line)
    if m:
        pending = m.group(1)
        continue
    m = re.match(r"^calls=(\d+)", line)
    if m and pending:
        name = names.get(pending, "")
        calls[name] = calls.get(name, 0) + int(m.group(1))
ir = {}
for line in text.splitlines():
    m = re.match(r"^\s*([\d,]+) \(.*\)\s+\S+\.rs:typed_vs_raw::(typed|raw) \[", line)
    if m:
        ir[m.group(2)] = int(m.group(1).replace(",", ""))
per_call = {k: ir[k] / calls["typed_vs_raw::" + k] for k in ir}
for k in ("typed", "raw"):
    print(f"{k:>5}: {per_call[k]:.0f} instructions per call")
print(f"typed/raw: {per_call['typed'] / per_call['raw']:.3f}")
PY
rm -f "$out"

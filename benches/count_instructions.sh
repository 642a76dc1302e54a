#!/usr/bin/env bash
# Deterministic companion of the criterion benches: instructions executed per call of
# each measured function, counted by callgrind (wall time on a shared 2-core machine
# is noisy; instruction counts are not). Needs valgrind.
#
#   benches/count_instructions.sh [BENCH [FILTER...]]
#
# BENCH is a bench target (default typed_vs_raw). Its source names the measured
# functions, non-inlined, in a line
#   // count_instructions: base a b; base2 c
# (groups separated by `;`, each compared with its first function), and may give
# criterion filters, one callgrind run each, in
#   // count_instructions filters: youbot5/ panda7/
# (so a function measured on two models is counted per model). FILTERs on the
# command line replace those. Examples:
#   benches/count_instructions.sh                      # typed vs raw pose/twist chain
#   benches/count_instructions.sh rnea_typed_vs_raw    # typed vs raw RNEA, per model
#   benches/count_instructions.sh fixed_chain          # TypedEngine vs FixedChain vs ArmChain
set -euo pipefail
cd "$(dirname "$0")/.."
bench=${1:-typed_vs_raw}
shift || true
src="benches/$bench.rs"
[ -f "$src" ] || { echo "no bench $src" >&2; exit 2; }
groups=$(sed -n 's|^// count_instructions: ||p' "$src")
[ -n "$groups" ] || { echo "$src names no measured functions (// count_instructions: ...)" >&2; exit 2; }
if [ $# -gt 0 ]; then
    filters=("$@")
else
    read -r -a filters <<<"$(sed -n 's|^// count_instructions filters: ||p' "$src")"
fi
[ ${#filters[@]} -gt 0 ] || filters=("")
bin=$(cargo bench --bench "$bench" --no-run --message-format=json 2>/dev/null |
    python3 -c 'import sys, json
for line in sys.stdin:
    m = json.loads(line)
    if m.get("reason") == "compiler-artifact" and m["target"]["name"] == sys.argv[1] and m.get("executable"):
        print(m["executable"])' "$bench")
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for filter in "${filters[@]}"; do
    args=(--bench --profile-time 2)
    [ -n "$filter" ] && args+=("$filter")
    valgrind --tool=callgrind --callgrind-out-file="$out" "$bin" "${args[@]}" >/dev/null 2>&1
    [ -n "$filter" ] && echo "$bench, $filter:" || echo "$bench:"
    python3 - "$out" "$bench" "$groups" <<'PY'
import re, subprocess, sys
path, crate, groups = sys.argv[1], sys.argv[2], sys.argv[3]
text = subprocess.run(["callgrind_annotate", "--inclusive=yes", path], capture_output=True, text=True).stdout
# Calls per function: `calls=` lines follow the `cfn=` they count.
calls, names, pending = {}, {}, None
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
# Inclusive instructions per function (a generic one summed over its instances).
ir = {}
pattern = re.compile(r"^\s*([\d,]+) \(.*\)\s+\S+\.rs:" + re.escape(crate) + r"::(\w+)(?:::<[^\[]*>)? \[")
for line in text.splitlines():
    m = pattern.match(line)
    if m:
        ir[m.group(2)] = ir.get(m.group(2), 0) + int(m.group(1).replace(",", ""))
def ncalls(f):
    return sum(n for name, n in calls.items()
               if re.fullmatch(re.escape(crate) + "::" + f + r"(::<.*>)?", name))
per_call = {}
for f in ir:
    n = ncalls(f)
    if n:
        per_call[f] = ir[f] / n
width = max(len(f) for g in groups.split(";") for f in g.split())
for group in groups.split(";"):
    fs = [f for f in group.split() if f in per_call]
    if not fs:
        continue
    base = fs[0]
    for f in fs:
        ratio = "" if f == base else f"   {f}/{base}: {per_call[f] / per_call[base]:.3f}"
        print(f"  {f:>{width}}: {per_call[f]:.0f} instructions per call{ratio}")
PY
done

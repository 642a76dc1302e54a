#!/usr/bin/env python3
"""The agreement check and the Markdown report of the speed comparison.

usage:
  report.py check [--samples DIR] [--summary FILE] CHECK.jsonl ...
      Compares every (library, variant) with every other, per model and algorithm, to
      1e-9 (|a - b| <= 1e-9 * max(1, |a|, |b|)). With --samples, the samples' own tau
      (pin.rnea from the Python wheel) and qdd (what forward dynamics must give back)
      take part too, as library "samples". Exits 1 naming library, model, algorithm,
      sample and values at the first disagreements. A line with "unsupported": true (a
      quantity the program cannot compute on that model, e.g. KDL's tree M) is listed,
      not compared. --summary writes what was compared, the largest differences, the
      unsupported lines and each model's <label>.model.json (JSON), for the report.
  report.py report --out FILE.md --check-summary FILE [--rounds P] [--quick]
                   TIMING.jsonl ...
      Each TIMING file holds the `time` output of one process. Writes FILE.md and
      FILE's stem + ".svg" (a bar chart, embedded by the Markdown) next to it.

Run it with the oracle venv's python (report needs pinocchio and mujoco for their
versions only). The line formats are the program contract in benches/compare/README.md.
"""

import datetime
import html
import json
import math
import os
import platform
import statistics
import subprocess
import sys
from pathlib import Path

TOLERANCE = 1e-9
# The contract's algorithms (semdyn's `FixedChain<N>` on a chain), then semdyn's runtime
# engine, then the batch.
ALGOS = ["rnea", "gravity", "mass_matrix", "forward_dynamics", "rnea_runtime",
         "gravity_runtime", "mass_matrix_runtime", "forward_dynamics_runtime", "rnea_batch",
         "rnea_batch_runtime"]
ALGO_TITLE = {
    "rnea": "RNEA, inverse dynamics tau(q, qd, qdd)",
    "gravity": "Gravity g(q)",
    "mass_matrix": "Mass matrix M(q)",
    "forward_dynamics": "Forward dynamics qdd(q, qd, tau)",
    "rnea_batch": "RNEA over a batch of 10⁴ states, per state",
    "rnea_batch_runtime": "RNEA over a batch of 10⁴ states through semdyn's runtime engine, per state",
    "rnea_runtime": "RNEA through semdyn's runtime engine (typed) and its untyped twin",
    "gravity_runtime": "Gravity g(q) through semdyn's runtime engine (workspace)",
    "mass_matrix_runtime": "Mass matrix M(q) through semdyn's runtime engine (workspace)",
    "forward_dynamics_runtime": "Forward dynamics through semdyn's runtime engine (workspace)",
}
# semdyn's algorithms that `FixedChain<N>` computes: on a tree there is no FixedChain.
FIXED_CHAIN_ALGOS = {"rnea", "gravity", "mass_matrix", "forward_dynamics"}


def base_algo(algo):
    """What an algorithm computes: `rnea_batch`, `rnea_runtime`, ... are all RNEA,
    `forward_dynamics_runtime` is forward dynamics."""
    for base in ("rnea", "gravity", "mass_matrix", "forward_dynamics"):
        if algo.startswith(base + "_"):
            return base
    return algo


def algos_of(t):
    """The algorithms timed, the contract's first, then any other in name order."""
    extra = sorted({k[1] for k in t} - set(ALGOS))
    return [a for a in ALGOS if any(k[1] == a for k in t)] + extra


def title(algo):
    return ALGO_TITLE.get(algo, f"{algo} ({base_algo(algo)})")


def is_tree(summary, model):
    """Whether samples.py found the model's joints branched (the check summary says)."""
    return bool(summary.get("models", {}).get(model, {}).get("branched"))
LIBS = ["semdyn", "pinocchio", "mujoco", "kdl"]
PRIMARY = {"pinocchio": "native", "kdl": "deb", "mujoco": "minimal", "semdyn": "typed"}
COLOURS = {"semdyn": "#c0392b", "pinocchio": "#2471a3", "mujoco": "#229954", "kdl": "#7d3c98"}
# Rough flop counts of a 7-DoF serial revolute chain, scaled by n/7 for other chains
# (7-DoF RNEA ~ 1000 flops), and the peak that makes 1000 flops ~ 100 ns (10 flops/ns
# on one core). Estimates only, not measurements.
FLOPS_7DOF = {"rnea": 1000, "gravity": 600, "mass_matrix": 900, "forward_dynamics": 2100}
PEAK_FLOPS_PER_NS = 10.0


def read_jsonl(path):
    out = []
    for i, line in enumerate(Path(path).read_text().splitlines(), 1):
        if not line.strip():
            continue
        try:
            out.append(json.loads(line))
        except json.JSONDecodeError as e:
            raise SystemExit(f"{path}:{i}: not a JSON line ({e}): {line[:200]}")
    return out


def read_samples(path):
    """Line 1 `n count`, line 2 `joints NAME1 ... NAMEn`, then `count` rows of 4n numbers.
    Returns (joint names, rows)."""
    lines = Path(path).read_text().split("\n", 2)
    try:
        n, count = (int(v) for v in lines[0].split())
    except ValueError:
        raise SystemExit(f"{path}: line 1 must be `n count`")
    names = lines[1].split() if len(lines) > 1 else []
    if names[:1] != ["joints"] or len(names) != n + 1:
        raise SystemExit(f"{path}: line 2 must be `joints` and {n} joint names (rerun samples.py)")
    try:
        x = [float(v) for v in (lines[2] if len(lines) > 2 else "").split()]
    except ValueError as e:
        raise SystemExit(f"{path}: {e}")
    if len(x) != 4 * n * count:
        raise SystemExit(f"{path}: expected {4 * n * count} numbers after the joints line")
    rows = [x[k * 4 * n:(k + 1) * 4 * n] for k in range(count)]
    return names[1:], [dict(q=r[:n], qd=r[n:2 * n], qdd=r[2 * n:3 * n], tau=r[3 * n:])
                       for r in rows]


# --- check --------------------------------------------------------------------------


def check(args):
    samples_dir, summary_path, files = None, None, []
    while args:
        a = args.pop(0)
        if a == "--samples":
            samples_dir = Path(args.pop(0))
        elif a == "--summary":
            summary_path = Path(args.pop(0))
        else:
            files.append(a)
    if not files:
        raise SystemExit("report.py check: no check files given")
    groups = {}  # (model, algo) -> [(name, values)]
    checked, unsupported = [], []
    for f in files:
        for d in read_jsonl(f):
            for key in ("lib", "variant", "model", "algo"):
                if key not in d:
                    raise SystemExit(f"{f}: a check line has no `{key}`")
            if d.get("unsupported"):
                # The program cannot compute it on this model (KDL's tree M and FD).
                unsupported.append([d["lib"], d["variant"], d["model"], d["algo"],
                                    d.get("detail", "")])
                continue
            if "values" not in d:
                raise SystemExit(f"{f}: a check line has no `values`")
            algo = base_algo(d["algo"])
            name = f"{d['lib']}/{d['variant']}" + (f"/{d['algo']}" if d["algo"] != algo else "")
            groups.setdefault((d["model"], algo), []).append((name, d["values"]))
            checked.append([d["lib"], d["variant"], d["model"], d["algo"]])
    models = sorted({m for m, _ in groups})
    infos = {}
    if samples_dir:
        for model in models:
            path = samples_dir / f"{model}.txt"
            if not path.exists():
                raise SystemExit(f"no samples file {path} for model {model}")
            joints, rows = read_samples(path)
            info = samples_dir / f"{model}.model.json"
            infos[model] = (json.loads(info.read_text()) if info.exists()
                            else dict(label=model, dof=len(joints), joints=joints))
            groups.setdefault((model, "rnea"), []).append(
                ("samples/tau=pin.rnea(python)", [r["tau"] for r in rows]))
            groups.setdefault((model, "forward_dynamics"), []).append(
                ("samples/input qdd", [r["qdd"] for r in rows]))
    failures, summary = [], []
    for (model, algo), entries in sorted(groups.items()):
        names = [e[0] for e in entries]
        if len(entries) < 2:
            failures.append(f"{model} {algo}: only {names[0]} computed it: nothing to compare with")
            continue
        count = len(entries[0][1])
        shape_ok = True
        for name, values in entries:
            if len(values) != count or any(len(v) != len(entries[0][1][0]) for v in values):
                shape_ok = False
                failures.append(
                    f"{model} {algo}: {name} gave {len(values)} samples of sizes "
                    f"{sorted({len(v) for v in values})}, {entries[0][0]} {count} of "
                    f"{len(entries[0][1][0])}")
        if not shape_ok:
            continue
        worst_abs, worst_rel, worst_pair = 0.0, 0.0, None
        for i in range(len(entries)):
            for j in range(i + 1, len(entries)):
                (na, va), (nb, vb) = entries[i], entries[j]
                for s, (ra, rb) in enumerate(zip(va, vb)):
                    for k, (x, y) in enumerate(zip(ra, rb)):
                        diff = abs(x - y)
                        scale = max(1.0, abs(x), abs(y))
                        if not diff <= TOLERANCE * scale:  # also catches NaN
                            failures.append(
                                f"{model} {algo} sample {s} entry {k}: {na} = {x!r}, "
                                f"{nb} = {y!r} (|diff| = {diff:.3g} > {TOLERANCE:g} x {scale:.3g})")
                        if diff > worst_abs:
                            worst_abs, worst_pair = diff, (na, nb)
                        worst_rel = max(worst_rel, diff / scale)
        summary.append(dict(model=model, algo=algo, compared=names, samples=count,
                            max_abs_diff=worst_abs, max_scaled_diff=worst_rel,
                            worst_pair=worst_pair))
    if failures:
        print("AGREEMENT CHECK FAILED: the libraries disagree; nothing is timed.", file=sys.stderr)
        for line in failures[:25]:
            print("  " + line, file=sys.stderr)
        if len(failures) > 25:
            print(f"  ... and {len(failures) - 25} more", file=sys.stderr)
        sys.exit(1)
    both = {tuple(u[:4]) for u in unsupported} & {tuple(c) for c in checked}
    if both:
        raise SystemExit("report.py check: both results and `unsupported` for "
                         + ", ".join("/".join(k) for k in sorted(both)))
    for s in summary:
        print(f"agree: {s['model']:8} {s['algo']:16} {len(s['compared'])} results, "
              f"max |diff| {s['max_abs_diff']:.2g}")
    for lib, variant, model, algo, why in unsupported:
        print(f"not computed: {model:8} {algo:16} {lib}/{variant}: {why}")
    dof = {m: len(entries[0][1][0]) for (m, a), entries in groups.items() if a == "rnea"}
    if summary_path:
        summary_path.write_text(json.dumps(dict(tolerance=TOLERANCE, dof=dof, groups=summary,
                                                checked=checked, unsupported=unsupported,
                                                models=infos), indent=1) + "\n")


# --- report -------------------------------------------------------------------------


def fmt_ns(x):
    return "–" if x is None else (f"{x:.0f}" if x >= 100 else f"{x:.1f}")


def fmt_ratio(x):
    return "–" if x is None else f"{x:.2f}"


def run(cmd):
    try:
        out = subprocess.run(cmd, capture_output=True, text=True, timeout=30)
        return out.stdout.strip().splitlines()[0] if out.returncode == 0 and out.stdout.strip() else None
    except (OSError, subprocess.TimeoutExpired):
        return None


def machine_info():
    cpu, flags, cores = "unknown", "", 0
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            key, _, value = line.partition(":")
            key = key.strip()
            if key == "model name" and cpu == "unknown":
                cpu = value.strip()
            elif key == "flags" and not flags:
                flags = value
            elif key == "processor":
                cores += 1
    except OSError:
        pass
    isa = [f for f in ("avx2", "fma", "avx512f") if f in flags.split()]
    versions = {}
    try:
        import pinocchio

        versions["Pinocchio"] = pinocchio.__version__ + " (pin wheel; header-only C++ build)"
    except ImportError:
        versions["Pinocchio"] = "not importable"
    try:
        import mujoco

        versions["MuJoCo"] = mujoco.__version__ + " (pip wheel's libmujoco.so)"
    except ImportError:
        versions["MuJoCo"] = "not importable"
    try:
        from importlib.metadata import version

        versions["Eigen for Pinocchio"] = "cmeel-eigen " + version("cmeel-eigen")
    except Exception:
        pass
    kdl = run(["dpkg-query", "-W", "-f", "${Version}", "liborocos-kdl-dev"])
    parser = run(["dpkg-query", "-W", "-f", "${Version}", "libkdl-parser-dev"])
    eigen = run(["dpkg-query", "-W", "-f", "${Version}", "libeigen3-dev"])
    versions["Orocos KDL"] = f"{kdl} with kdl_parser {parser} (Debian), Eigen {eigen} (Debian)"
    versions["C++ compiler"] = run(["g++", "--version"]) or "unknown"
    versions["Rust"] = run(["rustc", "-V"]) or "rustc not found"
    return dict(
        cpu=cpu, cores=cores, isa=" ".join(isa) or "none of avx2/fma/avx512f",
        kernel=platform.release(), python=platform.python_version(),
        date=datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
        versions=versions,
    )


def load_timings(files):
    """(model, algo, lib, variant) -> dict(min, median, runs, processes, detail), and
    (model, algo, lib, variant) -> why, for what a program said it cannot compute."""
    per_key, unsupported = {}, {}
    for f in files:
        for d in read_jsonl(f):
            for key in ("lib", "variant", "model", "algo"):
                if key not in d:
                    raise SystemExit(f"{f}: a timing line has no `{key}`")
            if d.get("unsupported"):
                unsupported[(d["model"], d["algo"], d["lib"], d["variant"])] = d.get("detail", "")
                continue
            if "runs_ns" not in d:
                raise SystemExit(f"{f}: a timing line has no `runs_ns`")
            runs = [float(x) for x in d["runs_ns"]]
            if not runs or any(not math.isfinite(x) or x <= 0 for x in runs):
                raise SystemExit(f"{f}: bad runs_ns for {d['lib']} {d['algo']}: {d['runs_ns']}")
            k = (d["model"], d["algo"], d["lib"], d["variant"])
            e = per_key.setdefault(k, dict(runs=[], medians=[], detail=d.get("detail", "")))
            e["runs"] += runs
            e["medians"].append(statistics.median(runs))
    out = {}
    for k, e in per_key.items():
        out[k] = dict(min=min(e["runs"]), median=statistics.median(e["medians"]),
                      runs=len(e["runs"]), processes=len(e["medians"]), detail=e["detail"])
    for k in set(unsupported) & set(out):
        raise SystemExit(f"both timings and `unsupported` for {'/'.join(k)}")
    return out, unsupported


def order_key(lib, variant):
    li = LIBS.index(lib) if lib in LIBS else len(LIBS)
    return (li, lib, variant != PRIMARY.get(lib), variant)


def primary_variant(t, model, algo, lib):
    variants = sorted(v for (m, a, l, v) in t if (m, a, l) == (model, algo, lib))
    if not variants:
        return None
    return PRIMARY[lib] if PRIMARY.get(lib) in variants else variants[0]


def get(t, model, algo, lib, variant=None):
    variant = variant or primary_variant(t, model, algo, lib)
    return t.get((model, algo, lib, variant)) if variant else None


def unchecked_entries(t, summary):
    """The timed (model, algo, lib, variant) whose results no check line covered.

    Covered: a check line of the same library, variant, model and algorithm; for
    `rnea_batch` (not in the check contract) also the same variant's checked `rnea` or
    `rnea_runtime`, which the batch repeats. A library that was timed on a model but
    never checked on it at all is an error; any other gap is returned, and the report
    marks it.
    """
    checked = {tuple(c) for c in summary.get("checked", [])}
    checked_lib_model = {(l, m) for l, _, m, _ in checked}
    gaps = set()
    missing = set()
    for (model, algo, lib, variant) in t:
        if (lib, variant, model, algo) in checked:
            continue
        if algo == "rnea_batch" and any((lib, variant, model, a) in checked
                                        for a in ("rnea", "rnea_runtime")):
            continue
        if (lib, model) not in checked_lib_model:
            missing.add(f"{lib} on {model}")
        gaps.add((model, algo, lib, variant))
    if missing:
        raise SystemExit("timed but never checked for agreement: " + ", ".join(sorted(missing)))
    return gaps


def svg_chart(t, models):
    """A hand-written horizontal bar chart, one panel per model on its own scale (the
    tree's calls take several times the chains'): min ns per call (bar), median (tick)."""
    panels = []  # (model, [(kind, text, lib, min, median)])
    for model in models:
        rows = []
        for algo in algos_of(t):
            keys = sorted((k for k in t if k[0] == model and k[1] == algo),
                          key=lambda k: order_key(k[2], k[3]))
            if not keys:
                continue
            rows.append(("title", title(algo), None, None, None))
            for k in keys:
                e = t[k]
                rows.append(("bar", f"{k[2]} {k[3]}", k[2], e["min"], e["median"]))
        if rows:
            panels.append((model, rows))
    if not panels:
        return None
    left, width, bar_h, gap, title_h, head_h, axis_h = 210, 600, 14, 4, 24, 30, 40
    height = 34 + sum(head_h + axis_h + sum(title_h if r[0] == "title" else bar_h + gap
                                            for r in rows) for _, rows in panels)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{left + width + 90}" '
           f'height="{height}" font-family="sans-serif" font-size="11">',
           f'<rect width="100%" height="100%" fill="white"/>',
           f'<text x="{left}" y="16" font-size="13" font-weight="bold">ns per call: bar = min '
           f'over all runs, tick = median of the per-process medians</text>']
    y = 34
    for model, rows in panels:
        vmax = max(max(r[3], r[4]) for r in rows if r[0] == "bar")
        step = next(s for s in (10, 20, 25, 50, 100, 200, 250, 500, 1000, 2000, 2500, 5000,
                                10000, 20000, 50000, 1e5, 1e6, 1e7)
                    if vmax / s <= 10)
        top_value = math.ceil(vmax / step) * step
        x = lambda v: left + width * v / top_value  # noqa: E731
        out.append(f'<text x="4" y="{y + 20}" font-size="13" font-weight="bold">'
                   f'{html.escape(model)}</text>')
        y += head_h
        grid_top = y
        body = []
        for kind, text, lib, vmin, vmed in rows:
            if kind == "title":
                y += 8
                body.append(f'<text x="4" y="{y + 10}" font-weight="bold">{html.escape(text)}</text>')
                y += title_h - 8
                continue
            body.append(f'<text x="{left - 6}" y="{y + bar_h - 3}" text-anchor="end">'
                        f'{html.escape(text)}</text>')
            body.append(f'<rect x="{left}" y="{y}" width="{x(vmin) - left:.1f}" height="{bar_h}" '
                        f'fill="{COLOURS.get(lib, "#777")}"/>')
            body.append(f'<line x1="{x(vmed):.1f}" x2="{x(vmed):.1f}" y1="{y - 1}" '
                        f'y2="{y + bar_h + 1}" stroke="black" stroke-width="1.5"/>')
            body.append(f'<text x="{max(x(vmin), x(vmed)) + 4:.1f}" y="{y + bar_h - 3}">'
                        f'{fmt_ns(vmin)} / {fmt_ns(vmed)}</text>')
            y += bar_h + gap
        v = 0.0
        while v <= top_value + 1e-9:
            out.append(f'<line x1="{x(v):.1f}" x2="{x(v):.1f}" y1="{grid_top}" y2="{y}" '
                       f'stroke="#ddd"/>')
            out.append(f'<text x="{x(v):.1f}" y="{y + 14}" text-anchor="middle">{v:.0f}</text>')
            v += step
        out += body
        out.append(f'<text x="{left + width / 2}" y="{y + 28}" text-anchor="middle">'
                   f'ns per call ({html.escape(model)})</text>')
        y += axis_h
    out.append("</svg>")
    return "\n".join(out) + "\n"


def report(args):
    out_path, summary_path, rounds, quick, files = None, None, None, False, []
    while args:
        a = args.pop(0)
        if a == "--out":
            out_path = Path(args.pop(0))
        elif a == "--check-summary":
            summary_path = Path(args.pop(0))
        elif a == "--rounds":
            rounds = int(args.pop(0))
        elif a == "--quick":
            quick = True
        else:
            files.append(a)
    if not out_path or not summary_path or not files:
        raise SystemExit(__doc__)
    t, unsupported = load_timings(files)
    summary = json.loads(summary_path.read_text())
    unchecked = unchecked_entries(t, summary)
    for k in sorted(unchecked):
        print(f"warning: {k[2]}/{k[3]} {k[0]} {k[1]} is timed but its results were not "
              "checked (no check line for it)", file=sys.stderr)
    algos = algos_of(t)
    models = []
    for m, _, _, _ in sorted(t, key=lambda k: k[0]):
        if m not in models:
            models.append(m)
    models.sort(key=lambda m: (m != "youbot5", m != "panda7", m))
    has_semdyn = any(k[2] == "semdyn" for k in t)
    info = machine_info()
    svg = svg_chart(t, models)
    svg_path = out_path.with_suffix(".svg")
    L = []
    L.append("# Speed comparison: semdyn against Pinocchio, MuJoCo and Orocos KDL")
    L.append("")
    L.append(f"Generated by `benches/compare/run{' --quick' if quick else ''}` on {info['date']}."
             + (" **Quick (CI smoke) run: few, short runs; the numbers are indicative only.**"
                if quick else ""))
    if not has_semdyn:
        L.append("")
        L.append("**semdyn was not part of this run (`--without-semdyn`): the tables show the "
                 "other libraries only, with no ratio and no target verdicts.**")
    L.append("")
    L.append("## Machine")
    L.append("")
    L.append(f"- CPU: {info['cpu']} ({info['cores']} logical CPUs; {info['isa']}), "
             f"Linux {info['kernel']}")
    for k, v in info["versions"].items():
        L.append(f"- {k}: {v}")
    L.append(f"- Python {info['python']} (oracle venv)")
    L.append("")
    L.append("## Method")
    L.append("")
    procs = sorted({e['processes'] for e in t.values()})
    runs = sorted({e['runs'] // max(1, e['processes']) for e in t.values()})
    L.append(
        f"- One timing program per library, each run as a separate process per model, "
        f"interleaved: {rounds if rounds is not None else procs[-1]} round(s), each running "
        f"every program in turn on every model. Single-threaded.")
    L.append(
        f"- In each process, per (variant, algorithm): warm-up, then the call count is "
        f"calibrated so that one run takes about {'2' if quick else '20'} ms, then "
        f"{'/'.join(str(r) for r in runs)} runs; each run gives ns per call. The inputs cycle "
        "over 8 seeded samples per model (q uniform inside each joint's URDF limits shrunk by 5 %, "
        "qd and qdd uniform in [-2, 2], tau = Pinocchio's rnea of them for forward dynamics), "
        "so q, qd and qdd change every call. Every result feeds a sink behind a compiler "
        "barrier; nothing is allocated in the timed loop.")
    L.append("- **min** is the minimum over all runs of all processes; **median** is the median "
             "of the per-process medians (docs/oracles.md §\"Timing method\"). The target verdicts use "
             "the min values.")
    L.append("- Ratios are semdyn / library (semdyn's primary variant `typed`); below 1 means "
             "semdyn is faster.")
    L.append("- Builds: Pinocchio header-only `-O3 -march=native` (model rebuilt from a text "
             "export of the pin wheel's URDF parse, docs/oracles.md P3/P4); KDL Debian's library with the "
             "timing TU at `-O3 -march=native -DEIGEN_DONT_VECTORIZE -DEIGEN_MAX_ALIGN_BYTES=16` "
             "(K5); MuJoCo the wheel's libmujoco.so (its own build), timing TU `-O3 -march=native`; "
             "all with `-DNDEBUG`; semdyn "
             + ("`cargo build --profile release` (quick run)." if quick else
                "`cargo build --profile bench` (fat LTO, one codegen unit)."))
    L.append("- Before any timing, every program's results were checked against every other "
             f"library's to {summary['tolerance']:g} (|a - b| <= {summary['tolerance']:g} x "
             "max(1, |a|, |b|)); see *Agreement* below.")
    L.append("")
    # The models: label, file, DoF, chain or tree, the samples' DOF order.
    infos = summary.get("models", {})
    if infos:
        L.append("## Models")
        L.append("")
        L.append("| model | URDF | DoF | shape | DOF order of the samples (Pinocchio's) |")
        L.append("|---|---|---:|---|---|")
        for model in sorted(infos, key=lambda m: (models.index(m) if m in models else 99, m)):
            i = infos[model]
            parents = i.get("parents", [])
            leaves = sum(1 for d in range(len(parents)) if d not in parents)
            shape = (f"tree ({leaves} leaf joints)" if i.get("branched") else "serial chain")
            L.append(f"| {model} | `{i.get('urdf', '?')}` | {i.get('dof', '?')} | {shape} | "
                     f"{', '.join(i.get('joints', []))} |")
        L.append("")
    if svg:
        L.append(f"![ns per call per library: min (bar) and median (tick)]({svg_path.name})")
        L.append("")

    # Per model and algorithm.
    def no_fixed_chain(model, algo):
        """On a tree semdyn times the runtime engine only: FixedChain<N> is chains only."""
        return has_semdyn and is_tree(summary, model) and algo in FIXED_CHAIN_ALGOS

    def unsupported_rows(model, algo, libs):
        """Table rows for what a program said it cannot compute (KDL's tree M and FD)."""
        return [f"| {k[2]} | {k[3]} | {why} | – | – | – | – |"
                for k, why in sorted(unsupported.items())
                if k[0] == model and k[1] == algo and k[2] in libs]

    L.append("## Results, ns per call")
    for model in models:
        L.append("")
        L.append(f"### {model}")
        for algo in algos:
            keys = sorted((k for k in t if k[0] == model and k[1] == algo),
                          key=lambda k: order_key(k[2], k[3]))
            if not keys:
                continue
            L.append("")
            L.append(f"**{title(algo)}**")
            L.append("")
            L.append("| library | variant | call | min | median | semdyn/lib (min) | semdyn/lib (median) |")
            L.append("|---|---|---|---:|---:|---:|---:|")
            s = get(t, model, algo, "semdyn")
            if not s and no_fixed_chain(model, algo):
                L.append(f"| semdyn | – | no FixedChain on a tree: see *{title(algo + '_runtime')}* "
                         "| – | – | – | – |")
            for k in keys:
                e = t[k]
                lib, variant = k[2], k[3]
                is_primary_semdyn = lib == "semdyn" and variant == primary_variant(t, model, algo, "semdyn")
                rmin = rmed = None
                if s and not is_primary_semdyn:
                    rmin, rmed = s["min"] / e["min"], s["median"] / e["median"]
                mark = " **(not checked)**" if k in unchecked else ""
                L.append(f"| {lib} | {variant} | {e['detail']}{mark} | {fmt_ns(e['min'])} | "
                         f"{fmt_ns(e['median'])} | {fmt_ratio(rmin)} | {fmt_ratio(rmed)} |")
            L.extend(unsupported_rows(model, algo, LIBS))
            if algo != base_algo(algo):
                # The other libraries' own call of the same quantity (single state), for
                # reference (and the targets).
                base = base_algo(algo)
                for lib in LIBS[1:]:
                    e = get(t, model, base, lib)
                    if e and s:
                        L.append(f"| {lib} | {primary_variant(t, model, base, lib)} | single-state "
                                 f"{base}, for reference | {fmt_ns(e['min'])} | {fmt_ns(e['median'])} | "
                                 f"{fmt_ratio(s['min'] / e['min'])} | "
                                 f"{fmt_ratio(s['median'] / e['median'])} |")
                    elif not e:
                        L.extend(unsupported_rows(model, base, [lib]))
        fw = get(t, model, "forward_dynamics", "pinocchio", "native")
        fl = get(t, model, "forward_dynamics", "pinocchio", "aba_local")
        if fw and fl:
            best = "WORLD" if fw["min"] <= fl["min"] else "LOCAL"
            L.append("")
            L.append(f"Pinocchio's aba convention: WORLD {fmt_ns(fw['min'])} ns against LOCAL "
                     f"{fmt_ns(fl['min'])} ns (min): **{best}** is the faster here "
                     "(variant `native` uses WORLD, `aba_local` LOCAL).")

    # Targets.
    L.append("")
    L.append("## Targets")
    L.append("")
    L.append("Verdicts use the **min** values; the median ratio is shown beside them. The "
             "runtime engine's rows hold on every model; the `FixedChain<N>` rows on the "
             "chains only (on a tree they are n/a). The floor is the estimate of *Against "
             "the arithmetic floor* below.")
    L.append("")
    L.append("| model | target | semdyn min | reference | reference min | ratio (min) | limit | verdict | ratio (median) |")
    L.append("|---|---|---:|---|---:|---:|---:|---|---:|")
    # (name, semdyn algo, semdyn variant, reference algo, library, variant, limit); the
    # reference library "floor" is the flops estimate.
    targets = [
        ("runtime RNEA vs Pinocchio rnea", "rnea_runtime", "typed", "rnea", "pinocchio",
         "native", 0.5),
        ("runtime gravity vs Pinocchio computeGeneralizedGravity", "gravity_runtime", "typed",
         "gravity", "pinocchio", "native", 0.5),
        ("runtime mass matrix vs Pinocchio crba", "mass_matrix_runtime", "typed",
         "mass_matrix", "pinocchio", "native", 0.8),
        ("runtime forward dynamics vs MuJoCo minimal", "forward_dynamics_runtime", "typed",
         "forward_dynamics", "mujoco", "minimal", 0.7),
        ("runtime forward dynamics vs Pinocchio aba", "forward_dynamics_runtime", "typed",
         "forward_dynamics", "pinocchio", "native", 0.5),
        ("rnea_batch per state vs Pinocchio single-state rnea", "rnea_batch", None, "rnea",
         "pinocchio", "native", 0.15),
        ("runtime batch per state vs Pinocchio single-state rnea", "rnea_batch_runtime", None,
         "rnea", "pinocchio", "native", 0.15),
        ("FixedChain RNEA vs Pinocchio rnea", "rnea", "typed", "rnea", "pinocchio", "native", 0.5),
        ("FixedChain RNEA vs MuJoCo minimal", "rnea", "typed", "rnea", "mujoco", "minimal", 0.6),
        ("FixedChain gravity vs Pinocchio", "gravity", "typed", "gravity", "pinocchio",
         "native", 0.5),
        ("FixedChain mass matrix vs Pinocchio crba", "mass_matrix", "typed", "mass_matrix",
         "pinocchio", "native", 0.8),
        ("FixedChain forward dynamics vs MuJoCo minimal", "forward_dynamics", "typed",
         "forward_dynamics", "mujoco", "minimal", 0.7),
        ("FixedChain RNEA / floor", "rnea", "typed", "rnea", "floor", "", 2.5),
    ]
    # typed vs untyped: one row per algorithm semdyn timed in both variants somewhere
    # (and always FixedChain's and the runtime engine's RNEA).
    both = {"rnea", "rnea_runtime"} | {k[1] for k in t if k[2] == "semdyn" and k[3] == "untyped"}
    for algo in sorted(both, key=lambda a: (algos + ALGOS).index(a) if a in algos + ALGOS else 99):
        label = "FixedChain RNEA" if algo == "rnea" else algo
        targets.append((f"typed vs untyped ({label})", algo, "typed", algo, "semdyn",
                        "untyped", 1.02))
    for model in models:
        n = summary.get("dof", {}).get(model)
        for name, algo, svariant, ref_algo, ref_lib, ref_variant, limit in targets:
            s = get(t, model, algo, "semdyn", svariant)
            if ref_lib == "floor":
                flops = FLOPS_7DOF[base_algo(ref_algo)] * n / 7 if n else None
                r = dict(min=flops / PEAK_FLOPS_PER_NS, median=flops / PEAK_FLOPS_PER_NS) if n else None
                ref_name = (f"floor: {flops:.0f} flops (est.) at {PEAK_FLOPS_PER_NS:g} flops/ns"
                            if n else "floor (DoF unknown)")
            else:
                r = get(t, model, ref_algo, ref_lib, ref_variant)
                ref_name = f"{ref_lib} {ref_variant} {ref_algo}"
            rmin = rmed = None
            if s and r:
                rmin, rmed = s["min"] / r["min"], s["median"] / r["median"]
                verdict = "pass" if rmin <= limit else "**FAIL**"
                used = {(model, algo, "semdyn", svariant or primary_variant(t, model, algo, "semdyn")),
                        (model, ref_algo, ref_lib, ref_variant)}
                if used & unchecked:
                    verdict += " (unchecked results)"
            elif not has_semdyn:
                verdict = "n/a (no semdyn)"
            elif not s and no_fixed_chain(model, algo):
                verdict = "n/a (no FixedChain on a tree)"
            elif not s:
                verdict = f"n/a (no semdyn {svariant or 'typed'} {algo})"
            elif (model, ref_algo, ref_lib, ref_variant) in unsupported:
                verdict = f"n/a ({unsupported[(model, ref_algo, ref_lib, ref_variant)]})"
            else:
                verdict = f"n/a (no {ref_name})"
            L.append(f"| {model} | {name} | {fmt_ns(s['min']) if s else '–'} | "
                     f"{ref_name} | {fmt_ns(r['min']) if r else '–'} | "
                     f"{fmt_ratio(rmin)} | <= {limit:.3g} | {verdict} | {fmt_ratio(rmed)} |")

    # The people's part: what the profile says stands in the way of the targets not met
    # (benches/compare/analysis.md, kept by whoever changes the speed).
    analysis = Path(__file__).with_name("analysis.md")
    if analysis.exists():
        L.append("")
        L.append("## What stands in the way (from the profile)")
        L.append("")
        L.extend(analysis.read_text().rstrip("\n").splitlines())

    # Floor.
    L.append("")
    L.append("## Against the arithmetic floor")
    L.append("")
    L.append(f"A 7-DoF RNEA is about 1000 flops, about 100 ns at a peak of {PEAK_FLOPS_PER_NS:g} "
             "flops/ns on one core. The flop counts below are rough constants for 7 DoF, "
             + ", ".join(f"{a} {v}" for a, v in FLOPS_7DOF.items())
             + " (each semdyn row as the quantity it computes: rnea_batch and rnea_runtime as "
             "rnea, gravity_runtime as gravity, and so on), scaled by n/7 on every model, the "
             "tree too; they are estimates, not measurements. "
             "The multiple says how far a min is from that floor; the targets take "
             "FixedChain's RNEA row.")
    L.append("")
    L.append("| model | algorithm | flops (est.) | floor ns | semdyn min | semdyn / floor | fastest other | its min | its / floor |")
    L.append("|---|---|---:|---:|---:|---:|---|---:|---:|")
    for model in models:
        n = summary.get("dof", {}).get(model)
        for algo in algos:
            if not any(k[0] == model and k[1] == algo for k in t):
                continue
            flops = round(FLOPS_7DOF[base_algo(algo)] * n / 7) if n else None
            floor = flops / PEAK_FLOPS_PER_NS if flops else None
            s = get(t, model, algo, "semdyn")
            others = [(e["min"], f"{k[2]} {k[3]}") for k, e in t.items()
                      if k[0] == model and k[1] == base_algo(algo)
                      and k[2] != "semdyn"]
            best = min(others) if others else None
            L.append(
                f"| {model} | {algo} | {flops or '–'} | {fmt_ns(floor)} | "
                f"{fmt_ns(s['min']) if s else '–'} | "
                f"{fmt_ratio(s['min'] / floor) if s and floor else '–'} | "
                f"{best[1] if best else '–'} | {fmt_ns(best[0]) if best else '–'} | "
                f"{fmt_ratio(best[0] / floor) if best and floor else '–'} |")

    # Agreement.
    L.append("")
    L.append("## Agreement (checked before timing)")
    L.append("")
    L.append("| model | algorithm | results compared | max abs diff | max diff / max(1, abs) |")
    L.append("|---|---|---|---:|---:|")
    for g in sorted(summary["groups"], key=lambda g: (models.index(g["model"])
                                                       if g["model"] in models else 99,
                                                       algos.index(g["algo"])
                                                       if g["algo"] in algos else 99)):
        L.append(f"| {g['model']} | {g['algo']} | {', '.join(g['compared'])} | "
                 f"{g['max_abs_diff']:.2g} | {g['max_scaled_diff']:.2g} |")
    L.append("")
    L.append("`samples/…` are the samples file's own columns: tau from the pin wheel's Python "
             "rnea, and the qdd that forward dynamics must give back for that tau.")
    gaps = summary.get("unsupported", [])
    if gaps:
        L.append("")
        L.append("Not computed (the program printed `unsupported` for it): "
                 + "; ".join(f"{lib}/{variant} {model} {algo} ({why})"
                             for lib, variant, model, algo, why in gaps) + ".")
    if unchecked:
        L.append("")
        L.append("**Timed but not checked** (the program printed no check line for them, so "
                 "their rows are marked *not checked* and no verdict rests on them unflagged): "
                 + ", ".join(f"{k[2]}/{k[3]} {k[0]} {k[1]}" for k in sorted(unchecked)) + ".")
    L.append("")
    L.append("## Quirks handled")
    L.append("")
    L.append("The IDs are those of docs/oracles.md (MuJoCo M, KDL K, Pinocchio P).")
    L.append("")
    L.append("- MuJoCo: URDF loaded with `<compiler inertiafromgeom=\"false\" balanceinertia="
             "\"false\" discardvisual=\"true\"/>` injected (M4, M6), fusestatic left at its URDF "
             "default (M3); constraints disabled (M1); damping, frictionloss, armature and "
             "stiffness zeroed (M2); MuJoCo 4's `mj_fullM(m, d, dst)` (M8).")
    L.append("- KDL: on a chain, the chain from the root link to the single leaf; on a tree "
             "(more than one leaf), `TreeIdSolver_RNE` for rnea and, at qd = qdd = 0, for "
             "gravity, and no mass matrix or forward dynamics (KDL 1.5 has no tree solver for "
             "them); the tree's DOF order (q_nr, from KDL's segment map) mapped to the "
             "samples' by joint name; kdl_parser drops the root link's inertia (K1, no "
             "effect); fixed joints stay Fixed segments (K2); the K5 flags against the Eigen "
             "ABI mismatch.")
    L.append("- Every program maps its own DOF order to the samples' (Pinocchio's) by joint "
             "name, and prints its results, M's rows and columns too, in the samples' order.")
    L.append("- Pinocchio: header-only native build from a text export (P3/P4); the youBot's "
             "`0 0 -1` axis is a RevoluteUnaligned joint, as the URDF parser makes it (P5); crba "
             "fills the upper triangle only, mirrored for the check but not in the timed loop "
             "(P6).")
    out_path.parent.mkdir(parents=True, exist_ok=True)
    out_path.write_text("\n".join(L) + "\n")
    if svg:
        svg_path.write_text(svg)
    print(f"wrote {out_path}" + (f" and {svg_path}" if svg else ""))


def main():
    args = sys.argv[1:]
    if not args or args[0] not in ("check", "report"):
        raise SystemExit(__doc__)
    if args[0] == "check":
        check(args[1:])
    else:
        report(args[1:])


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""State samples for the speed comparison, and Pinocchio's model as plain text.

usage: samples.py --out DIR LABEL=URDF [LABEL=URDF ...]   (run with the oracle venv)

For each model (a serial chain or a branched tree) writes
  DIR/<LABEL>.txt           the samples: line 1 "n count", line 2 "joints NAME1 ... NAMEn"
                            (the URDF joint names in the DOF order of the samples, which
                            is Pinocchio's), then `count` lines of 4n numbers q, qd, qdd,
                            tau in that order. q is uniform inside each joint's URDF
                            limits shrunk by 5 % about their centre, qd and qdd uniform in
                            [-2, 2], and tau = pin.rnea(q, qd, qdd) (the input of forward
                            dynamics).
  DIR/<LABEL>.pinmodel.txt  the model as Pinocchio's URDF parser built it (joint types,
                            placements, inertias after fixed joints are merged), so the
                            -march=native header-only C++ build can rebuild it without
                            linking the wheel's SSE2 libraries (docs/oracles.md §"Pinocchio quirks",
                            P3/P4). It carries
                            the FNV-1a hash of the URDF's bytes; pinocchio_timing refuses
                            an export that is not of the URDF it is given.
  DIR/<LABEL>.model.json    label, URDF, dof, joints (the samples' order), parents (each
                            joint's parent as a DOF index, -1 the fixed root) and branched
                            (true for a tree), for the report.
Joints must be revolute or prismatic with limits and no <mimic>; anything else is
refused, naming the joint. The draw is seeded (SEED and the label), so the files are the
same on every machine.
"""

import json
import sys
import xml.etree.ElementTree as ET
import zlib
from pathlib import Path

import numpy as np
import pinocchio as pin

SEED = 20250611
COUNT = 8
SHRINK = 0.95  # the fraction of each limit interval that q is drawn from
VEL, ACC = 2.0, 2.0


def urdf_joints(path):
    """Every movable joint of the URDF (a chain or a tree) by name: its lower and upper
    limit. Refuses what the samples' one number per DOF, or the comparison, cannot take."""
    robot = ET.parse(path).getroot()
    joints = {}
    for j in robot.findall("joint"):
        name, kind = j.get("name"), j.get("type")
        if kind == "fixed":
            continue
        if kind not in ("revolute", "prismatic"):
            # continuous joints have nq = 2 in Pinocchio (P5) and floating or planar ones
            # more than one DOF: the samples have one number per DOF.
            raise SystemExit(f"{path}: joint {name} of type {kind} is not supported "
                             "(a model copy with it revolute, limits ±pi, would be)")
        if j.find("mimic") is not None:
            # semdyn couples a mimic joint; Pinocchio (mimic=false), KDL and MuJoCo's URDF
            # import do not (docs/oracles.md P9): they would not agree.
            raise SystemExit(f"{path}: joint {name} is a mimic joint; the libraries treat "
                             "mimics differently (use a copy without its <mimic>)")
        lim = j.find("limit")
        if lim is None or lim.get("lower") is None or lim.get("upper") is None:
            raise SystemExit(f"{path}: joint {name} has no lower/upper limit")
        lo, hi = float(lim.get("lower")), float(lim.get("upper"))
        if not lo <= hi:
            raise SystemExit(f"{path}: joint {name} has lower limit {lo} above upper {hi}")
        if name in joints:
            raise SystemExit(f"{path}: two joints are named {name}")
        joints[name] = (lo, hi)
    return joints


def topology(model):
    """Pinocchio's joint tree: each joint's parent as a samples DOF index (-1: the fixed
    root), and whether it branches (a joint or the root with two moving children)."""
    parents = [model.parents[i] - 1 for i in range(1, model.njoints)]
    children = {}
    for p in parents:
        children[p] = children.get(p, 0) + 1
    return parents, any(c > 1 for c in children.values())


def fnv1a64(data):
    h = 14695981039346656037
    for c in data:
        h = ((h ^ c) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def g(x):
    return "%.17g" % x


def joint_code(jm):
    """Pinocchio's joint type as one word (and its axis for the unaligned kinds)."""
    name = jm.shortname()
    short = {
        "JointModelRX": "RX", "JointModelRY": "RY", "JointModelRZ": "RZ",
        "JointModelPX": "PX", "JointModelPY": "PY", "JointModelPZ": "PZ",
        "JointModelRevoluteUnaligned": "RU", "JointModelPrismaticUnaligned": "PU",
    }
    if name not in short:
        raise SystemExit(f"Pinocchio joint type {name} is not supported by the export")
    code = short[name]
    axis = np.asarray(jm.extract().axis).tolist() if code in ("RU", "PU") else [0.0, 0.0, 0.0]
    return code, axis


def export_model(model, urdf_bytes, path):
    lines = [
        "pinmodel 1",
        f"urdf_fnv1a64 {fnv1a64(urdf_bytes):016x}",
        "gravity " + " ".join(g(x) for x in model.gravity.linear),
        f"joints {model.njoints - 1}",
        "# name parent type ax ay az | R (9, row-major) p (3) | mass lever (3) I about CoM (9) | armature",
    ]
    for i in range(1, model.njoints):
        code, axis = joint_code(model.joints[i])
        M = model.jointPlacements[i]
        Y = model.inertias[i]
        fields = [model.names[i], str(model.parents[i]), code] + [g(x) for x in axis]
        fields += [g(x) for x in M.rotation.reshape(-1)] + [g(x) for x in M.translation]
        fields += [g(Y.mass)] + [g(x) for x in Y.lever] + [g(x) for x in Y.inertia.reshape(-1)]
        fields += [g(model.armature[model.joints[i].idx_v])]
        lines.append("joint " + " ".join(fields))
    path.write_text("\n".join(lines) + "\n")


def main():
    args = sys.argv[1:]
    if len(args) < 3 or args[0] != "--out":
        raise SystemExit(__doc__)
    out = Path(args[1])
    out.mkdir(parents=True, exist_ok=True)
    for spec in args[2:]:
        label, _, urdf = spec.partition("=")
        if not label or not urdf:
            raise SystemExit(f"samples.py: `{spec}` is not LABEL=URDF")
        limits = urdf_joints(urdf)
        model = pin.buildModelFromUrdf(urdf)
        data = model.createData()
        # The DOF order of the samples: Pinocchio's (its joints are 1-DOF, as the checks
        # above and joint_code in the export make sure).
        names = [model.names[i] for i in range(1, model.njoints)]
        if model.nq != model.nv or model.nv != len(names):
            raise SystemExit(f"{urdf}: Pinocchio has nq = {model.nq}, nv = {model.nv} for "
                             f"{len(names)} joints; the samples need one coordinate per joint")
        for name in names:
            if name not in limits:
                raise SystemExit(f"{urdf}: Pinocchio's joint {name} is no movable URDF joint")
        for name in limits:
            if name not in names:
                raise SystemExit(f"{urdf}: joint {name} is not in Pinocchio's model")
        parents, branched = topology(model)
        n = model.nv
        rng = np.random.default_rng([SEED, zlib.crc32(label.encode())])
        rows = []
        for _ in range(COUNT):
            q = np.array(
                [
                    rng.uniform(0.5 * (lo + hi) - SHRINK * 0.5 * (hi - lo),
                                0.5 * (lo + hi) + SHRINK * 0.5 * (hi - lo))
                    for lo, hi in (limits[name] for name in names)
                ]
            )
            qd = rng.uniform(-VEL, VEL, n)
            qdd = rng.uniform(-ACC, ACC, n)
            tau = pin.rnea(model, data, q, qd, qdd).copy()
            rows.append(" ".join(g(x) for x in np.concatenate([q, qd, qdd, tau])))
        (out / f"{label}.txt").write_text(
            f"{n} {COUNT}\njoints {' '.join(names)}\n" + "\n".join(rows) + "\n")
        export_model(model, Path(urdf).read_bytes(), out / f"{label}.pinmodel.txt")
        info = dict(label=label, urdf=urdf, dof=n, joints=names, parents=parents,
                    branched=branched)
        (out / f"{label}.model.json").write_text(json.dumps(info, indent=1) + "\n")
        shape = "tree" if branched else "chain"
        print(f"{out / (label + '.txt')}: {COUNT} samples, n = {n}, a {shape} "
              f"({', '.join(names)})")

if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""The scored corpus of `semdyn diagnose`: mutants of shipped models, their torques by
the real Pinocchio.

usage: generate.py [--out DIR] [--states N] MODEL.urdf [MODEL.urdf ...]
       generate.py --compare COMMITTED_DIR FRESH_DIR   (CI: the corpus still what Pinocchio gives)

conformance/diagnosis/regenerate runs it on conformance/diagnosis/models.txt.

For each model this writes DIR/<name>/original.urdf (the model with every <origin>
written out in full, so that edits name an attribute that exists) and
DIR/<name>/corpus.json: the states (half at rest, half moving, within the limits),
Pinocchio's tau and g of the original, and one entry per mutant:

  {"id", "class": "single" | "pair" | "control" | "outside",
   "mistakes": [{"kind", "subject"}],   # what was done (empty for controls/outside)
   "what": "...",                        # in words
   "edits": [{"element": "link"|"joint", "name", "path", "attribute", "value"}],
   "gravity": [gx, gy, gz],              # when the mistake is in gravity, not the file
   "parts": [id, id],                    # a pair's two mistakes, each a single mutant
   "tau": [[..]], "g": [[..]]}           # Pinocchio on the mutant

Each edit sets one attribute of original.urdf: `path` is the child element under the
named link or joint ("inertial/mass", "origin", "axis"). The mistakes are written as a
user makes them in a URDF (a mass typed in grams, an rpy dropped, an axis negated),
independently of semdyn's catalogue code; tests/diagnosis_corpus.rs diagnoses every
mutant both ways and writes reports/diagnosis.md.
"""

import argparse
import copy
import json
import math
import sys
import xml.etree.ElementTree as ET
from itertools import combinations
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
MOVABLE = ("revolute", "continuous", "prismatic")


# --- rotations (URDF rpy: R = Rz(y)·Ry(p)·Rx(r)) -----------------------------------


def rot(axis, a):
    c, s = math.cos(a), math.sin(a)
    x, y, z = axis / np.linalg.norm(axis)
    C = 1 - c
    return np.array(
        [
            [c + x * x * C, x * y * C - z * s, x * z * C + y * s],
            [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
            [z * x * C - y * s, z * y * C + x * s, c + z * z * C],
        ]
    )


def rx(a):
    return rot(np.array([1.0, 0, 0]), a)


def ry(a):
    return rot(np.array([0, 1.0, 0]), a)


def rz(a):
    return rot(np.array([0, 0, 1.0]), a)


def from_rpy(rpy):
    return rz(rpy[2]) @ ry(rpy[1]) @ rx(rpy[0])


def to_rpy(m):
    cp = math.hypot(m[0, 0], m[1, 0])
    pitch = math.atan2(-m[2, 0], cp)
    if cp > 1e-14:
        return [math.atan2(m[2, 1], m[2, 2]), pitch, math.atan2(m[1, 0], m[0, 0])]
    return [math.atan2(-m[1, 2], m[1, 1]), pitch, 0.0]


def fmt(v):
    return " ".join(repr(float(x)) for x in v)


def floats(s):
    return [float(x) for x in s.split()]


# --- the model as XML ----------------------------------------------------------------


def normalised(path):
    """The URDF with every joint and inertial <origin> written out (xyz and rpy)."""
    tree = ET.parse(path)
    robot = tree.getroot()
    for el in list(robot.iter("joint")) + list(robot.iter("inertial")):
        if el.tag == "joint" and el.find("parent") is None:
            continue  # a mimic's <joint> reference, or transmission joints
        o = el.find("origin")
        if o is None:
            o = ET.SubElement(el, "origin")
        o.set("xyz", o.get("xyz", "0 0 0"))
        o.set("rpy", o.get("rpy", "0 0 0"))
    return tree


def element(robot, kind, name):
    for el in robot.findall(kind):
        if el.get("name") == name:
            return el
    raise KeyError(f"{kind} {name}")


def apply(tree, edits):
    t = copy.deepcopy(tree)
    robot = t.getroot()
    for e in edits:
        el = element(robot, e["element"], e["name"])
        target = el.find(e["path"])
        target.set(e["attribute"], e["value"])
    return t


def edit(kind, name, path, attribute, value):
    return dict(element=kind, name=name, path=path, attribute=attribute, value=value)


class Model:
    def __init__(self, tree):
        self.tree = tree
        robot = tree.getroot()
        self.joints = [j for j in robot.findall("joint") if j.find("parent") is not None]
        self.movable = [j for j in self.joints if j.get("type") in MOVABLE and j.find("mimic") is None]
        self.links = {l.get("name"): l for l in robot.findall("link")}
        children = {j.find("child").get("link") for j in self.joints}
        self.root = next(n for n in self.links if n not in children)
        self.parent_joint = {j.find("child").get("link"): j for j in self.joints}
        self.child_joints = {}
        for j in self.joints:
            self.child_joints.setdefault(j.find("parent").get("link"), []).append(j)

    def inertial(self, name):
        """(m, c, R, I_a) of a link with mass, else None."""
        l = self.links[name]
        i = l.find("inertial")
        if i is None or name == self.root:
            return None
        m = float(i.find("mass").get("value"))
        if m <= 0:
            return None
        o = i.find("origin")
        c = np.array(floats(o.get("xyz")))
        r = from_rpy(floats(o.get("rpy")))
        t = i.find("inertia")
        g = lambda k: float(t.get(k, "0"))
        ia = np.array(
            [
                [g("ixx"), g("ixy"), g("ixz")],
                [g("ixy"), g("iyy"), g("iyz")],
                [g("ixz"), g("iyz"), g("izz")],
            ]
        )
        return m, c, r, ia

    def moving_links(self):
        """Links with mass below a movable joint."""
        out = []
        for name in self.links:
            if self.inertial(name) is None:
                continue
            j = self.parent_joint.get(name)
            moved = False
            while j is not None:
                if j.get("type") in MOVABLE:
                    moved = True
                    break
                j = self.parent_joint.get(j.find("parent").get("link"))
            if moved:
                out.append(name)
        return out


def tensor_edits(name, t):
    keys = dict(ixx=(0, 0), ixy=(0, 1), ixz=(0, 2), iyy=(1, 1), iyz=(1, 2), izz=(2, 2))
    return [edit("link", name, "inertial/inertia", k, repr(float(t[a, b]))) for k, (a, b) in keys.items()]


# --- the mistakes, as a user makes them in the file ----------------------------------


def link_mistakes(model, name):
    m, c, r, ia = model.inertial(name)
    out = []
    out.append(("mass_in_grams", [name], f"{name}: mass typed in grams", [edit("link", name, "inertial/mass", "value", repr(m * 1000))]))
    if np.linalg.norm(c) > 0:
        out.append(("com_in_millimetres", [name], f"{name}: CoM typed in millimetres", [edit("link", name, "inertial/origin", "xyz", fmt(c * 1000))]))
        k = int(np.argmax(np.abs(c)))
        f = c.copy()
        f[k] = -f[k]
        out.append(("com_sign_flipped", [name], f"{name}: CoM {'xyz'[k]} with the wrong sign", [edit("link", name, "inertial/origin", "xyz", fmt(f))]))
        # The tensor about the link origin written where the one about the CoM goes.
        shift = m * (np.dot(c, c) * np.eye(3) - np.outer(c, c))
        il = r @ ia @ r.T + shift
        out.append(("inertia_about_origin", [name], f"{name}: tensor about the link origin", tensor_edits(name, r.T @ il @ r)))
    if abs(ia[0, 0] - ia[1, 1]) > 1e-12 * max(abs(ia[0, 0]), 1e-300):
        t = ia.copy()
        t[0, 0], t[1, 1] = ia[1, 1], ia[0, 0]
        out.append(("inertia_diagonal_permuted", [name], f"{name}: ixx and iyy exchanged", tensor_edits(name, t)))
    if np.linalg.norm(r - np.eye(3)) > 1e-12:
        out.append(("inertial_rpy_dropped", [name], f"{name}: inertial rpy dropped", [edit("link", name, "inertial/origin", "rpy", "0 0 0")]))
        wrong = r.T @ ia @ r
        out.append(("inertia_rotated_wrong_way", [name], f"{name}: tensor turned Rᵀ·I·R", [edit("link", name, "inertial/origin", "rpy", "0 0 0")] + tensor_edits(name, wrong)))
        if np.linalg.norm(c) > 0:
            out.append(("com_rotated_with_inertia", [name], f"{name}: CoM turned by the inertial rpy", [edit("link", name, "inertial/origin", "xyz", fmt(r @ c))]))
    # The CoM given in the frame of the child joint (KDL's segment tip frame).
    for j in model.child_joints.get(name, []):
        o = j.find("origin")
        p, rj = np.array(floats(o.get("xyz"))), from_rpy(floats(o.get("rpy")))
        if np.linalg.norm(p) > 0 or np.linalg.norm(rj - np.eye(3)) > 1e-12:
            out.append(("com_in_child_joint_frame", [name], f"{name}: CoM read in {j.get('name')}'s frame", [edit("link", name, "inertial/origin", "xyz", fmt(p + rj @ c))]))
            break
    # A link on a rotated fixed joint, merged without turning its inertia.
    pj = model.parent_joint.get(name)
    if pj is not None and pj.get("type") == "fixed":
        rf = from_rpy(floats(pj.find("origin").get("rpy")))
        if np.linalg.norm(rf - np.eye(3)) > 1e-12:
            il = r @ ia @ r.T
            out.append(("fixed_merge_unrotated", [name], f"{name}: merged without {pj.get('name')}'s rotation", [edit("link", name, "inertial/origin", "rpy", "0 0 0")] + tensor_edits(name, rf.T @ il @ rf)))
    return out


def joint_mistakes(model, j):
    name = j.get("name")
    o = j.find("origin")
    xyz, rpy = np.array(floats(o.get("xyz"))), floats(o.get("rpy"))
    out = []
    if j.get("type") in MOVABLE and j.find("mimic") is None:
        a = j.find("axis")
        axis = np.array(floats(a.get("xyz"))) if a is not None else np.array([1.0, 0, 0])
        if a is not None:
            out.append(("joint_axis_sign_flipped", [name], f"{name}: axis negated", [edit("joint", name, "axis", "xyz", fmt(-axis))]))
        if j.get("type") != "prismatic":
            turned = from_rpy(rpy) @ rot(axis, 0.3)
            out.append(("joint_offset", [name], f"{name}: zero offset by 0.3 rad", [edit("joint", name, "origin", "rpy", fmt(to_rpy(turned)))]))
    if np.linalg.norm(xyz) > 0:
        out.append(("origin_xyz_in_millimetres", [name], f"{name}: origin typed in millimetres", [edit("joint", name, "origin", "xyz", fmt(xyz * 1000))]))
    nonzero = [k for k in range(3) if rpy[k] != 0.0]
    if nonzero:
        k = nonzero[0]
        deg = list(rpy)
        deg[k] = math.degrees(rpy[k])
        out.append(("degrees_as_radians", [name], f"{name}: rpy {'rpy'[k]} in degrees", [edit("joint", name, "origin", "rpy", fmt(deg))]))
    if len(nonzero) >= 2:
        swapped = rx(rpy[0]) @ ry(rpy[1]) @ rz(rpy[2])
        out.append(("rpy_order_swapped", [name], f"{name}: rpy composed Rx·Ry·Rz", [edit("joint", name, "origin", "rpy", fmt(to_rpy(swapped)))]))
    return out


def mistakes(model):
    out = []
    links = model.moving_links()
    for name in links:
        out += link_mistakes(model, name)
    for a, b in combinations(links, 2):
        ma, mb = model.inertial(a)[0], model.inertial(b)[0]
        if abs(ma - mb) > 1e-9:
            out.append(("masses_swapped", [a, b], f"masses of {a} and {b} exchanged", [edit("link", a, "inertial/mass", "value", repr(mb)), edit("link", b, "inertial/mass", "value", repr(ma))]))
    for j in model.joints:
        out += joint_mistakes(model, j)
    return out


def outside(model, rng):
    """Mistakes outside the catalogue."""
    out = []
    for name in model.moving_links():
        m, c, r, ia = model.inertial(name)
        out.append((f"{name}: mass 30 % off", [edit("link", name, "inertial/mass", "value", repr(m * 1.3))]))
        out.append((f"{name}: CoM 1 cm off along x", [edit("link", name, "inertial/origin", "xyz", fmt(c + np.array([0.01, 0, 0])))]))
        out.append((f"{name}: tensor doubled", tensor_edits(name, 2 * ia)))
    for j in model.movable:
        o = j.find("origin")
        xyz = np.array(floats(o.get("xyz")))
        out.append((f"{j.get('name')}: origin 1 cm off along y", [edit("joint", j.get("name"), "origin", "xyz", fmt(xyz + np.array([0, 0.01, 0])))]))
        a = j.find("axis")
        if a is not None:
            axis = np.array(floats(a.get("xyz")))
            perp = np.array([1.0, 0, 0]) if abs(axis[0]) < 0.9 * np.linalg.norm(axis) else np.array([0, 1.0, 0])
            tilted = rot(np.cross(axis, perp), math.radians(5)) @ axis
            out.append((f"{j.get('name')}: axis tilted 5°", [edit("joint", j.get("name"), "axis", "xyz", fmt(tilted))]))
    return out


def controls(model):
    """Edits without effect on fixed-base joint torques."""
    out = []
    root = model.links[model.root]
    if root.find("inertial") is not None and root.find("inertial/mass") is not None:
        out.append(("root link mass changed", [edit("link", model.root, "inertial/mass", "value", "123.0")]))
    for j in model.movable:
        if j.find("limit") is not None and j.find("limit").get("effort") is not None:
            out.append((f"{j.get('name')}: effort limit changed", [edit("joint", j.get("name"), "limit", "effort", "1234.5")]))
            break
    return out


# --- Pinocchio ------------------------------------------------------------------------


def tables(tree, states, gravity=None):
    import pinocchio as pin
    import tempfile

    with tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False) as f:
        tree.write(f, encoding="unicode")
        path = f.name
    model = pin.buildModelFromUrdf(path)
    Path(path).unlink()
    if gravity is not None:
        model.gravity.linear = np.array(gravity)
    data = model.createData()
    names = [model.names[i] for i in range(1, model.njoints)]
    order = states["joints"]
    index = [names.index(n) for n in order]

    def to_pin(q):
        by = dict(zip(order, q))
        out = []
        for i in range(1, model.njoints):
            x = by[model.names[i]]
            out += [math.cos(x), math.sin(x)] if model.joints[i].nq == 2 else [x]
        return np.array(out)

    def pin_v(v):
        by = dict(zip(order, v))
        return np.array([by[model.names[i]] for i in range(1, model.njoints)])

    tau, g = [], []
    for q, qd, qdd in zip(states["q"], states["qd"], states["qdd"]):
        t = pin.rnea(model, data, to_pin(q), pin_v(qd), pin_v(qdd))
        gg = pin.computeGeneralizedGravity(model, data, to_pin(q))
        tau.append([float(t[k]) for k in index])
        g.append([float(gg[k]) for k in index])
    return tau, g


def draw_states(model, count, rng):
    joints = [j.get("name") for j in model.movable]
    q, qd, qdd = [], [], []
    for k in range(count):
        row = []
        for j in model.movable:
            lim = j.find("limit")
            lo = float(lim.get("lower", "0")) if lim is not None else 0.0
            hi = float(lim.get("upper", "0")) if lim is not None else 0.0
            if j.get("type") == "continuous" or not lo < hi:
                lo, hi = -math.pi, math.pi
            row.append(rng.uniform(lo, hi))
        q.append(row)
        moving = k >= count // 2
        qd.append([rng.uniform(-2, 2) if moving else 0.0 for _ in joints])
        qdd.append([rng.uniform(-5, 5) if moving else 0.0 for _ in joints])
    return dict(joints=joints, q=q, qd=qd, qdd=qdd)


def compare(committed, fresh):
    """Exit 1 unless `fresh` has the same mutants as `committed`, every number within
    1e-9 relative."""
    bad = []
    names = sorted(p.name for p in Path(committed).iterdir() if (p / "corpus.json").exists())
    fresh_names = sorted(p.name for p in Path(fresh).iterdir() if (p / "corpus.json").exists())
    if names != fresh_names:
        bad.append(f"models {names} against {fresh_names}")
    for name in set(names) & set(fresh_names):
        a = json.loads((Path(committed) / name / "corpus.json").read_text())
        b = json.loads((Path(fresh) / name / "corpus.json").read_text())
        if (Path(committed) / name / "original.urdf").read_text() != (Path(fresh) / name / "original.urdf").read_text():
            bad.append(f"{name}: original.urdf differs")

        def close(x, y, where):
            if isinstance(x, list) and isinstance(y, list) and len(x) == len(y):
                for i, (p, q) in enumerate(zip(x, y)):
                    close(p, q, f"{where}[{i}]")
            elif isinstance(x, float) or isinstance(y, float):
                if abs(x - y) > 1e-9 * max(1.0, abs(x), abs(y)):
                    bad.append(f"{name} {where}: {x} against {y}")
            elif x != y:
                bad.append(f"{name} {where}: {x!r} against {y!r}")

        close(a["tau"], b["tau"], "tau")
        close(a["g"], b["g"], "g")
        if [m["id"] for m in a["mutants"]] != [m["id"] for m in b["mutants"]]:
            bad.append(f"{name}: other mutants")
            continue
        for m, n in zip(a["mutants"], b["mutants"]):
            if m["edits"] != n["edits"] or m["mistakes"] != n["mistakes"]:
                bad.append(f"{m['id']}: other edits")
            close(m["tau"], n["tau"], m["id"] + " tau")
            close(m["g"], n["g"], m["id"] + " g")
    for b in bad[:20]:
        print(b, file=sys.stderr)
    print(f"diagnosis corpus: {len(names)} models, {'drift: ' + str(len(bad)) + ' differences' if bad else 'the same within 1e-9'}")
    sys.exit(1 if bad else 0)


def main():
    if len(sys.argv) == 4 and sys.argv[1] == "--compare":
        compare(sys.argv[2], sys.argv[3])
    ap = argparse.ArgumentParser()
    ap.add_argument("--out", default=str(ROOT / "tests/data/diagnosis"))
    ap.add_argument("--states", type=int, default=12)
    ap.add_argument("--pairs", type=int, default=12)
    ap.add_argument("--per-kind", type=int, default=2)
    ap.add_argument("models", nargs="+")
    a = ap.parse_args()
    import pinocchio as pin

    for path in a.models:
        path = Path(path)
        name = path.name.removesuffix(".urdf")
        rng = np.random.default_rng(sum(map(ord, name)))
        tree = normalised(path)
        model = Model(tree)
        states = draw_states(model, a.states, rng)
        tau, g = tables(tree, states)
        singles = mistakes(model)
        # At most `per_kind` subjects per kind, drawn.
        by_kind = {}
        for m in singles:
            by_kind.setdefault(m[0], []).append(m)
        chosen = []
        for kind, ms in sorted(by_kind.items()):
            pick = rng.permutation(len(ms))[: a.per_kind]
            chosen += [ms[i] for i in sorted(pick)]
        mutants = []
        for kind, subject, what, edits in chosen:
            mutants.append(dict(cls="single", mistakes=[dict(kind=kind, subject=subject)], what=what, edits=edits))
        single_id = lambda k: f"{name}-{k:03d}"
        for sign, what in ((-1.0, "gravity with the opposite sign"), (9.80665 / 9.81, "gravity 9.80665")):
            mutants.append(dict(cls="single", mistakes=[dict(kind="gravity_sign_flipped" if sign < 0 else "gravity_magnitude", subject=[])], what=what, edits=[], gravity=[0.0, 0.0, -9.81 * sign]))
        # Pairs on different subjects, edits on different attributes.
        tries = 0
        pairs = 0
        while pairs < a.pairs and tries < 500 and len(chosen) > 1:
            tries += 1
            i, k = rng.choice(len(chosen), 2, replace=False)
            x, y = chosen[i], chosen[k]
            if set(x[1]) & set(y[1]) or x[0] == y[0]:
                continue
            keys = {(e["name"], e["path"], e["attribute"]) for e in x[3]}
            if any((e["name"], e["path"], e["attribute"]) in keys for e in y[3]):
                continue
            mutants.append(dict(cls="pair", mistakes=[dict(kind=x[0], subject=x[1]), dict(kind=y[0], subject=y[1])], what=f"{x[2]}; {y[2]}", edits=x[3] + y[3], parts=[single_id(int(i)), single_id(int(k))]))
            pairs += 1
        for what, edits in controls(model):
            mutants.append(dict(cls="control", mistakes=[], what=what, edits=edits))
        for what, edits in outside(model, rng):
            mutants.append(dict(cls="outside", mistakes=[], what=what, edits=edits))
        for k, m in enumerate(mutants):
            m["id"] = f"{name}-{k:03d}"
            mt, mg = tables(apply(tree, m["edits"]), states, m.get("gravity"))
            m["tau"], m["g"] = mt, mg
        out = Path(a.out) / name
        out.mkdir(parents=True, exist_ok=True)
        tree.write(out / "original.urdf", encoding="unicode", xml_declaration=True)
        corpus = dict(
            model=str(path.relative_to(ROOT)) if path.is_absolute() else str(path),
            generator="conformance/diagnosis/generate.py",
            pinocchio=pin.__version__,
            states=states,
            tau=tau,
            g=g,
            mutants=[{("class" if k == "cls" else k): v for k, v in m.items()} for m in mutants],
        )
        (out / "corpus.json").write_text(json.dumps(corpus, indent=None, separators=(",", ":")) + "\n")
        print(f"{name}: {len(mutants)} mutants", file=sys.stderr)


if __name__ == "__main__":
    main()

# Pinocchio with a convention mistake made on purpose, as an engine under test for the
# referee's live job (conformance/referee/check-live): `grams JOINT` reads the mass of
# the body JOINT moves as grams (x1000, tensor unchanged); `order` declares its joints
# in the reverse of the order it reads them in; `degrees` reads the radians it is sent
# as degrees.
import json, sys
import numpy as np, pinocchio as pin

mistake = sys.argv[1:]
hello = json.loads(sys.stdin.readline())
model = pin.buildModelFromXML(hello["model"]["urdf"])
if mistake[0] == "grams":
    jid = model.getJointId(mistake[1])
    model.inertias[jid].mass = 1000.0 * model.inertias[jid].mass
data = model.createData()
joints = [model.names[i] for i in range(1, model.njoints)]
declared = joints[::-1] if mistake[0] == "order" else joints
print(json.dumps({"name": "pinocchio, " + " ".join(mistake), "joints": declared,
                  "computes": ["tau", "g", "M"]}), flush=True)
for line in sys.stdin:
    r = json.loads(line)
    q, v, a = (np.array(r.get(k, [])) for k in ("q", "qd", "qdd"))
    if mistake[0] == "degrees":
        q, v, a = np.radians(q), np.radians(v), np.radians(a)
    if r["ask"] == "tau":
        x = pin.rnea(model, data, q, v, a)
    elif r["ask"] == "g":
        x = pin.computeGeneralizedGravity(model, data, q)
    else:
        m = np.triu(pin.crba(model, data, q))
        x = m + np.triu(m, 1).T
    print(json.dumps({"id": r["id"], "value": x.tolist()}), flush=True)

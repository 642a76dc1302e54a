# Pinocchio as an engine under test: semdyn conformance --engine-cmd 'python3 THIS'.
import json, sys
import numpy as np, pinocchio as pin
hello = json.loads(sys.stdin.readline())
model = pin.buildModelFromXML(hello["model"]["urdf"]); data = model.createData()
joints = [model.names[i] for i in range(1, model.njoints)]
print(json.dumps({"name": "pinocchio " + pin.__version__, "joints": joints,
                  "computes": ["tau", "g", "M", "c", "fd"]}), flush=True)
for line in sys.stdin:
    r = json.loads(line)
    q, v, a, t = (np.array(r.get(k, [])) for k in ("q", "qd", "qdd", "tau"))
    g = lambda: pin.computeGeneralizedGravity(model, data, q)
    m = lambda: np.triu(pin.crba(model, data, q))  # crba fills the upper triangle
    x = {"tau": lambda: pin.rnea(model, data, q, v, a), "g": g, "M": lambda: m() + np.triu(m(), 1).T,
         "c": lambda: pin.rnea(model, data, q, v, 0 * v) - g(),
         "fd": lambda: pin.aba(model, data, q, v, t)}[r["ask"]]()
    print(json.dumps({"id": r["id"], "value": x.tolist()}), flush=True)

"""Regenerates rtb_puma560_opspace.json from the Robotics Toolbox for Python (a developer tool, not run by CI).

    python3 -m venv /tmp/rtb && /tmp/rtb/bin/pip install roboticstoolbox-python==1.5.0
    /tmp/rtb/bin/python tests/data/reference/tools/generate_rtb_opspace.py tests/data/reference/rtb_puma560_opspace.json

The robot is `roboticstoolbox.models.DH.Puma560()` (the model of rtb_puma560.json). Per state
(q uniform within the joint limits, qd uniform in [-1, 1], seed 20261217, poses whose
Jacobian has a condition number above 1e3 skipped) the toolbox's operational-space
quantities with the geometric Jacobian (`representation=None`: `jacob0`, linear rows first,
base axes): `inertia_x` (J^-T D J^-1, armature in D), `coriolis_x`
(J^-T C J^-1 - D_X Jdot J^-1) and `gravload_x` (J^-T phi), plus `jacob0` itself.
"""
import json
import sys

import numpy as np
import roboticstoolbox as rtb

SEED = 20261217


def main(out):
    p560 = rtb.models.DH.Puma560()
    rng = np.random.default_rng(SEED)
    states = []
    while len(states) < 6:
        q = np.array([rng.uniform(lo, hi) for lo, hi in p560.qlim.T])
        qd = rng.uniform(-1.0, 1.0, 6)
        j = p560.jacob0(q)
        if np.linalg.cond(j) > 1e3:
            continue
        assert np.allclose(p560.jacob0_analytical(q, None), j)
        states.append({
            "q": q.tolist(),
            "qd": qd.tolist(),
            "jacob0": j.tolist(),
            "inertia_x": p560.inertia_x(q, representation=None).tolist(),
            "coriolis_x": p560.coriolis_x(q, qd, representation=None).tolist(),
            "gravload_x": p560.gravload_x(q, representation=None).tolist(),
        })
    meta = {"generator": "tests/data/reference/tools/generate_rtb_opspace.py", "toolbox": rtb.__version__,
            "numpy": np.__version__, "seed": SEED, "robot": "roboticstoolbox.models.DH.Puma560()"}
    with open(out, "w") as f:
        json.dump({"meta": meta, "states": states}, f, indent=1)


if __name__ == "__main__":
    main(sys.argv[1])

"""Regenerates pinocchio_<robot>.json reference files (a developer tool, not run by CI).

    pip install pin==4.1.0 example-robot-data==6.0.0
    python3 tests/data/reference/tools/generate_pinocchio.py [--floating] ROBOT URDF OUT.json [TOOL_FRAME]

Same layout as the original reference files (see ../README.md), plus, per state,
`com` (whole-robot centre of mass, world) and, when TOOL_FRAME is given,
`tool_jacobian` (6 x nv, rows: linear velocity of the frame origin, then angular
velocity, world axes: Pinocchio's LOCAL_WORLD_ALIGNED) and `tool_position`.
Continuous joints (nq = 2 in Pinocchio) are given to Pinocchio as (cos q, sin q);
the file stores the angle q.

--floating builds the model on a `JointModelFreeFlyer` root (README: "Floating-base
references"): q = [x, y, z, qx, qy, qz, qw, joints...], v = [base linear, base angular
(both base axes), joints...]; adds `nq`, `nv`, `root_joint`, `total_mass`, per state
`centroidal_momentum`, `centroidal_map`, `integrate`, `difference`, a ninth state with
the identity base pose and zero velocity, and `zero_gravity_states`.

Every run checks the outputs against each other (aba against rnea, M symmetric positive
definite and against M^-1, bias = C v + g, kinetic energy = v'Mv/2, J v = frame velocity,
Ag v = h, difference = 0.1 qd) and stops if a residual exceeds 1e-9 relative.
"""
import json
import sys

import numpy as np
import pinocchio as pin

SEED = 20261214
CHECK_TOL = 1e-9


def draw_q(model, rng, floating):
    """Pinocchio's q and the file's q (root block first when floating; continuous
    joints as their angle)."""
    root = np.zeros(0)
    if floating:
        quat = rng.standard_normal(4)  # isotropic in R^4: uniform on S^3 once normalised
        root = np.concatenate([rng.uniform(-1, 1, 3), quat / np.linalg.norm(quat)])
    nq0, nv0 = len(root), 6 if floating else 0
    angles = rng.uniform(-np.pi, np.pi, model.nv - nv0)
    q = np.zeros(model.nq)
    q[:nq0] = root
    for j in range(2 if floating else 1, model.njoints):
        jm = model.joints[j]
        k = jm.idx_v - nv0
        a = angles[k]
        if jm.nq == 2:
            q[jm.idx_q:jm.idx_q + 2] = [np.cos(a), np.sin(a)]
        else:
            lo, hi = model.lowerPositionLimit[jm.idx_q], model.upperPositionLimit[jm.idx_q]
            if "Prismatic" in jm.shortname() or "P" == jm.shortname()[-1]:
                a = rng.uniform(lo, hi) if np.isfinite(lo) and np.isfinite(hi) and hi > lo else a * 0.05
            q[jm.idx_q] = a
            angles[k] = a
    return q, np.concatenate([root, angles])


def file_q(model, q, floating):
    """Pinocchio's q in the file's layout (continuous joints as atan2(sin, cos))."""
    out = list(q[:7]) if floating else []
    for j in range(2 if floating else 1, model.njoints):
        jm = model.joints[j]
        i = jm.idx_q
        out.append(float(np.arctan2(q[i + 1], q[i])) if jm.nq == 2 else float(q[i]))
    return out


def outputs(model, data, q, qd, qdd, tau, fid, floating, worst):
    s = {}
    s["rnea"] = pin.rnea(model, data, q, qd, qdd).tolist()
    raw = pin.crba(model, data, q).copy()
    m = np.triu(raw) + np.triu(raw, 1).T
    s["mass_matrix"] = m.tolist()
    s["bias"] = pin.nonLinearEffects(model, data, q, qd).tolist()
    s["gravity"] = pin.computeGeneralizedGravity(model, data, q).tolist()
    s["aba"] = pin.aba(model, data, q, qd, tau).tolist()
    s["coriolis_matrix"] = pin.computeCoriolisMatrix(model, data, q, qd).tolist()
    s["kinetic_energy"] = float(pin.computeKineticEnergy(model, data, q, qd))
    s["potential_energy"] = float(pin.computePotentialEnergy(model, data, q))
    s["com"] = pin.centerOfMass(model, data, q).tolist()
    if fid is not None:
        pin.forwardKinematics(model, data, q)
        pin.updateFramePlacements(model, data)
        j = pin.computeFrameJacobian(model, data, q, fid, pin.LOCAL_WORLD_ALIGNED)
        s["tool_jacobian"] = j.tolist()
        s["tool_position"] = data.oMf[fid].translation.tolist()
    if floating:
        h = pin.computeCentroidalMomentum(model, data, q, qd)
        s["centroidal_momentum"] = np.concatenate([h.linear, h.angular]).tolist()
        s["centroidal_map"] = pin.ccrba(model, data, q, qd).copy().tolist()
        qi = pin.integrate(model, q, 0.1 * qd)
        s["integrate"] = file_q(model, qi, floating)
        s["difference"] = pin.difference(model, q, qi).tolist()
    self_check(model, data, q, qd, tau, fid, raw, s, worst)
    return s


def self_check(model, data, q, qd, tau, fid, raw, s, worst):
    """Residuals of identities between the outputs, relative to each quantity's scale."""
    a = np.array
    m = a(s["mass_matrix"])
    lower = np.tril(raw, -1)
    res = {
        "rnea(aba) - tau": (pin.rnea(model, data, q, qd, a(s["aba"])) - tau, tau),
        "bias - (C v + g)": (a(s["bias"]) - a(s["coriolis_matrix"]) @ qd - a(s["gravity"]), a(s["bias"])),
        "M M^-1 - I": (m @ pin.computeMinverse(model, data, q) - np.eye(model.nv), np.ones(1)),
        "K - v'Mv/2": (np.array([s["kinetic_energy"] - 0.5 * qd @ m @ qd]), np.array([s["kinetic_energy"]])),
        # crba fills the upper triangle; where it fills the lower one too, it must agree
        "M asymmetry": ((lower - np.tril(m, -1)) if np.any(lower) else np.zeros(1), m),
    }
    eig = np.linalg.eigvalsh(m)
    if eig[0] <= 0:
        raise SystemExit(f"mass matrix not positive definite: smallest eigenvalue {eig[0]:e}")
    worst["min eigenvalue of M"] = min(worst.get("min eigenvalue of M", np.inf), eig[0])
    if fid is not None:
        pin.forwardKinematics(model, data, q, qd)
        vf = pin.getFrameVelocity(model, data, fid, pin.LOCAL_WORLD_ALIGNED).vector
        res["J v - frame velocity"] = (a(s["tool_jacobian"]) @ qd - vf, vf)
    if "centroidal_map" in s:
        res["Ag v - h"] = (a(s["centroidal_map"]) @ qd - a(s["centroidal_momentum"]), a(s["centroidal_momentum"]))
        pin.centerOfMass(model, data, q, qd)  # fills data.vcom[0]
        vcom = data.vcom[0]
        res["h_linear - m vcom"] = (a(s["centroidal_momentum"][:3]) - pin.computeTotalMass(model) * vcom,
                                     a(s["centroidal_momentum"]))
        res["difference - 0.1 qd"] = (a(s["difference"]) - 0.1 * qd, 0.1 * qd)
    for name, (r, ref) in res.items():
        scale = np.max(np.abs(ref)) if np.any(ref) else 1.0
        rel = float(np.max(np.abs(r)) / scale)
        if rel > CHECK_TOL:
            raise SystemExit(f"self-check failed: {name} residual {rel:e} relative")
        worst[name] = max(worst.get(name, 0.0), rel)


def main():
    args = sys.argv[1:]
    floating = "--floating" in args
    args = [x for x in args if x != "--floating"]
    robot, urdf, out = args[:3]
    tool = args[3] if len(args) > 3 else None
    model = pin.buildModelFromUrdf(urdf, pin.JointModelFreeFlyer()) if floating else pin.buildModelFromUrdf(urdf)
    data = model.createData()
    fid = model.getFrameId(tool) if tool else None
    if fid is not None and fid >= model.nframes:
        raise SystemExit(f"no frame {tool}")
    names = [model.names[i] for i in range(2 if floating else 1, model.njoints)]
    rng = np.random.default_rng(SEED)
    worst = {}
    states = []
    inputs = []
    for k in range(9 if floating else 8):
        q, qf = draw_q(model, rng, floating)
        qd = rng.uniform(-2, 2, model.nv)
        qdd = rng.uniform(-2, 2, model.nv)
        tau = rng.uniform(-5, 5, model.nv)
        if k == 8:  # identity base pose, zero velocity
            q[:7] = qf[:7] = [0, 0, 0, 0, 0, 0, 1]
            qd = np.zeros(model.nv)
        inputs.append((q, qf, qd, qdd, tau))
        s = {"q": qf.tolist(), "qd": qd.tolist(), "qdd": qdd.tolist(), "tau": tau.tolist()}
        s.update(outputs(model, data, q, qd, qdd, tau, fid, floating, worst))
        states.append(s)
    doc = {"robot": robot, "urdf": urdf.split("robots/")[-1], "joint_names": names,
           "gravity": model.gravity.linear.tolist(), "tool_frame": tool, "states": states}
    if floating:
        doc.update({"nq": len(states[0]["q"]), "nv": model.nv, "root_joint": model.names[1],
                    "total_mass": float(pin.computeTotalMass(model))})
        # state 0's inputs again, with gravity switched off
        q, qf, qd, qdd, tau = inputs[0]
        model.gravity = pin.Motion.Zero()
        s = {"q": qf.tolist(), "qd": qd.tolist(), "qdd": qdd.tolist(), "tau": tau.tolist()}
        s.update(outputs(model, data, q, qd, qdd, tau, fid, floating, worst))
        doc["zero_gravity_states"] = [s]
    with open(out, "w") as f:
        json.dump(doc, f)
    print(out, "nq", model.nq, "nv", model.nv, "total mass", pin.computeTotalMass(model), names)
    print("largest self-check residuals (relative):")
    for name, r in worst.items():
        print(f"  {name}: {r:.2e}")


if __name__ == "__main__":
    main()

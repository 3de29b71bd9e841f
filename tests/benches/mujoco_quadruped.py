"""Times MuJoCo's mj_step for the Solo-12 quadruped standing on flat ground with its
four feet in contact (a developer tool, not run by CI), to set against our own
contact step (`Simulator::step_with_contacts`, timed with criterion).

    pip install mujoco==4.1.0
    python3 tests/benches/mujoco_quadruped.py [--feet mesh|sphere] [--json OUT.json]

The model is the bundled solo12.urdf compiled by MuJoCo's URDF importer (meshes
resolved through a temporary copy with a <mujoco><compiler/> element), saved as MJCF
under a temporary directory and edited there:
- a free joint on base_link (MuJoCo's URDF importer otherwise welds the root to the world);
- a ground plane; only the four feet collide, and only with the ground (the other links'
  collision meshes stay in the model with contype = conaffinity = 0);
- --feet mesh (default): the URDF's foot collision mesh (MuJoCo collides its convex hull
  with the plane); --feet sphere: a sphere per foot at the foot mesh's centre, its radius
  set so that its lowest point is the mesh's lowest point in the standing pose;
- timestep 1 ms; every other option MuJoCo's default (printed: Euler, Newton solver,
  pyramidal cones, 100 iterations, tolerance 1e-8, condim 3, friction 1);
- twelve <position> actuators with kp = 5 N m/rad and kv = 0.1 N m s/rad holding
  HAA = 0, HFE = 0.8, KFE = -1.6 on every leg (example-robot-data's standing pose), so
  the PD torques are computed inside mj_step and the timed loop is mj_step alone;
- the base starts level, its height set so that the lowest foot point touches z = 0.

After 2 s of settling, the state is saved; each of 5 repetitions restores it and times
20000 Python calls of mujoco.mj_step(model, data) with time.perf_counter_ns (the median
is reported; each call includes the binding overhead, a few hundred ns). For reference
it also times mj_step(model, data, nstep=20000) (the loop in C) and 20000 mj_forward
calls at the settled state. Contacts (data.ncon) are counted in an untimed replay of
the same 20000 steps (MuJoCo is deterministic for a restored state).
"""
import argparse
import json
import math
import os
import pathlib
import platform
import statistics
import tempfile
import time
import xml.etree.ElementTree as ET

import mujoco
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
ROBOT = ROOT / "assets" / "example-robot-data" / "robots" / "solo_description"
URDF = ROBOT / "robots" / "solo12.urdf"
PACKAGE = "package://example-robot-data/robots/solo_description/meshes/"
LEGS = ["FL", "FR", "HL", "HR"]
STAND = {"HAA": 0.0, "HFE": 0.8, "KFE": -1.6}
KP, KD = 5.0, 0.1
TIMESTEP = 1e-3
SETTLE_S = 2.0
STEPS = 20000
REPEATS = 5


def compile_urdf(tmp):
    """URDF -> MJCF text: mesh paths made relative to an absolute meshdir."""
    text = URDF.read_text().replace(PACKAGE, "")
    compiler = (
        f'<mujoco><compiler meshdir="{ROBOT / "meshes"}" balanceinertia="true" '
        'discardvisual="true" fusestatic="false"/></mujoco>\n'
    )
    text = text.replace('<link name="base_link">', compiler + '  <link name="base_link">', 1)
    urdf = tmp / "solo12_mujoco.urdf"
    urdf.write_text(text)
    model = mujoco.MjModel.from_xml_path(str(urdf))
    out = tmp / "solo12_imported.xml"
    mujoco.mj_saveLastXML(str(out), model)
    tree = ET.parse(out)
    # The saved MJCF rounds to 6 significant digits; put back the compiled inertials in full.
    for body in tree.getroot().iter("body"):
        b = model.body(body.get("name"))
        inertial = body.find("inertial")
        for key, value in [("pos", b.ipos), ("quat", b.iquat), ("mass", b.mass), ("diaginertia", b.inertia)]:
            inertial.set(key, " ".join(repr(float(x)) for x in value))
    return tree


def edit(tree, feet, base_z=0.0, sphere=None):
    """The benchmark's edits to the imported MJCF (see the module docstring)."""
    mj = tree.getroot()
    ET.SubElement(mj, "option", timestep=repr(TIMESTEP))
    world = mj.find("worldbody")
    ground = ET.Element("geom", name="ground", type="plane", size="0 0 1", contype="0", conaffinity="1")
    world.insert(0, ground)
    base = world.find("body[@name='base_link']")
    base.set("pos", f"0 0 {base_z!r}")
    base.insert(0, ET.Element("freejoint", name="root_joint"))
    for body in base.iter("body"):
        for geom in body.findall("geom"):
            geom.set("contype", "0")
            geom.set("conaffinity", "0")
    for leg in LEGS:
        foot = base.find(f".//body[@name='{leg}_FOOT']")
        mesh = foot.find("geom")
        mesh.set("name", f"{leg}_foot_mesh")
        if feet == "mesh":
            mesh.set("contype", "1")
        else:
            centre, radius = sphere
            ET.SubElement(foot, "geom", name=f"{leg}_foot_sphere", type="sphere",
                          pos=" ".join(repr(float(c)) for c in centre), size=repr(radius),
                          contype="1", conaffinity="0", density="0")
    actuators = ET.SubElement(mj, "actuator")
    for leg in LEGS:
        for joint in STAND:
            ET.SubElement(actuators, "position", name=f"{leg}_{joint}_pd", joint=f"{leg}_{joint}",
                          kp=repr(KP), kv=repr(KD))
    return ET.ElementTree(mj)


def build(tree, feet, tmp, base_z=0.0, sphere=None):
    root = ET.fromstring(ET.tostring(tree.getroot()))
    xml = tmp / f"solo12_{feet}.xml"
    edit(ET.ElementTree(root), feet, base_z, sphere).write(xml)
    model = mujoco.MjModel.from_xml_path(str(xml))
    return model, xml


def stand(model, data):
    mujoco.mj_resetData(model, data)
    for leg in LEGS:
        for joint, angle in STAND.items():
            data.qpos[model.jnt_qposadr[model.joint(f"{leg}_{joint}").id]] = angle
            data.ctrl[model.actuator(f"{leg}_{joint}_pd").id] = angle
    mujoco.mj_forward(model, data)


def foot_mesh_points(model, data, leg):
    """World coordinates of the foot mesh's vertices (MuJoCo stores them in the geom frame)."""
    g = model.geom(f"{leg}_foot_mesh")
    m = g.dataid[0]
    verts = model.mesh_vert[model.mesh_vertadr[m]:model.mesh_vertadr[m] + model.mesh_vertnum[m]]
    return data.geom_xpos[g.id] + verts @ data.geom_xmat[g.id].reshape(3, 3).T


def tilt_deg(quat):
    """Angle between the base z axis and the world z axis."""
    w, x, y, z = quat
    return math.degrees(math.acos(max(-1.0, min(1.0, 1.0 - 2.0 * (x * x + y * y)))))


def rpy_deg(quat):
    w, x, y, z = quat
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    return math.degrees(roll), math.degrees(pitch)


def cpu_model():
    try:
        for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--feet", choices=["mesh", "sphere"], default="mesh")
    ap.add_argument("--json", type=pathlib.Path)
    ap.add_argument("--keep", action="store_true", help="keep the generated MJCF (path printed)")
    args = ap.parse_args()

    tmp = pathlib.Path(tempfile.mkdtemp(prefix="mujoco_solo12_"))
    imported = compile_urdf(tmp)

    # Standing pose at base z = 0: where the feet are, to place the base and size the spheres.
    probe, _ = build(imported, "mesh", tmp)
    data = mujoco.MjData(probe)
    stand(probe, data)
    lows, sphere = {}, None
    for leg in LEGS:
        # The pose's signs: each foot straight below its hip, left and right mirrored.
        hip, toe = data.xpos[probe.body(f"{leg}_SHOULDER").id], data.xpos[probe.body(f"{leg}_FOOT").id]
        mirror = data.xpos[probe.body(f"{leg[0]}{'R' if leg[1] == 'L' else 'L'}_FOOT").id]
        assert abs(toe[0] - hip[0]) < 1e-3 and toe[2] < hip[2] - 0.2, (leg, hip, toe)
        assert np.allclose(toe * [1, -1, 1], mirror, atol=1e-12), (leg, toe, mirror)
        pts = foot_mesh_points(probe, data, leg)
        lows[leg] = float(pts[:, 2].min())
    foot = probe.body("FL_FOOT").id
    centre_world = data.geom_xpos[probe.geom("FL_foot_mesh").id].copy()
    if args.feet == "sphere":
        # Centre at the mesh geom's centre (in the foot body frame); radius down to the lowest point.
        rot = data.xmat[foot].reshape(3, 3)
        centre = rot.T @ (centre_world - data.xpos[foot])
        sphere = (centre, float(centre_world[2] - lows["FL"]))
    base_z = -min(lows.values())
    model, xml = build(imported, args.feet, tmp, base_z, sphere)
    data = mujoco.MjData(model)
    stand(model, data)

    for i in range(round(SETTLE_S / TIMESTEP)):
        mujoco.mj_step(model, data)
    settled = mujoco.MjData(model)
    mujoco.mj_copyData(settled, model, data)
    base_pos = data.qpos[:3].copy()
    base_quat = data.qpos[3:7].copy()
    roll, pitch = rpy_deg(base_quat)
    joint_err = max(abs(data.qpos[model.jnt_qposadr[model.joint(f"{l}_{j}").id]] - a)
                    for l in LEGS for j, a in STAND.items())

    def restore():
        mujoco.mj_copyData(data, model, settled)

    # Contacts over the timed trajectory (untimed replay).
    restore()
    ncon = []
    for _ in range(STEPS):
        mujoco.mj_step(model, data)
        ncon.append(data.ncon)
    end_z = float(data.qpos[2])
    end_tilt = tilt_deg(data.qpos[3:7])

    step = mujoco.mj_step
    per_step = []
    for _ in range(REPEATS):
        restore()
        t0 = time.perf_counter_ns()
        for _ in range(STEPS):
            step(model, data)
        per_step.append((time.perf_counter_ns() - t0) / STEPS / 1e3)
    per_nstep = []
    for _ in range(REPEATS):
        restore()
        t0 = time.perf_counter_ns()
        step(model, data, nstep=STEPS)
        per_nstep.append((time.perf_counter_ns() - t0) / STEPS / 1e3)
    per_forward = []
    forward = mujoco.mj_forward
    for _ in range(REPEATS):
        restore()
        t0 = time.perf_counter_ns()
        for _ in range(STEPS):
            forward(model, data)
        per_forward.append((time.perf_counter_ns() - t0) / STEPS / 1e3)

    opt = model.opt
    result = {
        "mujoco": mujoco.__version__,
        "python": platform.python_version(),
        "machine": {"processor": platform.processor() or platform.machine(), "cpu_count": os.cpu_count(),
                    "cpu_model": cpu_model(), "load_average": os.getloadavg(),
                    "platform": platform.platform()},
        "model": {
            "feet": args.feet, "nq": model.nq, "nv": model.nv, "nu": model.nu, "ngeom": model.ngeom,
            "mass_kg": float(sum(model.body_mass)),
            "sphere_radius_m": sphere[1] if sphere else None,
            "timestep_s": opt.timestep,
            "integrator": mujoco.mjtIntegrator(opt.integrator).name,
            "solver": mujoco.mjtSolver(opt.solver).name,
            "cone": mujoco.mjtCone(opt.cone).name,
            "jacobian": mujoco.mjtJacobian(opt.jacobian).name,
            "iterations": opt.iterations, "tolerance": opt.tolerance,
            "ls_iterations": opt.ls_iterations, "noslip_iterations": opt.noslip_iterations,
            "impratio": opt.impratio,
            "condim": int(model.geom_condim[model.geom("ground").id]),
            "friction": model.geom_friction[model.geom("ground").id].tolist(),
            "kp": KP, "kd": KD, "pose": STAND,
        },
        "initial_base_z_m": base_z,
        "settled": {
            "after_s": SETTLE_S, "base_xyz_m": base_pos.tolist(), "base_quat_wxyz": base_quat.tolist(),
            "roll_deg": roll, "pitch_deg": pitch, "tilt_deg": tilt_deg(base_quat),
            "max_joint_error_rad": float(joint_err),
        },
        "timed_region": {
            "steps": STEPS, "ncon_min": min(ncon), "ncon_max": max(ncon),
            "ncon_mean": statistics.fmean(ncon), "end_base_z_m": end_z, "end_tilt_deg": end_tilt,
        },
        "us_per_step": statistics.median(per_step),
        "us_per_step_runs": per_step,
        "us_per_step_nstep": statistics.median(per_nstep),
        "us_per_step_nstep_runs": per_nstep,
        "us_per_forward": statistics.median(per_forward),
        "us_per_forward_runs": per_forward,
    }

    m = result["model"]
    print(f"MuJoCo {result['mujoco']}, Python {result['python']}, "
          f"{result['machine']['processor']}, {result['machine']['cpu_count']} CPUs")
    print(f"Solo-12 (nq {m['nq']}, nv {m['nv']}, {m['mass_kg']:.4f} kg), feet: {m['feet']}"
          + (f" (radius {m['sphere_radius_m'] * 1e3:.2f} mm)" if sphere else "")
          + f"; dt {m['timestep_s'] * 1e3:g} ms, {m['integrator']}, {m['solver']}, {m['cone']} cone, "
          f"{m['iterations']} iterations, tolerance {m['tolerance']:g}, condim {m['condim']}")
    s = result["settled"]
    print(f"base z {base_z:.4f} m at start; after {SETTLE_S:g} s: z {s['base_xyz_m'][2]:.4f} m, "
          f"roll {s['roll_deg']:+.3f} deg, pitch {s['pitch_deg']:+.3f} deg, "
          f"joints within {s['max_joint_error_rad']:.3f} rad of the pose")
    t = result["timed_region"]
    if result["machine"]["cpu_model"]:
        print(f"CPU: {result['machine']['cpu_model']}; load average {os.getloadavg()[0]:.2f} at the end")
    print(f"{'':24}{'us (median of 5)':>18}{'min':>8}  runs")
    for label, key in [("mj_step (Python loop)", "us_per_step"), ("mj_step (nstep, C loop)", "us_per_step_nstep"),
                       ("mj_forward", "us_per_forward")]:
        runs = " ".join(f"{x:.2f}" for x in result[key + "_runs"])
        print(f"{label:24}{result[key]:18.2f}{min(result[key + '_runs']):8.2f}  {runs}")
    print(f"ncon over the {STEPS} timed steps: min {t['ncon_min']}, max {t['ncon_max']}, "
          f"mean {t['ncon_mean']:.2f}; end z {t['end_base_z_m']:.4f} m, tilt {t['end_tilt_deg']:.3f} deg")
    if args.json:
        args.json.write_text(json.dumps(result, indent=2) + "\n")
    if args.keep:
        print(f"MJCF: {xml}")
    else:
        for f in tmp.iterdir():
            f.unlink()
        tmp.rmdir()


if __name__ == "__main__":
    main()

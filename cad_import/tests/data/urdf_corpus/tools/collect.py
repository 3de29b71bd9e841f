#!/usr/bin/env python3
"""Re-collects the URDF corpus of `cad_import/tests/urdf_corpus.rs`.

Installs the robot-description packages and urdfdom (its `check_urdf` tool) from
PyPI into a scratch virtual environment, copies the chosen expanded `.urdf` files
(not the meshes) with the licence and README of their description into this
folder, and writes `manifest.tsv`: one row per `.urdf` of the corpus (the
packages' and the hand-written ones in `handwritten/`) with its package, licence
urdfdom's verdict (`check_urdf` exit status and the first error or warning it
logs), and, counted here from the XML, its degrees of freedom and meshes (the Rust test
checks its import against both).

    python3 cad_import/tests/data/urdf_corpus/tools/collect.py

Each package's folder keeps its hand-written SOURCE.md. Re-running it on the same
package versions reproduces the folder byte for byte.
"""

import os
import shutil
import subprocess
import sys
import tempfile
import venv
import xml.etree.ElementTree as ElementTree
from dataclasses import dataclass
from pathlib import Path

CORPUS = Path(__file__).resolve().parent.parent
URDFDOM = "cmeel-urdfdom==6.0.0"


@dataclass
class Package:
    """A PyPI package of robot descriptions and what to take from it."""

    name: str
    version: str
    # Where its descriptions are, below the virtual environment.
    robots: str
    # The description folders (directly below `robots`) to take; None for all.
    chosen: list[str] | None
    # Description folder → why it is left out.
    excluded: dict[str, str]
    # Its licence file, below the site-packages folder.
    licence_file: str
    # The licence of every file, when the descriptions do not state their own.
    licence: str | None


PACKAGES = [
    Package(
        name="example-robot-data",
        version="6.0.0",
        robots="lib/python3*/site-packages/cmeel.prefix/share/example-robot-data/robots",
        chosen=None,
        excluded={"alex_description": "CC-BY-NC-ND-4.0 (no derivatives, non-commercial)"},
        licence_file="example_robot_data-6.0.0.dist-info/licenses/LICENSE",
        licence=None,
    ),
    Package(
        name="icub-models",
        version="3.2.0",
        robots="share/iCub/robots",
        # The newest simulated iCub, two real robots of other generations, and the
        # two stand-alone parts; the other models are near copies of these.
        chosen=["iCubGazeboV2_7", "iCubGenova03", "iCubGenova11", "left_hand_mk3", "left_wrist_mk2"],
        excluded={},
        licence_file="icub_models-3.2.0.dist-info/LICENSE",
        licence="CC-BY-SA-4.0",
    ),
]


def install(scratch: Path) -> Path:
    """A virtual environment with the packages and urdfdom; returns its site-packages."""
    venv.create(scratch, with_pip=True)
    pip = scratch / "bin" / "pip"
    wanted = [f"{p.name}=={p.version}" for p in PACKAGES] + [URDFDOM]
    subprocess.run([pip, "install", "-q", *wanted], check=True)
    (site,) = scratch.glob("lib/python3*/site-packages")
    return site


def readme_licence(description: Path) -> str:
    """The `license:` line of the description's README (example-robot-data's convention)."""
    readme = description / "README.md"
    if readme.exists():
        for line in readme.read_text(encoding="utf-8").splitlines():
            if line.lower().startswith("license:"):
                return line.split(":", 1)[1].strip()
    return "see the package LICENSE"


def verdict(check_urdf: Path, lib: Path, urdf: Path) -> tuple[int, str]:
    """urdfdom's `check_urdf` exit status and the first error (or warning) it logs.

    urdfdom logs some errors and still exits 0 (it drops the element it could not
    read), so the message is kept whatever the status.
    """
    env = dict(os.environ, LD_LIBRARY_PATH=str(lib))
    run = subprocess.run([check_urdf, urdf], capture_output=True, text=True, env=env)
    lines = [l.strip() for l in (run.stderr + run.stdout).splitlines()]
    said = [" ".join(l.split()) for l in lines if l.lower().startswith(("error", "warning"))]
    return run.returncode, (said[0] if said else "")


def counts(urdf: Path) -> tuple[int, int]:
    """The degrees of freedom (1 per revolute, continuous, prismatic joint, 6 per
    floating joint) and the meshes of the
    links' visuals and collisions, counted from the XML."""
    robot = ElementTree.parse(urdf).getroot()
    freedoms = {"revolute": 1, "continuous": 1, "prismatic": 1, "floating": 6}
    moving = sum(freedoms.get(j.get("type"), 0) for j in robot.findall("joint"))
    meshes = sum(1 for link in robot.findall("link") for shape in link if shape.tag in ("visual", "collision")
                 for geometry in shape.findall("geometry")[:1] for first in list(geometry)[:1] if first.tag == "mesh")
    return moving, meshes


def collect(package: Package, scratch: Path, site: Path) -> None:
    """Copies the package's chosen `.urdf` files, with their READMEs and licences."""
    (robots,) = scratch.glob(package.robots)
    out = CORPUS / package.name
    # SOURCE.md, written by hand, stays.
    if (out / "robots").exists():
        shutil.rmtree(out / "robots")
    for urdf in sorted(robots.glob("*/**/*.urdf")):
        description = robots / urdf.relative_to(robots).parts[0]
        if description.name in package.excluded:
            continue
        if package.chosen is not None and description.name not in package.chosen:
            continue
        target = out / "robots" / urdf.relative_to(robots)
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(urdf, target)
        for extra in ("LICENSE", "README.md"):
            if (description / extra).exists():
                shutil.copyfile(description / extra, out / "robots" / description.name / extra)
    shutil.copyfile(site / package.licence_file, out / "LICENSE")


def main() -> None:
    with tempfile.TemporaryDirectory() as scratch:
        site = install(Path(scratch))
        for package in PACKAGES:
            collect(package, Path(scratch), site)
        prefix = site / "cmeel.prefix"
        rows = []
        for urdf in sorted(CORPUS.glob("*/**/*.urdf")):
            inside = urdf.relative_to(CORPUS)
            package = next((p for p in PACKAGES if p.name == inside.parts[0]), None)
            if package is None:
                name, licence = "hand-written for this repository", "MIT OR Apache-2.0"
            else:
                name = f"{package.name} {package.version}"
                licence = package.licence or readme_licence(CORPUS / package.name / "robots" / inside.parts[2])
            status, message = verdict(prefix / "bin" / "check_urdf", prefix / "lib", urdf)
            moving, meshes = counts(urdf)
            rows.append((str(inside), name, licence, str(status), message, str(moving), str(meshes)))
        with open(CORPUS / "manifest.tsv", "w", encoding="utf-8") as manifest:
            manifest.write("file\tpackage\tlicence\turdfdom_exit\turdfdom_message\tdof\tmeshes\n")
            for row in rows:
                manifest.write("\t".join(row) + "\n")
        refused = sum(row[3] != "0" for row in rows)
        print(f"{len(rows)} files; urdfdom's check_urdf refuses {refused}", file=sys.stderr)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Re-collects the URDF corpus of `cad_import/tests/urdf_corpus.rs`.

Installs the robot-description package and urdfdom (its `check_urdf` tool) from
PyPI into a scratch virtual environment, copies every expanded `.urdf` file (not
the meshes) with the licence and README of its description into this folder,
and writes `manifest.tsv`: one row per `.urdf` of the corpus (the package's and
the hand-written ones in `handwritten/`) with its package, licence and urdfdom's
verdict (`check_urdf` exit status and the first error or warning it logs).

    python3 cad_import/tests/data/urdf_corpus/tools/collect.py

Descriptions whose licence forbids derivatives or commercial use are left out
(EXCLUDED below). Re-running it on the same package versions reproduces the
folder byte for byte.
"""

import os
import shutil
import subprocess
import sys
import tempfile
import venv
from pathlib import Path

CORPUS = Path(__file__).resolve().parent.parent
PACKAGE = "example-robot-data"
VERSION = "6.0.0"
URDFDOM = ("cmeel-urdfdom", "6.0.0")
# Description folder → why it is left out.
EXCLUDED = {
    "alex_description": "CC-BY-NC-ND-4.0 (no derivatives, non-commercial)",
}


def install(scratch: Path) -> Path:
    """A virtual environment with the package and urdfdom; returns its site-packages."""
    venv.create(scratch, with_pip=True)
    pip = scratch / "bin" / "pip"
    subprocess.run(
        [pip, "install", "-q", f"{PACKAGE}=={VERSION}", f"{URDFDOM[0]}=={URDFDOM[1]}"],
        check=True,
    )
    (site,) = scratch.glob("lib/python3*/site-packages")
    return site


def licence_of(description: Path) -> str:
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


def main() -> None:
    with tempfile.TemporaryDirectory() as scratch:
        site = install(Path(scratch))
        prefix = site / "cmeel.prefix"
        robots = prefix / "share" / PACKAGE / "robots"
        out = CORPUS / PACKAGE
        # SOURCE.md, written by hand, stays.
        if (out / "robots").exists():
            shutil.rmtree(out / "robots")
        for urdf in sorted(robots.glob("*/**/*.urdf")):
            description = robots / urdf.relative_to(robots).parts[0]
            if description.name in EXCLUDED:
                continue
            target = out / "robots" / urdf.relative_to(robots)
            target.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(urdf, target)
            for extra in ("LICENSE", "README.md"):
                if (description / extra).exists():
                    shutil.copyfile(description / extra, out / "robots" / description.name / extra)
        (dist_info,) = site.glob(f"{PACKAGE.replace('-', '_')}-{VERSION}.dist-info")
        shutil.copyfile(dist_info / "licenses" / "LICENSE", out / "LICENSE")
        rows = []
        for urdf in sorted(CORPUS.glob("*/**/*.urdf")):
            inside = urdf.relative_to(CORPUS)
            if inside.parts[0] == PACKAGE:
                package, licence = f"{PACKAGE} {VERSION}", licence_of(out / "robots" / inside.parts[2])
            else:
                package, licence = "hand-written for this repository", "MIT OR Apache-2.0"
            status, message = verdict(prefix / "bin" / "check_urdf", prefix / "lib", urdf)
            rows.append((str(inside), package, licence, str(status), message))
        with open(CORPUS / "manifest.tsv", "w", encoding="utf-8") as manifest:
            manifest.write("file\tpackage\tlicence\turdfdom_exit\turdfdom_message\n")
            for row in rows:
                manifest.write("\t".join(row) + "\n")
        refused = sum(row[3] != "0" for row in rows)
        print(f"{len(rows)} files; urdfdom's check_urdf refuses {refused}", file=sys.stderr)


if __name__ == "__main__":
    main()

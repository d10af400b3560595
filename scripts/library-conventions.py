#!/usr/bin/env python3
"""Writes tests/site/library-conventions.json: what scipy, GLM and Eigen do with a few fixed rotations, so that
tests/site/converter-libraries.test.js checks the converter's library snippets against the libraries themselves
(docs/converter.md, "The library table"). npm test reads the committed table and needs none of these libraries.

Needs: python3 with scipy (pip install scipy), g++ with GLM and Eigen headers (Debian: libglm-dev libeigen3-dev).
Run: python3 scripts/library-conventions.py
"""
import json
import math
import pathlib
import platform
import subprocess
import sys
import tempfile
import warnings

import numpy as np
import scipy
from scipy.spatial.transform import Rotation

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUT = ROOT / "tests" / "site" / "library-conventions.json"
# The versions alone, which the page prints ("checked against scipy 1.17 …") without carrying the whole table.
VERSIONS_OUT = ROOT / "web" / "converter" / "library-versions.json"
SEQUENCES = ["XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ", "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"]


def fixtures():
    """Unit quaternions [w, x, y, z] (one with w < 0, one half turn) and Euler triples in radians."""
    quats = [
        [0.8, 0.2, -0.4, 0.4],
        [-0.3, 0.5, 0.7, -0.4],
        [0.0, 0.6, 0.0, 0.8],
        [0.9, -0.1, 0.3, 0.3],
    ]
    angles = [[0.3, -0.7, 1.1], [2.5, 0.4, -1.9], [-1.2, 1.3, 0.2], [0.05, -0.25, 2.9]]
    out = []
    for q, a in zip(quats, angles):
        n = math.sqrt(sum(c * c for c in q))
        out.append({"q": [c / n for c in q], "angles": a})
    return out


def scalar_last(q):
    return [q[1], q[2], q[3], q[0]]


def flat(m):
    return [float(v) for v in np.asarray(m).reshape(-1)]


def scipy_part(fx):
    part = {
        "fromQuatScalarLast": [flat(Rotation.from_quat(scalar_last(f["q"])).as_matrix()) for f in fx],
        "fromQuatScalarFirst": [
            flat(Rotation.from_quat(f["q"], scalar_first=True).as_matrix()) for f in fx
        ],
        "asQuat": [flat(Rotation.from_quat(scalar_last(f["q"])).as_quat()) for f in fx],
        "asRotvec": [flat(Rotation.from_quat(scalar_last(f["q"])).as_rotvec()) for f in fx],
        "asMrp": [flat(Rotation.from_quat(scalar_last(f["q"])).as_mrp()) for f in fx],
        "fromMatrixAsQuat": [],
        "fromEuler": {},
        "asEuler": {},
    }
    for f in fx:
        m = np.asarray(Rotation.from_quat(scalar_last(f["q"])).as_matrix())
        part["fromMatrixAsQuat"].append(flat(Rotation.from_matrix(m).as_quat()))
    for seq in SEQUENCES:
        for name in (seq.upper(), seq.lower()):
            part["fromEuler"][name] = [flat(Rotation.from_euler(name, f["angles"]).as_matrix()) for f in fx]
            part["asEuler"][name] = [
                flat(Rotation.from_quat(scalar_last(f["q"])).as_euler(name)) for f in fx
            ]
    return part


def cpp_part(fx):
    source = ROOT / "scripts" / "library-conventions.cpp"
    with tempfile.TemporaryDirectory() as tmp:
        exe = pathlib.Path(tmp) / "library-conventions"
        subprocess.run(
            ["g++", "-std=c++17", "-O1", "-I/usr/include/eigen3", str(source), "-o", str(exe)], check=True
        )
        text = f"{len(fx)}\n" + "\n".join(
            " ".join(repr(v) for v in f["q"] + f["angles"]) for f in fx
        )
        run = subprocess.run([str(exe)], input=text, capture_output=True, text=True, check=True)
    return json.loads(run.stdout)


def main():
    # scipy warns at a gimbal lock (the half-turn fixture locks some sequences): the table records what it returns.
    warnings.simplefilter("ignore", UserWarning)
    fx = fixtures()
    cpp = cpp_part(fx)
    table = {
        "about": "Written by scripts/library-conventions.py; read by tests/site/converter-libraries.test.js.",
        "versions": {
            "scipy": scipy.__version__,
            "numpy": np.__version__,
            "python": platform.python_version(),
            **cpp["versions"],
        },
        "fixtures": fx,
        "scipy": scipy_part(fx),
        "glm": cpp["glm"],
        "eigen": cpp["eigen"],
    }
    OUT.write_text(json.dumps(table) + "\n")
    VERSIONS_OUT.write_text(json.dumps(table["versions"], indent=2) + "\n")
    print(f"wrote {OUT.relative_to(ROOT)}: scipy {scipy.__version__}, GLM {cpp['versions']['glm']}, "
          f"Eigen {cpp['versions']['eigen']}", file=sys.stderr)


if __name__ == "__main__":
    main()

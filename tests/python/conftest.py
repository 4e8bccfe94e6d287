"""Shared set-up of the Python module's tests (run by ctest as `python_module`, or by hand:
PYTHONPATH=build/app/python /usr/bin/python3 -m pytest tests/python).

The module is imported here, unconditionally: without it the whole suite fails at collection.
"""
import os
import pathlib
import subprocess
import sys

import pytest

import easel  # noqa: F401  (no importorskip: a missing module is a failure)

ROOT = pathlib.Path(__file__).resolve().parents[2]
SIZE = (160, 90)  # small renders: llvmpipe renders them in well under a second


def _easel_executable():
    exe = os.environ.get("EASEL_EXECUTABLE")
    if exe:
        return pathlib.Path(exe)
    # The build tree: <build>/app/python/easel/__init__.py -> <build>/app/easel
    return pathlib.Path(easel.__file__).resolve().parents[2] / "easel"


@pytest.fixture(scope="session")
def easel_exe():
    exe = _easel_executable()
    if not exe.is_file():
        pytest.fail(f"the easel executable is not at {exe} (set EASEL_EXECUTABLE)")
    return exe


def run(args, env=None, check=True):
    """Runs a command; returns the CompletedProcess (text output)."""
    r = subprocess.run([str(a) for a in args], capture_output=True, text=True, env=env, timeout=600)
    if check and r.returncode != 0:
        raise AssertionError(f"{args} exited {r.returncode}:\n{r.stdout}\n{r.stderr}")
    return r


def python_env(extra=None, drop=()):
    """The environment for a child python3 that imports this easel module."""
    env = dict(os.environ)
    package_dir = str(pathlib.Path(easel.__file__).resolve().parents[1])
    env["PYTHONPATH"] = package_dir + os.pathsep + env.get("PYTHONPATH", "")
    for k in drop:
        env.pop(k, None)
    env.update(extra or {})
    return env


@pytest.fixture
def painted_scene(tmp_path):
    """The demo with painted pigment density on the sphere (signed values) and keys, saved as GLB."""
    import numpy as np

    scene = easel.open()
    sphere = scene.node("Sphere")
    y = sphere.positions()[:, 1]
    scene.key_paint(nodes="Sphere", map="pigment", frame=1)
    scene.frame = 10
    sphere.paint("pigment.density", np.where(y > 0.0, 1.5, -0.75).astype(np.float32))
    scene.key_paint(nodes="Sphere")
    path = tmp_path / "painted.glb"
    scene.save(path)
    return scene, path


sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))

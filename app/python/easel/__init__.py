"""Easel from Python: scenes, art direction, headless rendering and scripts.

The module is the editor's own model and renderer: scenes are read and written by the same code as the
``easel`` executable, every edit goes through the editor's commands (so ``scene.undo()`` and
``scene.redo()`` work as Ctrl+Z and Ctrl+Shift+Z do), and images are rendered by ``easel render``'s code on a
headless EGL context (no display needed). docs/python.md is the manual.

    import easel
    scene = easel.open()                      # the bundled demo
    scene.apply_style_preset("wet-on-wet")
    scene.params["bleedingRadius"] = 12
    image = easel.render(scene, size=(960, 540))   # float32 (540, 960, 4)
"""

import atexit as _atexit
import collections as _collections
import os as _os

from ._errors import BadValueError, ClampWarning, EaselWarning, Error, UnknownNameError, WrongTypeError
from . import _easel
from ._easel import Material, MaterialParams, Node, Scene, StyleParams

__all__ = [
    "open", "demo", "render", "render_sequence", "run_script", "main", "read_image",
    "styles", "style_presets", "material_presets", "channels", "gpu_renderer",
    "Scene", "Node", "Material", "StyleParams", "MaterialParams", "FrameProgress",
    "Error", "UnknownNameError", "WrongTypeError", "BadValueError", "EaselWarning", "ClampWarning",
]

styles = _easel.styles
style_presets = _easel.style_presets
material_presets = _easel.material_presets
channels = _easel.channels
gpu_renderer = _easel.gpu_renderer

# The headless context goes before the interpreter does (EGL must still be there to release it).
_atexit.register(_easel._shutdown)

FrameProgress = _collections.namedtuple(
    "FrameProgress", ["frame", "index", "count", "path", "skipped", "fps", "elapsed", "eta"])
FrameProgress.__doc__ = """One frame of a sequence done: the frame number, how many are done (from 1) of
`count`, the file written ("" when none is), whether it was already valid on disk (resume=True), frames per
second so far, seconds elapsed and the estimated seconds left (None until known)."""


def _path(p):
    return "" if p is None else _os.fspath(p)


def open(path=None):
    """Opens a scene file (.gltf, .glb, .obj, .ply, .off, .stl); None opens the bundled demo with its
    default look (the watercolor-default preset), as ``easel`` does without a SCENE."""
    return _easel.open(_path(path))


def demo():
    """The bundled demo scene (``open(None)``)."""
    return open(None)


def render(scene, size=(960, 540), frame=None, targets="output", output=None, *, scale=None, quality=None,
           dtype=None, aovs=None, all_controls=False, bake=True):
    """Renders the scene headless as ``easel render`` does and returns the image as a NumPy array.

    size: (width, height) in pixels. frame: None renders the scene as it is now (``easel render SCENE``);
    a frame number evaluates the painted keys, parameter keys and animations there (``easel render
    --frames N``). targets: a target name (returns one array) or a list of names (returns a dict by name).
    Arrays are (height, width, 4): float32 for every target by default (display targets hold 0..1 as the
    renderer stores them, control targets keep their signed values); ``dtype="uint8"`` returns display
    targets as the bytes the PNG writer stores. output: also writes the first target to this .png/.exr
    (with aovs: the targets as parts of one multi-part EXR), with the command line's writers.
    scale, quality, all_controls, bake: ``--scale``, ``--quality``, ``--all-controls``, ``--no-bake``.
    """
    return _easel.render(scene, tuple(size), frame, targets, None if output is None else _path(output), scale,
                         quality, dtype, aovs, all_controls, bake)


def render_sequence(scene, frames=None, output=None, *, size=(960, 540), targets=None, progress=None,
                    resume=False, fps=None, scale=None, quality=None, dtype=None, aovs=None, all_controls=False,
                    bake=True):
    """Renders a frame sequence as ``easel render --frames A-B[:STEP] --output PATTERN`` does.

    frames: a range (``range(1, 25)``, ``range(1, 49, 2)``), a frame number, "A-B[:STEP]", or None for the
    scene's timeline range. output: a file pattern whose run of '#' is the frame number (shot.####.png or
    .exr); each frame is written atomically while the next renders. Without output (or with targets=), the
    frames' images are returned as a dict {frame: array} ({frame: {target: array}} for a list of targets);
    with output only, the list of files written. progress: called after each frame with a FrameProgress.
    resume: skips frames already valid on disk. Ctrl+C (KeyboardInterrupt) and an exception in progress stop
    the sequence after a complete frame.
    """
    images = output is None or targets is not None
    if targets is None:
        targets = "output"
    callback = None
    if progress is not None:
        def callback(*values):
            progress(FrameProgress(*values))
    return _easel.render_sequence(scene, frames, None if output is None else _path(output), tuple(size), targets,
                                  scale, quality, dtype, aovs, all_controls, bake, images, resume, fps, callback)


def run_script(scene, path=None, *, text=None, script_output=None):
    """Runs a JSON-lines script (docs/scripting.md) on the scene through the editor's script runner, without
    a window. The model ops all run; of the application's ops, open, save, render and quit run here and the
    window's (screenshot, pointer, drag, slide, look, quality, idle, stats, wait, cancel, thumbnails, close,
    background work) fail with a message naming easel --script. Paths in the script are relative to its folder
    and follow the editor's rules (written only inside its folder or script_output). Returns {"lines",
    "commands", "quit", "warnings"}; the first failing line raises Error("FILE:LINE: op: problem")."""
    return _easel.run_script(scene, None if path is None else _path(path), text,
                             None if script_output is None else _path(script_output))


def main(argv=None):
    """The easel command line without the editor window: ``main(["render", "scene.glb", "--output",
    "f.png"])`` parses the arguments with easel's option parser and runs the same command. Returns the exit
    status (failures print "easel: reason" on stderr and return 1)."""
    import sys
    return _easel.main(list(sys.argv[1:] if argv is None else argv))


def read_image(path):
    """An image file (PNG, EXR, ...) as float32 (height, width, channels)."""
    return _easel.read_image(_path(path))

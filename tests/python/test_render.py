"""Rendering through Python equals `easel render`: the same files (PNG within 1/255, EXR exactly), the same
frames of a sequence, and `python3 -m easel` runs the command line's own code."""
import numpy as np
import pytest

import easel
from conftest import SIZE, python_env, run

W, H = SIZE
SIZE_ARG = f"{W}x{H}"


def test_still_png_equals_easel_render(easel_exe, painted_scene, tmp_path):
    scene, path = painted_scene
    cli = tmp_path / "cli.png"
    run([easel_exe, "render", path, "--output", cli, "--size", SIZE_ARG])
    on_disk = easel.read_image(cli)

    image = easel.render(scene, size=SIZE)  # the scene in memory, as saved
    assert image.dtype == np.float32 and image.shape == (H, W, 4)
    assert np.abs(image - on_disk).max() <= 1.0 / 255.0 + 1e-6

    reopened = easel.render(easel.open(path), size=SIZE, dtype="uint8")
    assert reopened.dtype == np.uint8
    assert np.array_equal(reopened, np.round(on_disk * 255.0).astype(np.uint8))


def test_float_target_exr_is_exact(easel_exe, painted_scene, tmp_path):
    scene, path = painted_scene
    cli = tmp_path / "pigment.exr"
    run([easel_exe, "render", path, "--target", "pigmentCtrl", "--output", cli, "--size", SIZE_ARG])
    on_disk = easel.read_image(cli)

    mine = tmp_path / "mine.exr"
    ctrl = easel.render(scene, size=SIZE, targets="pigmentCtrl", output=mine)
    assert ctrl.dtype == np.float32
    assert ctrl.min() < 0.0 < ctrl.max(), "signed control values are kept"
    # EXR holds half floats: the array rounded to half is the file, bit for bit.
    assert np.array_equal(ctrl.astype(np.float16).astype(np.float32), on_disk[..., : ctrl.shape[2]])
    assert np.array_equal(easel.read_image(mine), on_disk)


def test_keyed_frame_equals_easel_render_frames(easel_exe, painted_scene, tmp_path):
    scene, path = painted_scene
    run([easel_exe, "render", path, "--frames", "5", "--output", tmp_path / "f.####.png", "--size", SIZE_ARG,
         "--progress", "none"])
    on_disk = easel.read_image(tmp_path / "f.0005.png")
    frame5 = easel.render(scene, size=SIZE, frame=5)
    assert np.abs(frame5 - on_disk).max() <= 1.0 / 255.0 + 1e-6
    # The keys are evaluated there: frame 5 lies between the unpainted key (1) and the painted one (10).
    frame1 = easel.render(scene, size=SIZE, frame=1)
    assert np.abs(frame5 - frame1).max() > 0.01
    assert scene.frame == 10, "rendering a frame leaves the scene's own time alone"


def test_sequence_with_progress(easel_exe, painted_scene, tmp_path):
    scene, path = painted_scene
    seen = []
    written = easel.render_sequence(scene, frames=range(1, 4), output=tmp_path / "py.####.png", size=SIZE,
                                    progress=seen.append)
    assert [p.frame for p in seen] == [1, 2, 3]
    assert [p.index for p in seen] == [1, 2, 3] and all(p.count == 3 for p in seen)
    assert written == [str(tmp_path / f"py.000{f}.png") for f in (1, 2, 3)]
    run([easel_exe, "render", path, "--frames", "1-3", "--output", tmp_path / "cli.####.png", "--size",
         SIZE_ARG, "--progress", "none"])
    for f in (1, 2, 3):
        a = easel.read_image(tmp_path / f"py.000{f}.png")
        b = easel.read_image(tmp_path / f"cli.000{f}.png")
        assert np.abs(a - b).max() <= 1.0 / 255.0 + 1e-6

    # Without an output: the images, by frame; several targets: a dict per frame.
    images = easel.render_sequence(scene, frames=range(1, 4, 2), size=SIZE, targets=["output", "pigmentCtrl"])
    assert sorted(images) == [1, 3]
    assert images[3]["pigmentCtrl"].dtype == np.float32
    assert np.abs(images[1]["output"] - easel.read_image(tmp_path / "cli.0001.png")).max() <= 1.0 / 255.0 + 1e-6

    # resume skips frames already valid on disk.
    seen.clear()
    easel.render_sequence(scene, frames="1-3", output=tmp_path / "py.####.png", size=SIZE, resume=True,
                          progress=seen.append)
    assert all(p.skipped for p in seen)

    # ... of the same render only: the scene edited in memory (its file unchanged) renders them again.
    scene.params["saturation"] = 0.3
    seen.clear()
    easel.render_sequence(scene, frames="1-3", output=tmp_path / "py.####.png", size=SIZE, resume=True,
                          progress=seen.append)
    assert not any(p.skipped for p in seen)


def test_progress_exception_stops_the_sequence(tmp_path):
    scene = easel.open()

    def stop(p):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        easel.render_sequence(scene, frames=range(1, 5), output=tmp_path / "s.####.png", size=(32, 18),
                              progress=stop)
    # The frame being written completed; no other started.
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.0001.png"]


def test_several_targets(painted_scene):
    scene, _ = painted_scene
    out = easel.render(scene, size=SIZE, targets=["output", "pigmentCtrl", "depth"], dtype="uint8")
    assert set(out) == {"output", "pigmentCtrl", "depth"}
    assert out["output"].dtype == np.uint8  # a display target
    assert out["pigmentCtrl"].dtype == np.float32  # float targets stay float


def test_python_m_easel_is_easel(easel_exe, painted_scene, tmp_path):
    _, path = painted_scene
    env = python_env()
    args = ["render", path, "--size", SIZE_ARG, "--style", "oil", "--param", "renderScale=0.5"]
    run(["/usr/bin/python3", "-m", "easel", *args, "--output", tmp_path / "m.png"], env=env)
    run([easel_exe, *args, "--output", tmp_path / "e.png"])
    assert np.array_equal(easel.read_image(tmp_path / "m.png"), easel.read_image(tmp_path / "e.png"))

    info_py = run(["/usr/bin/python3", "-m", "easel", "info", path], env=env)
    info_cli = run([easel_exe, "info", path])
    assert info_py.stdout == info_cli.stdout

    # The same one-line reasons and exit status (2: a wrong command line; 1: the work failed).
    for bad, status in ((["render", "--size", "0x5", "--output", "x.png"], 2),
                        (["render", path, "--param", "nope=1", "--output", tmp_path / "x.png"], 1),
                        (["render", tmp_path / "missing.glb", "--output", tmp_path / "x.png"], 1)):
        a = run(["/usr/bin/python3", "-m", "easel", *bad], env=env, check=False)
        b = run([easel_exe, *bad], check=False)
        assert a.returncode == b.returncode == status
        assert a.stderr == b.stderr and a.stderr.startswith("easel: ") and a.stderr.count("\n") == 1
    assert easel.main(["--help"]) == 0


def test_render_without_display(easel_exe, tmp_path):
    # Neither side has a display: the demo rendered to NumPy equals `easel render`'s PNG within 1/255.
    png, npy = tmp_path / "cli.png", tmp_path / "py.npy"
    run(["env", "-u", "DISPLAY", "-u", "WAYLAND_DISPLAY", easel_exe, "render", "--size", "160x90", "--output", png])
    code = ("import easel, numpy; a = easel.render(easel.open(), size=(160, 90)); "
            f"numpy.save({str(npy)!r}, a); print(a.shape, a.dtype)")
    r = run(["env", "-u", "DISPLAY", "-u", "WAYLAND_DISPLAY", "/usr/bin/python3", "-c", code], env=python_env())
    assert r.stdout.strip() == "(90, 160, 4) float32"
    mine, on_disk = np.load(npy), easel.read_image(png)
    assert mine.shape[:2] == on_disk.shape[:2]
    assert float(mine[..., :3].mean()) > 0.05
    assert np.abs(mine[..., :3] - on_disk[..., :3]).max() <= 1.0 / 255.0 + 1e-6


def test_script_without_display_is_refused_clearly(easel_exe, tmp_path):
    script = tmp_path / "s.jsonl"
    script.write_text('{"op":"style","name":"oil"}\n')
    r = run(["env", "-u", "DISPLAY", "-u", "WAYLAND_DISPLAY", easel_exe, "--script", script], check=False)
    assert r.returncode == 1
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1
    assert lines[0].startswith("easel: --script needs a display")
    assert "xvfb-run" in lines[0] and "Python module" in lines[0]

"""Editing through Python: the model listed, every edit through the editor's commands (undo / redo exact),
the declarations' ranges and errors, presets, painting, NoiseFX and keys, scripts without a window."""
import warnings

import numpy as np
import pytest

import easel
from conftest import ROOT, SIZE


def test_scene_contents():
    scene = easel.open()
    assert scene.path is None
    assert [n.name for n in scene.nodes] == ["Ground", "Sphere", "Torus", "Box", "Cylinder", "Sun"]
    sphere = scene.node("Sphere")
    assert sphere.mesh is not None and sphere.vertex_count > 0
    assert sphere.positions().shape == (sphere.vertex_count, 3)
    assert scene.node("Sun").light and scene.lights[0]["type"] == "directional"
    assert len(scene.materials) >= 5 and scene.materials[0].kind == "painterly"
    assert scene.cameras == [] and scene.animations == []
    assert scene.style == "watercolor"
    assert "bleedingRadius" in scene.params and "renderScale" in scene.params.keys()
    info = scene.params.info("bleedingRadius")
    assert info["type"] in ("float", "int") and info["min"] <= info["default"] <= info["max"]
    assert isinstance(scene.info(), dict)
    assert "watercolor" in easel.styles() and "wet-on-wet" in easel.style_presets()
    assert "pigment.density" in easel.channels()


def test_undo_redo_every_kind_of_edit():
    scene = easel.open()
    before_radius = scene.params["bleedingRadius"]
    noise_before = scene.noise("pigment.density")  # the demo's look has scene-wide NoiseFX
    scene.params["bleedingRadius"] = 12
    assert scene.params["bleedingRadius"] == 12 and scene.undo_label == "Set bleedingRadius"
    scene.style = "oil"
    sphere = scene.node("Sphere")
    sphere.paint("edge.intensity", 0.5, vertices=[0, 1, 2])
    sphere.paint("edge.intensity", 0.25, vertices=[2], mode="add")
    painted = sphere.painted("edge.intensity")
    assert painted[:3].tolist() == [0.5, 0.5, 0.75] and painted[3:].max() == 0.0
    sphere.translation = (0.0, 2.0, 0.0)
    scene.set_noise("pigment.density", scale=3.0)
    scene.set_timeline(first=1, last=48, fps=25)
    assert scene.modified

    for _ in range(7):
        assert scene.undo()
    assert scene.timeline == {"first": 1, "last": 120, "fps": 24.0}
    assert scene.noise("pigment.density") == noise_before
    assert sphere.translation == (-1.600000023841858, 1.0, 0.30000001192092896)
    assert sphere.painted("edge.intensity").max() == 0.0
    assert scene.style == "watercolor" and scene.params["bleedingRadius"] == before_radius
    assert not scene.undo()

    for _ in range(7):
        assert scene.redo()
    assert not scene.redo()
    assert scene.style == "oil" and scene.timeline["fps"] == 25.0
    assert np.array_equal(sphere.painted("edge.intensity"), painted)
    assert scene.noise("pigment.density") == dict(noise_before, enabled=True, scale=3.0)


def test_parameter_errors_and_clamping():
    scene = easel.open()
    with pytest.raises(easel.UnknownNameError) as e:
        scene.params["noSuchParameter"] = 1
    assert isinstance(e.value, KeyError) and isinstance(e.value, easel.Error)
    assert str(e.value) == "style 'watercolor' has no parameter 'noSuchParameter'"
    with pytest.raises(KeyError):
        scene.params["noSuchParameter"]
    with pytest.raises(TypeError) as e:
        scene.params["bleedingRadius"] = "wide"
    assert str(e.value) == "parameter 'bleedingRadius' expects a number"
    with pytest.raises(easel.BadValueError):
        scene.params["bleedingRadius"] = float("nan")
    with pytest.raises(easel.UnknownNameError):
        scene.style = "pastel"
    with pytest.raises(easel.UnknownNameError, match="unknown channel 'pigment.glow'"):
        scene.node("Sphere").paint("pigment.glow", 1.0)
    with pytest.raises(easel.UnknownNameError, match="no node or mesh named 'Teapot'"):
        scene.node("Teapot")
    with pytest.raises(easel.UnknownNameError, match="no style preset 'nope'"):
        scene.apply_style_preset("nope")

    info = scene.params.info("bleedingRadius")
    with pytest.warns(easel.ClampWarning, match="was clamped to its range"):
        scene.params["bleedingRadius"] = info["max"] + 1000
    assert scene.params["bleedingRadius"] == info["max"]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(easel.ClampWarning):
            scene.params["bleedingRadius"] = -1e9

    with pytest.raises(easel.Error) as e:
        easel.open("/nonexistent/scene.glb")
    assert "/nonexistent/scene.glb" in str(e.value) and "\n" not in str(e.value)
    with pytest.raises(easel.BadValueError, match="size"):
        easel.render(scene, size=(0, 10))
    with pytest.raises(easel.UnknownNameError, match="no target 'nope' \\(available: "):
        easel.render(scene, size=(16, 16), targets="nope")


def test_presets_by_name_and_path():
    scene = easel.open()
    scene.apply_style_preset("oil-glazed")
    assert scene.style == "oil" and scene.undo_label.startswith("Preset")
    scene.apply_style_preset(ROOT / "presets" / "styles" / "charcoal-default.json")
    assert scene.style == "charcoal"
    scene.undo()
    assert scene.style == "oil"

    before = [dict(m.params.items()) for m in scene.materials]
    scene.apply_material_preset("glossy", node="Sphere")
    sphere_material = scene.node("Sphere").materials[0]
    assert dict(sphere_material.params.items()) != before[sphere_material.index]
    scene.apply_material_preset("matte")  # every material, one step
    scene.undo()
    scene.undo()
    assert [dict(m.params.items()) for m in scene.materials] == before


def test_dab_flood_noise_and_keys():
    scene = easel.open()
    sphere = scene.node("Sphere")
    top = sphere.positions(world=True)[np.argmax(sphere.positions()[:, 1])]
    written = scene.dab(top, radius=0.4, channel="abstraction.detail", value=1.0, strength=1.0, node="Sphere")
    values = sphere.painted("abstraction.detail")
    assert written > 0 and values.max() > 0.5 and np.count_nonzero(values) == written
    with pytest.warns(easel.EaselWarning, match="dab changed nothing"):
        scene.dab((100.0, 100.0, 100.0), radius=0.1)

    scene.flood("edge.width", 0.4, nodes=["Box", "Torus"])
    assert np.allclose(scene.node("Box").painted("edge.width"), 0.2)
    mat = scene.node("Torus").materials[0]
    mat.set_noise("pigment.variation", space="world", scale=2.0, intensity=0.5)
    assert mat.noise("pigment.variation")["space"] == "world"
    with pytest.warns(easel.ClampWarning):
        mat.set_noise("pigment.variation", intensity=50.0)
    assert mat.noise("pigment.variation")["intensity"] == 10.0

    scene.key_param("bleedingRadius", 2, frame=1)
    scene.key_param("bleedingRadius", 20, frame=21, interpolation="linear")
    scene.frame = 11
    assert scene.params["bleedingRadius"] == pytest.approx(11.0)
    keys = scene.param_keys
    assert keys[0]["param"] == "bleedingRadius" and [k["frame"] for k in keys[0]["keys"]] == [1, 21]

    scene.key_paint(nodes="Sphere", frame=1)
    scene.frame = 21  # a keyed map takes its keyed values at every frame: paint after moving there
    sphere.paint("abstraction.detail", 0.0)
    scene.key_paint(nodes="Sphere")
    scene.frame = 1
    assert np.array_equal(sphere.painted("abstraction.detail"), values)
    scene.frame = 11
    assert np.allclose(sphere.painted("abstraction.detail"), values * 0.5, atol=1e-6)
    assert [k["frames"] for k in scene.paint_keys if k["map"] == "abstraction"] == [[1, 21]]


def test_worked_example(tmp_path):
    # docs/python.md, "A worked example"
    scene = easel.open()
    scene.apply_style_preset("wet-on-wet")
    sphere = scene.node("Sphere")
    upper = sphere.positions()[:, 1] > 0.0
    scene.key_paint(nodes="Sphere", map="pigment", frame=1)
    scene.frame = 24
    sphere.paint("pigment.density", 1.0, vertices=upper)
    scene.key_paint(nodes="Sphere")
    scene.key_param("bleedingRadius", 4, frame=1)
    scene.key_param("bleedingRadius", 16, frame=24)
    frames = easel.render_sequence(scene, frames=range(1, 25, 11), size=(240, 135))
    assert sorted(frames) == [1, 12, 23]
    assert all(a.shape == (135, 240, 4) and a.dtype == np.float32 for a in frames.values())
    assert np.abs(frames[23] - frames[1]).max() > 0.01
    scene.save(tmp_path / "wet-sphere.glb")

    again = easel.open(tmp_path / "wet-sphere.glb")
    assert again.style == scene.style
    assert [k["frames"] for k in again.paint_keys] == [[1, 24]]
    assert [k["value"] for k in again.param_keys[0]["keys"]] == [4.0, 16.0]
    again.frame = 24
    assert np.array_equal(again.node("Sphere").painted("pigment.density"), sphere.painted("pigment.density"))


def test_run_script_headless(tmp_path):
    script = tmp_path / "edit.jsonl"
    script.write_text("\n".join([
        '{"op":"select","name":"Sphere"}',
        '{"op":"style","name":"watercolor"}',
        '{"op":"param","name":"bleedingRadius","value":9}',
        '{"op":"brush","channel":"pigment.density","mode":"add","radius_px":40,"strength":0.5}',
        '{"op":"stroke","points":[[0.30,0.45],[0.36,0.45]]}',
        '{"op":"flood","channel":"edge.intensity","value":0.4}',
        '{"op":"frame","frame":1}',
        '{"op":"key","what":"paint"}',
        '{"op":"undo"}',
        '{"op":"redo"}',
        '{"op":"save","path":"out/painted.glb"}',
        '{"op":"render","path":"out/shot.####.png","size":[64,36],"frames":"1-2"}',
    ]) + "\n")
    (tmp_path / "out").mkdir()
    scene = easel.open()
    result = easel.run_script(scene, script)
    assert result["commands"] == 12 and not result["quit"]
    assert scene.params["bleedingRadius"] == 9
    assert np.allclose(scene.node("Sphere").painted("edge.intensity"), 0.2)
    assert (tmp_path / "out" / "painted.glb").is_file()
    assert (tmp_path / "out" / "shot.0002.png").is_file()
    assert scene.path == str(tmp_path / "out" / "painted.glb")

    window = tmp_path / "window.jsonl"
    window.write_text('{"op":"param","name":"bleedingRadius","value":3}\n{"op":"screenshot","path":"x.png"}\n')
    with pytest.raises(easel.Error) as e:
        easel.run_script(scene, window)
    assert str(e.value).startswith(f"{window}:2: screenshot: needs the editor window")
    assert scene.params["bleedingRadius"] == 3  # the lines before it ran

    with pytest.raises(easel.Error, match="outside the script's folder"):
        easel.run_script(scene, text='{"op":"save","path":"/tmp/../elsewhere.glb"}', script_output=None)
    with pytest.raises(easel.Error, match=r"script:1: brush: unknown mode 'glow'"):
        easel.run_script(scene, text='{"op":"brush","mode":"glow"}')

"""The scripts of examples/python run as a user runs them (a subprocess with the built
module on PYTHONPATH), small: each output exists, is an image of the size asked for and
shows something."""
import os
import pathlib
import shutil
import subprocess
import sys

import numpy as np
import pytest

PIL = pytest.importorskip("PIL.Image")

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples" / "python"


def run_example(name, *args):
    env = dict(os.environ, MPLBACKEND="Agg")
    env.pop("DISPLAY", None)  # never open a window
    done = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)], env=env,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    return done.stdout


def shows_something(image):
    """Not one flat colour: some pixels differ clearly from the corner's (background)."""
    rgb = np.asarray(image.convert("RGB"), dtype=float)
    return np.mean(np.abs(rgb - rgb[0, 0]).max(-1) > 20) > 0.02


def test_colin27_nibabel(data_dir, tmp_path):
    pytest.importorskip("matplotlib")
    pytest.importorskip("nibabel")
    head = data_dir / "mricron" / "ch2.nii.gz"
    if not head.exists():
        pytest.skip("missing %s: run scripts/fetch-data" % head)
    figure, frame = tmp_path / "figure.png", tmp_path / "frame.png"
    run_example("colin27_nibabel.py", "--input", head, "--size", 64, "--dpi", 40,
                "--output", figure, "--image", frame)
    with PIL.open(frame) as image:
        assert image.size == (64, 64) and shows_something(image)
    with PIL.open(figure) as image:
        assert image.size == (400, 180) and shows_something(image)  # 10 x 4.5 in at 40 dpi


def test_field_and_mesh(tmp_path):
    output = tmp_path / "field.png"
    printed = run_example("field_and_mesh.py", "--output", output, "--size", 64, "--grid", 24)
    assert "abuffer" in printed
    with PIL.open(output) as image:
        assert image.format == "PNG" and image.size == (64, 64) and shows_something(image)
        rgb = np.asarray(image.convert("RGB"), dtype=int)
    # The orange torus is there beside the viridis field: some pixels are red-dominant.
    assert np.mean(rgb[..., 0] > rgb[..., 2] + 40) > 0.005


def test_orbit(tmp_path):
    gif, mp4 = tmp_path / "orbit.gif", tmp_path / "orbit.mp4"
    printed = run_example("orbit.py", "--steps", 4, "--size", 64, "--output", gif,
                          "--mp4", mp4)
    assert printed.count(" ms\n") >= 4  # a time per frame
    with PIL.open(gif) as image:
        assert image.format == "GIF" and image.size == (64, 64) and image.n_frames == 4
        frames = []
        for k in range(4):
            image.seek(k)
            assert shows_something(image)
            frames.append(np.asarray(image.convert("RGB"), dtype=int))
    assert np.abs(frames[0] - frames[2]).max() > 20  # the camera moved
    assert mp4.exists() == (shutil.which("ffmpeg") is not None)

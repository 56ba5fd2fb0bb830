"""The volfuse module: scenes from files, dicts and numpy arrays; frames as numpy arrays;
errors as exceptions with the CLI's messages; the persistent renderer; no leaks."""
import json
import resource
import subprocess

import numpy as np
import pytest

import volfuse


def blob(shape, seed=3):
    """Smooth blobs in [0, 255] as uint8, indexed [i, j, k]."""
    rng = np.random.default_rng(seed)
    grid = np.stack(np.meshgrid(*[np.linspace(-1, 1, n) for n in shape], indexing="ij"), -1)
    values = np.zeros(shape)
    for _ in range(5):
        centre = rng.uniform(-0.5, 0.5, 3)
        values += np.exp(-np.sum((grid - centre) ** 2, -1) / 0.08)
    return np.round(values / values.max() * 255).astype(np.uint8)


def scene_dict(file, size=(64, 64)):
    return {
        "image": {"size": list(size)},
        "volumes": [{"file": file, "window": [0, 255],
                     "transfer_function": {"preset": "mri-brain"}}],
        "render": {"renderer": "raycast", "step": 0.5},
    }


def write_nrrd(path, array):
    """A raw NRRD of a uint8 array indexed [i, j, k] (i fastest on disk)."""
    header = ("NRRD0004\ntype: uint8\ndimension: 3\nsizes: %d %d %d\nencoding: raw\n"
              "space: right-anterior-superior\n"
              "space directions: (1,0,0) (0,1,0) (0,0,1)\nspace origin: (0,0,0)\n\n"
              % array.shape)
    path.write_bytes(header.encode() + array.tobytes(order="F"))


def test_demo_renders_float_and_uint8():
    scene = volfuse.Scene.demo()
    image = volfuse.render(scene, size=(48, 32))
    assert image.shape == (32, 48, 4) and image.dtype == np.float32
    assert 0.0 <= image.min() and image[..., :3].max() > 0.05
    image8, stats = volfuse.render(scene, size=(48, 32), dtype="uint8", return_stats=True)
    assert image8.dtype == np.uint8
    np.testing.assert_array_equal(image8, np.round(np.clip(image, 0, 1) * 255).astype(np.uint8))
    assert stats["samples"] > 0 and stats["wall_ms"] > 0


def test_numpy_volume_renders_as_the_same_data_read_from_a_file(tmp_path):
    data = blob((40, 32, 24))
    write_nrrd(tmp_path / "blob.nrrd", data)
    from_file = volfuse.render(volfuse.Scene(scene_dict("blob.nrrd"), base_dir=str(tmp_path)))
    fortran = volfuse.Volume(np.asfortranarray(data))  # used without copying
    c_order = volfuse.Volume(np.ascontiguousarray(data))  # copied into the files' order
    for volume in (fortran, c_order):
        assert volume.shape == (40, 32, 24) and volume.dtype == "uint8"
        image = volfuse.render(volfuse.Scene(scene_dict(volume)))
        np.testing.assert_array_equal(image, from_file)
    as_float = volfuse.render(volfuse.Scene(scene_dict(volfuse.Volume(data.astype(np.float32)))))
    np.testing.assert_allclose(as_float, from_file, atol=2e-3)


def test_affine_places_the_volume_as_the_file_does(tmp_path):
    data = blob((24, 24, 24), seed=5)
    affine = np.array([[0, 2.0, 0, -20], [1.5, 0, 0, 5], [0, 0, 1.0, 3], [0, 0, 0, 1]])
    volume = volfuse.Volume(data, affine)
    np.testing.assert_array_equal(volume.affine, affine)
    header = ("NRRD0004\ntype: uint8\ndimension: 3\nsizes: 24 24 24\nencoding: raw\n"
              "space: right-anterior-superior\n"
              "space directions: (0,1.5,0) (2,0,0) (0,0,1)\nspace origin: (-20,5,3)\n\n")
    (tmp_path / "placed.nrrd").write_bytes(header.encode() + data.tobytes(order="F"))
    from_file = volfuse.Volume.load(str(tmp_path / "placed.nrrd"))
    np.testing.assert_allclose(from_file.affine, affine)
    a = volfuse.render(volfuse.Scene(scene_dict(volume)))
    b = volfuse.render(volfuse.Scene(scene_dict("placed.nrrd"), base_dir=str(tmp_path)))
    np.testing.assert_array_equal(a, b)


def test_nibabel_colin27_matches_the_cli(data_dir, cli, tmp_path):
    nib = pytest.importorskip("nibabel")
    path = data_dir / "mricron" / "ch2.nii.gz"
    if not path.exists():
        pytest.skip("missing %s: run scripts/fetch-data" % path)
    img = nib.load(str(path))
    data = np.asanyarray(img.dataobj)
    volume = volfuse.Volume(data, img.affine)
    description = scene_dict(volume, size=(96, 96))
    image = volfuse.render(volfuse.Scene(description), dtype="uint8")
    description["volumes"][0]["file"] = str(path)
    (tmp_path / "colin27.json").write_text(json.dumps(description))
    subprocess.run([cli, "render", str(tmp_path / "colin27.json"), "-o",
                    str(tmp_path / "cli.png")], check=True, capture_output=True)
    cli_image = volfuse.render(volfuse.Scene.load(str(tmp_path / "colin27.json")), dtype="uint8")
    np.testing.assert_array_equal(image, cli_image)


def test_bad_input_raises_with_the_loaders_message():
    with pytest.raises(volfuse.InputError, match=r"volumes"):
        volfuse.Scene({"volumes": 3})
    with pytest.raises(volfuse.InputError, match=r"3D array"):
        volfuse.Volume(np.zeros((4, 4)))
    with pytest.raises(volfuse.InputError, match=r"voxel type"):
        volfuse.Volume(np.zeros((4, 4, 4), dtype=np.int64))
    with pytest.raises(volfuse.InputError, match=r"4x4"):
        volfuse.Volume(np.zeros((4, 4, 4), dtype=np.uint8), np.eye(3))
    with pytest.raises(volfuse.InputError, match=r"no such|cannot|not found|open"):
        volfuse.Scene.load("/nonexistent/scene.json")
    with pytest.raises(volfuse.InputError, match=r"unknown renderer"):
        volfuse.render(volfuse.Scene.demo(), renderer="nope")
    with pytest.raises(volfuse.InputError, match=r"index 7 past the 3 vertices"):
        volfuse.Mesh([[0, 0, 0], [1, 0, 0], [0, 1, 0]], [[0, 1, 7]])
    assert issubclass(volfuse.InputError, ValueError)
    assert issubclass(volfuse.GLError, RuntimeError)


def test_mesh_from_arrays_joins_a_numpy_volume():
    vertices = np.array([[x, y, z] for x in (-6, 6) for y in (-6, 6) for z in (-6, 6)], float)
    faces = np.array([[0, 2, 1], [1, 2, 3], [4, 5, 6], [5, 7, 6], [0, 1, 4], [1, 5, 4],
                      [2, 6, 3], [3, 6, 7], [0, 4, 2], [2, 4, 6], [1, 3, 5], [3, 7, 5]])
    mesh = volfuse.Mesh(vertices, faces)
    assert (mesh.vertex_count, mesh.triangle_count) == (8, 12)
    description = scene_dict(volfuse.Volume(blob((32, 32, 32))))
    description["meshes"] = [{"file": mesh, "color": [0.2, 0.5, 1.0], "opacity": 0.3}]
    description["render"]["renderer"] = "abuffer"
    scene = volfuse.Scene(description)
    assert scene.meshes and scene.volumes
    with_mesh = volfuse.render(scene)
    description.pop("meshes")
    without = volfuse.render(volfuse.Scene(description))
    assert np.abs(with_mesh - without).max() > 0.05  # the translucent box is seen


def test_persistent_renderer_keeps_uploads_across_camera_and_tf_changes():
    scene = volfuse.Scene(scene_dict(volfuse.Volume(blob((48, 48, 48))), size=(64, 64)))
    renderer = volfuse.Renderer(scene)
    first = renderer.render()
    turned = renderer.render(scene.camera.orbit(40.0))
    assert np.abs(first - turned).max() > 0.02
    assert renderer.stats["bricks_uploaded"] == 0
    renderer.set_transfer_function(0, [[0.0, 0, 0, 0, 0], [0.3, 1, 0.2, 0.1, 0.4],
                                       [1.0, 1, 1, 1, 0.8]])
    assert renderer.reused_uploads
    recoloured = renderer.render()
    assert np.abs(recoloured - first).max() > 0.05
    # The same as a renderer made afresh for the new transfer function.
    fresh = scene_dict(volfuse.Volume(blob((48, 48, 48))), size=(64, 64))
    fresh["volumes"][0]["transfer_function"] = {
        "points": [[0.0, 0, 0, 0, 0], [0.3, 1, 0.2, 0.1, 0.4], [1.0, 1, 1, 1, 0.8]]}
    np.testing.assert_array_equal(recoloured, volfuse.render(volfuse.Scene(fresh)))
    renderer.set_transfer_function(0, "grayscale")
    with pytest.raises(volfuse.InputError, match="preset"):
        renderer.set_transfer_function(0, "no-such-preset")


def test_bsp_and_dch():
    scene = volfuse.Scene.demo()
    tree = volfuse.bsp(scene)
    assert tree["leaves"] >= 2 and tree["queue"] and tree["sets"]
    depth, histogram = volfuse.dch(scene, size=(40, 30))
    assert depth.shape == (30, 40) and depth.dtype == np.uint32
    assert sum(histogram) == 40 * 30 and len(histogram) == depth.max() + 1


def rss_mib():
    with open("/proc/self/status") as status:
        for line in status:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def test_no_leak_over_200_render_calls():
    scene = volfuse.Scene(scene_dict(volfuse.Volume(blob((32, 32, 32))), size=(32, 32)))
    for _ in range(20):  # warm: programs, driver caches, allocator pools
        volfuse.render(scene)
    before = rss_mib()
    for _ in range(200):
        volfuse.render(scene)
    grown = rss_mib() - before
    # A leak of one frame's image (16 KiB) or one volume upload (64 KiB) per call would
    # grow 3 or 12 MiB; allocator noise stays under 2.
    assert grown < 2.0, "RSS grew %.1f MiB over 200 render calls" % grown


def helices(count=12, points=40):
    """Helical streamlines in world mm whose coordinates are exact in float32 (multiples of
    1/64), so a .trk file stores them without rounding."""
    t = np.linspace(0, 4 * np.pi, points)
    lines = []
    for i in range(count):
        phase = 2 * np.pi * i / count
        line = np.stack([20 * np.cos(t + phase), 20 * np.sin(t + phase), 6 * t - 30 + i], 1)
        lines.append(np.round(line * 64) / 64)
    return lines


def lines_scene(file, **keys):
    entry = {"file": file, "radius": 1.2, "sides": 5, "color": [1, 0.7, 0.2], "opacity": 0.6}
    entry.update(keys)
    return {"image": {"size": [64, 64]}, "lines": [entry],
            "camera": {"eye": [150, -150, 60], "target": [0, 0, 8], "up": [0, 0, 1]},
            "render": {"renderer": "abuffer"}}


def test_lines_from_arrays_render_as_the_same_trk_file(tmp_path):
    nib = pytest.importorskip("nibabel")
    streamlines = helices()
    tractogram = nib.streamlines.Tractogram(streamlines, affine_to_rasmm=np.eye(4))
    nib.streamlines.save(tractogram, str(tmp_path / "helices.trk"))
    lines = volfuse.Lines(streamlines)
    assert len(lines) == 12 and lines.point_count == 12 * 40
    read = volfuse.Lines.load(str(tmp_path / "helices.trk"))
    assert (len(read), read.point_count) == (12, 12 * 40)
    for keys in ({}, {"max_lines": 5, "radius": 2.5, "sides": 8}):
        from_file = volfuse.render(volfuse.Scene(lines_scene("helices.trk", **keys),
                                                 base_dir=str(tmp_path)))
        from_arrays = volfuse.render(volfuse.Scene(lines_scene(lines, **keys)))
        assert from_file[..., 3].max() > 0.3  # the tubes are in view
        np.testing.assert_array_equal(from_arrays, from_file)
    thinned = volfuse.render(volfuse.Scene(lines_scene(lines, max_lines=3)))
    assert np.abs(thinned - from_arrays).max() > 0.05  # max_lines applies to arrays too


def test_dipy_bundle_streamlines_render_as_their_file(data_dir):
    nib = pytest.importorskip("nibabel")
    path = data_dir / "dipy_bundles" / "sub_1" / "AF_L.trk"
    if not path.exists():
        pytest.skip("missing %s: run scripts/fetch-data" % path)
    streamlines = nib.streamlines.load(str(path)).streamlines  # an ArraySequence, float32
    description = lines_scene(volfuse.Lines(streamlines), radius=0.8)
    description.pop("camera")  # framed around the bundle
    from_arrays = volfuse.render(volfuse.Scene(description))
    description["lines"][0]["file"] = str(path)
    from_file = volfuse.render(volfuse.Scene(description))
    assert from_file[..., 3].max() > 0.3
    # nibabel shifts the voxel-mm points in float32, the reader in double.
    np.testing.assert_allclose(from_arrays, from_file, atol=1e-3)


def test_lines_from_arrays_join_a_numpy_volume():
    description = lines_scene(volfuse.Lines(helices(4)))
    description["volumes"] = [{"file": volfuse.Volume(blob((32, 32, 32)),
                                                      np.diag([2.0, 2.0, 2.0, 1.0])),
                               "window": [0, 255],
                               "transfer_function": {"preset": "mri-brain"}}]
    scene = volfuse.Scene(description)
    assert len(scene.volumes) == 1 and len(scene.meshes) == 1
    with_lines = volfuse.render(scene)
    description.pop("lines")
    without = volfuse.render(volfuse.Scene(description))
    assert np.abs(with_lines - without).max() > 0.05  # the tubes are seen in the volume


def test_bad_streamlines_raise_input_error():
    good = np.zeros((3, 3)) + np.arange(3)[:, None]
    with pytest.raises(volfuse.InputError, match=r"expected a list of n x 3 arrays.*got int"):
        volfuse.Lines(3)
    with pytest.raises(volfuse.InputError, match=r"got a single array"):
        volfuse.Lines(good)
    with pytest.raises(volfuse.InputError, match=r"expected a list.*got str"):
        volfuse.Lines("AF_L.trk")
    with pytest.raises(volfuse.InputError, match=r"no streamlines: the list is empty"):
        volfuse.Lines([])
    with pytest.raises(volfuse.InputError,
                       match=r"streamlines\[1\]: expected an n x 3 array .*got shape \(5, 2\)"):
        volfuse.Lines([good, np.zeros((5, 2))])
    with pytest.raises(volfuse.InputError, match=r"streamlines\[0\]: .*got shape \(3,\)"):
        volfuse.Lines([np.zeros(3)])
    with pytest.raises(volfuse.InputError, match=r"streamlines\[0\]: .*array of numbers"):
        volfuse.Lines([[["a", "b", "c"], ["d", "e", "f"]]])
    with pytest.raises(volfuse.InputError, match=r"streamlines\[2\]: 1 point; .*at least 2"):
        volfuse.Lines([good, good, np.zeros((1, 3))])
    for bad in (np.nan, np.inf, -np.inf):
        points = good.copy()
        points[2, 1] = bad
        with pytest.raises(volfuse.InputError,
                           match=r"streamlines\[1\]: point 2 is not finite"):
            volfuse.Lines([good, points])


def test_preset_points_are_the_preset():
    assert "mri-brain" in volfuse.presets() and "viridis" in volfuse.presets()
    points = volfuse.preset_points("mri-brain")
    assert points.ndim == 2 and points.shape[1] == 5 and len(points) >= 2
    assert np.all((points >= 0) & (points <= 1)) and np.all(np.diff(points[:, 0]) >= 0)
    volume = volfuse.Volume(blob((32, 32, 32)))
    by_name = volfuse.render(volfuse.Scene(scene_dict(volume)))
    description = scene_dict(volume)
    description["volumes"][0]["transfer_function"] = {"points": points.tolist()}
    np.testing.assert_array_equal(volfuse.render(volfuse.Scene(description)), by_name)
    with pytest.raises(volfuse.InputError, match=r"mri-brain"):  # names the known ones
        volfuse.preset_points("no-such-preset")

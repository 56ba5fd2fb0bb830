#!/usr/bin/python3
"""The VTK peer of `volfuse bench` for scenes of several volumes: renders a
volfuse scene with VTK 9.1's multi-volume path (one vtkMultiVolume, one
vtkGPUVolumeRayCastMapper with one input port per volume) and times it frame
by frame.

Every volume is read and placed as bench/vtk_scene.py places it (the same code
as the one-volume peer bench/vtk_raycast.py), feeds port i of the shared mapper
and has its own vtkVolume on port i with its own property (window, transfer
function, opacity unit); `downsample: N` is the numpy box average of N x N x N
blocks. The mapper's sample distance, the camera, the orbit frames, the timing
and the JSON output are those of vtk_raycast.py.

Placement (--placement):
- `oriented` (default): each input is an oriented vtkImageData (origin and
  direction matrix in world, VTK 9's image orientation) and its vtkVolume's
  matrix is the identity. This gives VTK the tight box around the volumes.
- `user-matrix`: VTK data coordinates as read, world_from_data as each
  vtkVolume's user matrix. VTK 9.1 then computes vtkMultiVolume's box from
  seven transformed corners and one corner taken as a direction (w = 0), so
  the box is wrong (here: far larger than the volumes, so every ray marches
  through empty space; in general it can also cut a volume off). Same image,
  slower; kept to show the difference.
Either way the box is checked to hold every volume before anything is timed.

VTK 9.1's other multi-volume caveats, measured (bench/README.md): composite
blending only (a MIP shader fails to compile), no cropping (the image is
empty), shading on or off taken from volume 0 for all, and one input falls back
to the single-volume path, which ignores the volume's matrix; so this peer
wants two or more unshaded volumes.

Run it with Debian's /usr/bin/python3 (python3-vtk9, python3-numpy for
`downsample`) under an X server, e.g.
  xvfb-run -a -s "-screen 0 1024x768x24" /usr/bin/python3 bench/vtk_multivolume.py \
      bench/scenes/three-skulls.json --frames 20 --warmup 3 --json out/bench/vtk-multi.json
"""

import math
import os

import vtk

import vtk_scene as vs

TAG = "vtk_multivolume"


def check_multivolume_caveats(scene_path, vols):
    """Stops on scenes VTK 9.1's multi-volume path cannot render as volfuse does."""
    if len(vols) < 2:
        vs.fail(scene_path, "volumes",
                f"expected at least two volumes, got {len(vols)}: with one input VTK 9.1 takes the "
                "single-volume path and ignores the volume's matrix; use bench/vtk_raycast.py")
    for n, vol in enumerate(vols):
        if vol.get("shading", {}).get("enabled", False):
            vs.fail(scene_path, f"volumes[{n}].shading.enabled",
                    "expected false: VTK 9.1's vtkMultiVolume takes shading from volume 0 for all "
                    "volumes; this peer reproduces unshaded scenes only (bench/README.md)")


def oriented_image(scene_path, key, image, data_to_world):
    """A copy of `image` whose origin and direction put it in world: origin' + D (spacing i).

    Needs a rigid world_from_data (orthonormal linear part): VTK's direction
    matrix holds no scale. Checked on every corner voxel centre.
    """
    lin = [[data_to_world[i][j] for j in range(3)] for i in range(3)]
    for i in range(3):
        for j in range(3):
            dot = sum(lin[k][i] * lin[k][j] for k in range(3))
            if abs(dot - (1.0 if i == j else 0.0)) > 1e-6:
                vs.fail(scene_path, key + ".transform",
                        "expected a rigid placement for --placement oriented (VTK's direction matrix "
                        "holds no scale); use --placement user-matrix")
    out = vtk.vtkImageData()
    out.ShallowCopy(image)
    out.SetOrigin(*vs.mat_apply(data_to_world, list(image.GetOrigin())))
    direction = vtk.vtkMatrix3x3()
    for i in range(3):
        for j in range(3):
            direction.SetElement(i, j, lin[i][j])
    out.SetDirectionMatrix(direction)
    dims, spacing, origin = out.GetDimensions(), out.GetSpacing(), out.GetOrigin()
    for c in [(i, j, k) for i in (0, dims[0] - 1) for j in (0, dims[1] - 1) for k in (0, dims[2] - 1)]:
        local = [spacing[a] * c[a] for a in range(3)]
        p = [origin[i] + sum(lin[i][j] * local[j] for j in range(3)) for i in range(3)]
        if math.dist(p, vs.mat_apply(data_to_world, vs.data_point(image, c))) > 1e-3:
            raise vs.SceneError(f"{scene_path}: {key}: the oriented image misplaces voxel {c}; "
                                "bench/vtk_multivolume.py needs fixing")
    return out


def centre_box(image, data_to_world):
    """World bounds [xmin, xmax, ...] of the box between the outer voxel centres (VTK's box)."""
    dims = image.GetDimensions()
    pts = [vs.mat_apply(data_to_world, vs.data_point(image, (i, j, k)))
           for i in (0, dims[0] - 1) for j in (0, dims[1] - 1) for k in (0, dims[2] - 1)]
    return [f(p[a] for p in pts) for a in range(3) for f in (min, max)]


def check_box(scene_path, vtk_bounds, needed):
    """Raises unless vtkMultiVolume's box holds every volume's box (else VTK would cut it off)."""
    for a in range(3):
        if vtk_bounds[2 * a] > needed[2 * a] + 1e-3 or vtk_bounds[2 * a + 1] < needed[2 * a + 1] - 1e-3:
            raise vs.SceneError(
                f"{scene_path}: vtkMultiVolume's box {rounded(vtk_bounds)} does not hold the volumes "
                f"{rounded(needed)}: VTK would cut them off (try the other --placement)")


def rounded(values):
    return [round(v, 2) for v in values]


def add_options(parser):
    parser.add_argument("--placement", choices=["oriented", "user-matrix"], default="oriented",
                        help="how the volumes are put in world (see the file's docstring)")


def main(argv):
    args = vs.parse_args(argv, "Time VTK's vtkMultiVolume + vtkGPUVolumeRayCastMapper on a volfuse scene.",
                         add_options)
    scene = vs.load_scene(args.scene)
    vols = scene.get("volumes", [])
    check_multivolume_caveats(args.scene, vols)

    step = vs.render_settings(scene, TAG)
    mapper = vtk.vtkGPUVolumeRayCastMapper()
    vs.configure_mapper(mapper, step)  # one blend mode and step for every input
    multi = vtk.vtkMultiVolume()
    multi.SetMapper(mapper)

    keep = []  # images, producers and volumes stay referenced for the life of the window
    boxes, centre_boxes, described = [], [], []
    for n, vol in enumerate(vols):
        key = f"volumes[{n}]"
        image, data_to_world, slope, intercept = vs.load_volume(args.scene, vol, key)
        prop, window = vs.volume_property(args.scene, vol, key, image, slope, intercept)
        boxes.append(vs.world_box(image, data_to_world))
        centre_boxes.append(centre_box(image, data_to_world))
        volume = vtk.vtkVolume()
        volume.SetProperty(prop)
        if args.placement == "oriented":
            image = oriented_image(args.scene, key, image, data_to_world)
        else:
            volume.SetUserMatrix(vs.to_vtk_matrix(data_to_world))
        producer = vtk.vtkTrivialProducer()
        producer.SetOutput(image)
        mapper.SetInputConnection(n, producer.GetOutputPort())
        multi.SetVolume(volume, n)
        keep += [image, producer, volume]
        described.append({
            "name": vol.get("name", os.path.basename(vol["file"]).removesuffix(".gz").removesuffix(".nii")),
            "file": vol["file"],
            "downsample": vol.get("downsample", 1),
            "dims": list(image.GetDimensions()),
            "spacing": list(image.GetSpacing()),
            "window": list(window),
        })

    # VTK marches every ray through vtkMultiVolume's box, so it goes in the result.
    needed = [f(b[2 * a + m] for b in centre_boxes) for a in range(3) for m, f in ((0, min), (1, max))]
    vtk_bounds = list(multi.GetBounds())
    print(f"{TAG}: {len(vols)} volumes, placement {args.placement}; vtkMultiVolume box "
          f"{rounded(vtk_bounds)}, the volumes' (voxel centres) {rounded(needed)}")
    check_box(args.scene, vtk_bounds, needed)

    renderer, ren_win = vs.make_window(scene, multi)
    frame_ms, gl = vs.time_orbit(args, scene, renderer, ren_win, vs.union_box(boxes), TAG)
    vs.report(args, scene, step, frame_ms, gl, TAG, {
        "renderer": "vtkMultiVolume + vtkGPUVolumeRayCastMapper",
        "placement": args.placement,
        "window": [d["window"] for d in described],
        "volumes": described,
        "vtk_multivolume_bounds": vtk_bounds,
        "volume_bounds": needed,
    })
    return 0


if __name__ == "__main__":
    vs.run_main(main, TAG)

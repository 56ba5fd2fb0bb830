#!/usr/bin/python3
"""The VTK peer of `volfuse bench`: renders a one-volume volfuse scene with VTK
9.1's vtkGPUVolumeRayCastMapper and times it frame by frame.

It reads the same scene JSON as volfuse (docs/scene-format.md) and reproduces
what volfuse renders through bench/vtk_scene.py: the volume placed in world
exactly as volfuse places it (world_from_index = scene transform x the NIfTI
sform if sform_code > 0, else the qform if qform_code > 0, else the pixdim
scaling; voxel centres at integer indices; patient RAS), values mapped to s by
the window s = clamp((v - lo) / (hi - lo)), the transfer function's points
placed at v = lo + s (hi - lo), alpha as the opacity of a slab `opacity_unit`
thick (ScalarOpacityUnitDistance), trilinear interpolation, the scene's sample
distance along rays, and the same camera. Frame i of N is the scene camera
orbited by i * 360 / N degrees about its up axis through the target (Azimuth),
as `volfuse bench` does.

A frame's time is the wall-clock time of renWin.Render() followed by
renWin.WaitForCompletion() (glFinish), so all GL work of the frame is counted.

Run it with Debian's /usr/bin/python3 (python3-vtk9) under an X server, e.g.
  xvfb-run -a -s "-screen 0 1024x768x24" /usr/bin/python3 bench/vtk_raycast.py \
      bench/scenes/colin27.json --frames 20 --warmup 3 --json out/bench/vtk.json

Only what the benchmark needs is supported: one NIfTI volume with a "points"
transfer function. Anything else stops with a message naming the key. Several
volumes: bench/vtk_multivolume.py.
"""


import vtk_scene as vs

TAG = "vtk_raycast"


def main(argv):
    args = vs.parse_args(argv, "Time VTK's vtkGPUVolumeRayCastMapper on a volfuse scene.")
    scene = vs.load_scene(args.scene)
    vols = scene.get("volumes", [])
    if len(vols) != 1:
        vs.fail(args.scene, "volumes", f"expected exactly one volume for the VTK peer, got {len(vols)} "
                "(several: bench/vtk_multivolume.py)")
    step = vs.render_settings(scene, TAG)
    volume, window, box = vs.single_volume(args.scene, vols[0], "volumes[0]", step)

    renderer, ren_win = vs.make_window(scene, volume)
    frame_ms, gl = vs.time_orbit(args, scene, renderer, ren_win, box, TAG)
    vs.report(args, scene, step, frame_ms, gl, TAG,
              {"renderer": "vtkGPUVolumeRayCastMapper", "window": list(window)})
    return 0


if __name__ == "__main__":
    vs.run_main(main, TAG)

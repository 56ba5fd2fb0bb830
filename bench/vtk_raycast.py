#!/usr/bin/python3
"""The VTK peer of `volfuse bench`: renders a one-volume volfuse scene with VTK
9.1's vtkGPUVolumeRayCastMapper (`--mapper gpu`, the default) or its CPU ray
caster vtkFixedPointVolumeRayCastMapper (`--mapper fixed-point`) and times it
frame by frame.

It reads the same scene JSON as volfuse (docs/scene-format.md) and reproduces
what volfuse renders through bench/vtk_scene.py: the volume placed in world
exactly as volfuse places it (world_from_index = scene transform x the NIfTI
sform if sform_code > 0, else the qform if qform_code > 0, else the pixdim
scaling; voxel centres at integer indices; patient RAS), values mapped to s by
the window s = clamp((v - lo) / (hi - lo)), the transfer function's points
placed at v = lo + s (hi - lo), alpha as the opacity of a slab `opacity_unit`
thick (ScalarOpacityUnitDistance), trilinear interpolation, the scene's sample
distance along rays, the scene's gradient shading when the volume has it (the
same vtkVolumeProperty for either mapper: ShadeOn with the scene's ambient,
diffuse, specular and shininess), and the same camera. Frame i of N is the
scene camera orbited by i * 360 / N degrees about its up axis through the
target (Azimuth), as `volfuse bench` does.

A frame's time is the wall-clock time of renWin.Render() followed by
renWin.WaitForCompletion() (glFinish), so all GL work of the frame is counted.

The fixed-point mapper is set up as the GPU one is (vtk_scene.make_mapper):
the same sample distance, also as its InteractiveSampleDistance,
AutoAdjustSampleDistances and LockSampleDistanceToInputSpacing off, one ray per
pixel. Its frame is the CPU ray cast (vtkMultiThreader, one thread per core or
LP_NUM_THREADS) plus drawing the image as a texture; its gradients and encoded
normals are computed in the first, untimed Render(). Both mappers are lit by
the same white headlight, two-sided, with a white ambient colour
(vtk_scene.volume_headlight: VTK's default black one zeroes the fixed-point
mapper's ambient term).

Run it with Debian's /usr/bin/python3 (python3-vtk9) under an X server, e.g.
  xvfb-run -a -s "-screen 0 1024x768x24" /usr/bin/python3 bench/vtk_raycast.py \
      bench/scenes/colin27.json --frames 20 --warmup 3 --json out/bench/vtk.json

Only what the benchmark needs is supported: one NIfTI volume with a "points"
transfer function. Anything else stops with a message naming the key. Several
volumes: bench/vtk_multivolume.py.
"""


import vtk

import vtk_scene as vs

TAG = "vtk_raycast"


def add_options(p):
    p.add_argument("--mapper", choices=sorted(vs.MAPPERS), default="gpu",
                   help="gpu: vtkGPUVolumeRayCastMapper (default); "
                        "fixed-point: vtkFixedPointVolumeRayCastMapper (CPU)")


def check_shading(scene_path, volume, shade):
    """Stops unless the mapper took the shaded path exactly when the scene asks for it.

    The fixed-point mapper decides in its first Render() (ShadingRequired, from
    the property's Shade flag) whether to compute encoded normals and shading
    tables; the GPU mapper builds its shader from the same flag.
    """
    mapper = volume.GetMapper()
    if isinstance(mapper, vtk.vtkFixedPointVolumeRayCastMapper) and bool(mapper.GetShadingRequired()) != shade:
        raise vs.SceneError(f"{scene_path}: volumes[0].shading: the fixed-point mapper's shading is "
                            f"{'on' if mapper.GetShadingRequired() else 'off'}, the scene's "
                            f"{'on' if shade else 'off'}")


def main(argv):
    args = vs.parse_args(argv, "Time VTK's vtkGPUVolumeRayCastMapper or vtkFixedPointVolumeRayCastMapper "
                         "on a volfuse scene.", add_options)
    scene = vs.load_scene(args.scene)
    vols = scene.get("volumes", [])
    if len(vols) != 1:
        vs.fail(args.scene, "volumes", f"expected exactly one volume for the VTK peer, got {len(vols)} "
                "(several: bench/vtk_multivolume.py)")
    step = vs.render_settings(scene, TAG)
    volume, window, box = vs.single_volume(args.scene, vols[0], "volumes[0]", step, args.mapper)
    prop = volume.GetProperty()
    shade = bool(prop.GetShade())
    shading = ({"ambient": prop.GetAmbient(), "diffuse": prop.GetDiffuse(), "specular": prop.GetSpecular(),
                "shininess": prop.GetSpecularPower()} if shade else None)
    print(f"{TAG}: {vs.MAPPERS[args.mapper]}, shading "
          + (", ".join(f"{k} {v:g}" for k, v in shading.items()) if shade else "off"))

    renderer, ren_win = vs.make_window(scene, volume)
    vs.volume_headlight(renderer)  # the same light for both mappers (white ambient: see there)
    frame_ms, gl = vs.time_orbit(args, scene, renderer, ren_win, box, TAG)
    check_shading(args.scene, volume, shade)
    fields = {"renderer": vs.MAPPERS[args.mapper], "mapper": args.mapper, "window": list(window),
              "shading": shading}
    if args.mapper == "fixed-point":
        fields["threads"] = volume.GetMapper().GetNumberOfThreads()
    vs.report(args, scene, step, frame_ms, gl, TAG, fields)
    return 0


if __name__ == "__main__":
    vs.run_main(main, TAG)

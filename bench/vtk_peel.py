#!/usr/bin/python3
"""The VTK peer of volfuse's A-buffer (`volfuse bench SCENE` on a scene with
meshes): renders a volfuse scene of one volume and translucent meshes with VTK
9.1's dual depth peeling with volume peeling, and times it frame by frame.

The volume is read, placed and classified as bench/vtk_raycast.py does
(bench/vtk_scene.py), through a vtkGPUVolumeRayCastMapper. Each mesh is a
vtkActor holding the same triangles as volfuse's (an OFF file, or volfuse's
icosphere rebuilt vertex for vertex), with the scene's placement T * R * S,
colour and opacity, flat shading, both faces drawn, two-sided, shaded by
volfuse's formula (Blinn-Phong, light at the eye, clamped) spliced into VTK's
fragment shader; --lighting vtk keeps VTK's own directional headlight instead
(vtk_scene.mesh_actor says why the two differ).

Translucency: renderer.SetUseDepthPeeling(1), SetUseDepthPeelingForVolumes(1),
SetOcclusionRatio(0) (peel until a pass changes no pixel, or the cap is hit),
SetMaximumNumberOfPeels(--peels), a render window with alpha bit planes and no
multisampling. With a GL 3.2+ context VTK picks vtkDualDepthPeelingPass (two
layers per pass, front and back, the volume ray-marched between them); the
script checks IsDualDepthPeelingSupported() and
GetLastRenderingUsedDepthPeeling() after the first frame and stops if either
is false, so a timing is never of some other path.

--sweep N1,N2,... renders the scene camera once per peel cap instead of the
orbit, saves PREFIX-N.png and the time of each (the convergence study of
bench/README.md); bench/run-abuffer compares them with volfuse's reference.

Run it with Debian's /usr/bin/python3 (python3-vtk9, python3-numpy) under an X
server, e.g.
  xvfb-run -a -s "-screen 0 1024x768x24" /usr/bin/python3 bench/vtk_peel.py \\
      bench/scenes/colin27-bunny.json --peels 64 --frames 3 --warmup 1 \\
      --json out/bench/abuffer/vtk-bunny.json --save-first out/bench/abuffer/vtk-bunny.png
"""

import json
import os
import time

import vtk

import vtk_scene as vs

TAG = "vtk_peel"


def add_options(parser):
    parser.add_argument("--peels", type=int, default=200,
                        help="SetMaximumNumberOfPeels: the cap on dual peeling passes (default 200)")
    parser.add_argument("--lighting", choices=["exact", "vtk"], default="exact",
                        help="mesh shading: volfuse's formula in VTK's shader (default), or VTK's headlight")
    parser.add_argument("--sweep", metavar="N,N,...",
                        help="instead of the orbit: one frame at the scene camera per peel cap")
    parser.add_argument("--sweep-prefix", metavar="PREFIX", default="out/bench/abuffer/vtk-peels",
                        help="--sweep writes PREFIX-N.png and PREFIX.json")


def build(args, scene):
    """The renderer and window of the scene: one volume, every mesh, depth peeling on."""
    vols = scene.get("volumes", [])
    if len(vols) != 1:
        vs.fail(args.scene, "volumes", f"expected exactly one volume for the peeling peer, got {len(vols)}")
    meshes = scene.get("meshes", [])
    if not meshes:
        vs.fail(args.scene, "meshes", "expected at least one mesh (without meshes: bench/vtk_raycast.py)")
    step = vs.render_settings(scene, TAG)
    volume, window, box = vs.single_volume(args.scene, vols[0], "volumes[0]", step)

    renderer, ren_win = vs.make_window(scene, volume)
    boxes = [box]
    triangles = 0
    for n, mesh in enumerate(meshes):
        actor, count = vs.mesh_actor(args.scene, mesh, f"meshes[{n}]", args.lighting)
        renderer.AddActor(actor)
        b = actor.GetBounds()
        boxes.append(([b[0], b[2], b[4]], [b[1], b[3], b[5]]))
        triangles += count
    vs.headlight(renderer)

    renderer.SetUseDepthPeeling(1)
    renderer.SetUseDepthPeelingForVolumes(1)
    renderer.SetMaximumNumberOfPeels(args.peels)
    renderer.SetOcclusionRatio(0.0)
    ren_win.SetAlphaBitPlanes(1)
    ren_win.SetMultiSamples(0)
    fields = {"window": list(window), "lighting": args.lighting, "meshes": len(meshes), "triangles": triangles}
    return renderer, ren_win, vs.union_box(boxes), step, fields


def check_peeling(args, renderer):
    """Raises unless the last frame went through VTK's dual depth peeling."""
    dual = bool(renderer.IsDualDepthPeelingSupported())
    used = bool(renderer.GetLastRenderingUsedDepthPeeling())
    print(f"{TAG}: dual depth peeling supported: {dual}, last frame used depth peeling: {used}, "
          f"max peels {renderer.GetMaximumNumberOfPeels()}, occlusion ratio {renderer.GetOcclusionRatio()}")
    if not (dual and used):
        raise vs.SceneError(f"{args.scene}: VTK did not render with dual depth peeling "
                            f"(supported {dual}, used {used}); the timing would be of another path")
    return {"dual_depth_peeling": dual, "used_depth_peeling": used}


def sweep(args, scene, renderer, ren_win, box, step):
    """One frame at the scene camera per peel cap; writes PREFIX-N.png and PREFIX.json."""
    caps = [int(x) for x in args.sweep.split(",") if x.strip()]
    if not caps or min(caps) < 1:
        vs.fail(args.scene, "--sweep", f"expected positive integers, got {args.sweep!r}")
    vs.setup_camera(args.scene, scene, renderer.GetActiveCamera(), box)
    renderer.ResetCameraClippingRange()
    renderer.SetMaximumNumberOfPeels(caps[0])
    ren_win.Render()  # untimed: shader builds and uploads
    gl = vs.gl_info(ren_win)
    print(f"{TAG}: VTK {vtk.vtkVersion.GetVTKVersion()}, GL renderer: {gl.get('renderer', '?')}")
    checked = check_peeling(args, renderer)
    rows = []
    for cap in caps:
        renderer.SetMaximumNumberOfPeels(cap)
        t0 = time.perf_counter()
        ren_win.Render()
        ren_win.WaitForCompletion()
        ms = (time.perf_counter() - t0) * 1000.0
        png = f"{args.sweep_prefix}-{cap}.png"
        vs.save_png(ren_win, png)
        print(f"{TAG}: peels {cap}: {ms:.1f} ms -> {png}")
        rows.append({"peels": cap, "wall_ms": ms, "png": png})
    os.makedirs(os.path.dirname(os.path.abspath(args.sweep_prefix)), exist_ok=True)
    with open(args.sweep_prefix + ".json", "w") as f:
        json.dump({"scene": args.scene, "step": step, "gl_renderer": gl.get("renderer"), **checked,
                   "timing": "one frame each, wall clock of Render() + glFinish", "sweep": rows}, f, indent=2)
        f.write("\n")


def main(argv):
    args = vs.parse_args(argv, "Time VTK's dual depth peeling (volume + translucent meshes) on a volfuse scene.",
                         add_options)
    if args.peels < 1:
        vs.fail(args.scene, "--peels", f"expected >= 1, got {args.peels}")
    scene = vs.load_scene(args.scene)
    renderer, ren_win, box, step, fields = build(args, scene)
    if args.sweep:
        sweep(args, scene, renderer, ren_win, box, step)
        return 0
    frame_ms, gl = vs.time_orbit(args, scene, renderer, ren_win, box, TAG)
    fields.update(check_peeling(args, renderer))
    vs.report(args, scene, step, frame_ms, gl, TAG, {
        "renderer": "vtkDualDepthPeelingPass + vtkGPUVolumeRayCastMapper (volume peeling)",
        "max_peels": args.peels,
        "occlusion_ratio": 0.0,
        **fields,
    })
    return 0


if __name__ == "__main__":
    vs.run_main(main, TAG)

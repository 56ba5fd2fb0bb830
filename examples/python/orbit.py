"""An orbit around a scene with one persistent volfuse.Renderer: the camera turned about
its target in N steps, each frame timed, the frames written to an animated GIF (Pillow)
and, when ffmpeg is on the PATH, to an MP4.

The renderer uploads the volumes once; each frame only moves the camera, which is what an
interactive view or a notebook widget would do.

Run from the repository root after building:

    PYTHONPATH=build/python /usr/bin/python3 examples/python/orbit.py
    PYTHONPATH=build/python /usr/bin/python3 examples/python/orbit.py \\
        --scene scenes/two-heads.json --steps 72 --size 384 --output orbit.gif --mp4 orbit.mp4

In a notebook (from the repository root):

    import sys; sys.path += ["build/python", "examples/python"]
    import volfuse, orbit
    frames, ms = orbit.orbit(volfuse.Scene.demo(), steps=36, size=(256, 256))
    orbit.save_gif(frames, "orbit.gif")
    from IPython.display import Image; Image(filename="orbit.gif")
"""
import argparse
import shutil
import subprocess
import time

from PIL import Image

import volfuse


def orbit(scene, steps=36, size=None, degrees=360.0, renderer=""):
    """Frames (H x W x 4 uint8 arrays) of `scene` seen from its camera turned by
    degrees * k / steps about the target, k = 0 .. steps - 1, and each frame's ms."""
    r = volfuse.Renderer(scene, renderer=renderer, size=size)
    frames, ms = [], []
    for k in range(steps):
        camera = scene.camera.orbit(degrees * k / steps)
        start = time.perf_counter()
        frames.append(r.render(camera, dtype="uint8"))
        ms.append((time.perf_counter() - start) * 1000.0)
    return frames, ms


def save_gif(frames, path, fps=24):
    """An animated GIF that loops, one palette per frame."""
    images = [Image.fromarray(f).convert("RGB") for f in frames]
    images[0].save(path, save_all=True, append_images=images[1:], loop=0,
                   duration=round(1000 / fps))


def save_mp4(frames, path, fps=24):
    """An H.264 MP4 through ffmpeg; False (and nothing written) when ffmpeg is missing."""
    ffmpeg = shutil.which("ffmpeg")
    if ffmpeg is None:
        return False
    h, w = frames[0].shape[:2]
    command = [ffmpeg, "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgba",
               "-s", "%dx%d" % (w, h), "-r", str(fps), "-i", "-",
               "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",  # yuv420p needs even sizes
               "-pix_fmt", "yuv420p", path]
    subprocess.run(command, input=b"".join(f.tobytes() for f in frames), check=True)
    return True


def load(scene, size):
    """The built-in demo for "demo", else a scene file framed for `size`."""
    if scene == "demo":
        return volfuse.Scene.demo()
    return volfuse.Scene.load(scene, size=size)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scene", default="demo", help="a scene file, or demo")
    parser.add_argument("--steps", type=int, default=36, help="frames in the orbit")
    parser.add_argument("--size", type=int, default=256, help="frame width and height")
    parser.add_argument("--degrees", type=float, default=360.0, help="the turn in all")
    parser.add_argument("--renderer", default="", help="default: the scene's")
    parser.add_argument("--fps", type=int, default=24)
    parser.add_argument("--output", default="orbit.gif", help="the animated GIF")
    parser.add_argument("--mp4", help="also an MP4 here when ffmpeg is on the PATH")
    args = parser.parse_args()

    size = (args.size, args.size)
    frames, ms = orbit(load(args.scene, size), args.steps, size, args.degrees, args.renderer)
    for k, t in enumerate(ms):
        print("frame %3d: %8.1f ms" % (k, t))
    ordered = sorted(ms)
    print("%d frames, median %.1f ms (the first %.1f ms)"
          % (len(ms), ordered[len(ms) // 2], ms[0]))
    save_gif(frames, args.output, args.fps)
    print("wrote", args.output)
    if args.mp4:
        if save_mp4(frames, args.mp4, args.fps):
            print("wrote", args.mp4)
        else:
            print("ffmpeg is not on the PATH: no", args.mp4)


if __name__ == "__main__":
    main()

"""Colin27 read with nibabel, rendered by volfuse with a transfer function preset, shown in a
matplotlib figure: the rendered head beside the preset (its colour and opacity) drawn over
the histogram of the voxel values.

It shows volfuse.Volume over a nibabel array and its affine (Fortran-ordered data is not
copied), a scene given as a dict, and volfuse.preset_points to plot a preset.

Run from the repository root after building (scripts/fetch-data fetches Colin27):

    PYTHONPATH=build/python /usr/bin/python3 examples/python/colin27_nibabel.py
    PYTHONPATH=build/python /usr/bin/python3 examples/python/colin27_nibabel.py \\
        --input data/mricron/ch2.nii.gz --preset mri-brain --size 256 \\
        --output colin27-figure.png --image colin27.png

Without --output the figure opens in a window, or is saved to colin27-figure.png when
there is no display. --image also saves the rendered frame alone (size x size pixels).
"""
import argparse
import os

import matplotlib
import nibabel as nib
import numpy as np

import volfuse

# The oblique view of bench/scenes/colin27.json.
CAMERA = {"eye": [-385, 370, 135], "target": [0, -15, 0], "up": [0, 0, 1], "fov": 30}


def render_head(path, preset, size, window=None):
    """Colin27's voxels and its rendering (size x size x 4, uint8) with `preset` over
    `window` (default: the data range)."""
    img = nib.load(path)
    data = np.asanyarray(img.dataobj)
    if window is None:
        window = [float(data.min()), float(data.max())]
    scene = volfuse.Scene({
        "image": {"size": [size, size], "background": [0, 0, 0, 1]},
        "camera": CAMERA,
        "volumes": [{"file": volfuse.Volume(data, img.affine), "window": list(window),
                     "transfer_function": {"preset": preset}}],
        "render": {"renderer": "raycast", "step": 0.5},
    })
    return data, window, volfuse.render(scene, dtype="uint8")


def plot_transfer_function(ax, data, window, preset):
    """The preset's opacity as bars coloured by its colour, over the voxels' histogram."""
    lo, hi = window
    ax.hist(data.ravel(), bins=128, range=(lo, hi), color="0.6", log=True)
    ax.set_xlabel("voxel value")
    ax.set_ylabel("voxels (log)")
    points = volfuse.preset_points(preset)
    s = np.linspace(0, 1, 128)
    rgba = np.stack([np.interp(s, points[:, 0], points[:, c]) for c in range(1, 5)], 1)
    tf = ax.twinx()
    tf.bar(lo + s * (hi - lo), rgba[:, 3], width=(hi - lo) / 128, color=rgba[:, :3])
    tf.plot(lo + s * (hi - lo), rgba[:, 3], color="black", linewidth=0.8)
    tf.set_ylabel("opacity per mm")
    tf.set_ylim(0, max(0.05, rgba[:, 3].max() * 1.1))
    ax.set_title("%s over the histogram" % preset)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--input", default="data/mricron/ch2.nii.gz", help="a NIfTI head")
    parser.add_argument("--preset", default="mri-brain", choices=volfuse.presets())
    parser.add_argument("--window", type=float, nargs=2, metavar=("LO", "HI"),
                        help="the values the preset spans (default: the data range)")
    parser.add_argument("--size", type=int, default=512, help="rendered image, pixels")
    parser.add_argument("--output", help="save the figure here instead of showing it")
    parser.add_argument("--image", help="also save the rendered frame alone here")
    parser.add_argument("--dpi", type=int, default=100, help="figure: 10 x 4.5 inches")
    args = parser.parse_args()

    output = args.output
    if output is None and not os.environ.get("DISPLAY"):
        output = "colin27-figure.png"
    if output is not None:
        matplotlib.use("Agg")  # no window: render off screen
    import matplotlib.pyplot as plt

    data, window, image = render_head(args.input, args.preset, args.size, args.window)
    if args.image:
        plt.imsave(args.image, image)
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.5), dpi=args.dpi,
                                      gridspec_kw={"width_ratios": [1, 1.3]})
    left.imshow(image)
    left.set_axis_off()
    left.set_title("Colin27, %d x %d" % (args.size, args.size))
    plot_transfer_function(right, data, window, args.preset)
    fig.tight_layout()
    if output is None:
        plt.show()
    else:
        fig.savefig(output, dpi=args.dpi)
        print("wrote", output)


if __name__ == "__main__":
    main()

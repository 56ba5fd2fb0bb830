"""A simulation field from numpy fused with a translucent mesh built in numpy, saved as PNG.

The field is a few Gaussian blobs on a 3D grid placed in the world by a rotated,
anisotropic affine (as a simulation's grid spacing and orientation would give); the mesh
is a torus from vertex and triangle arrays, tilted so that it passes through the blobs.
The A-buffer renderer ("abuffer") draws translucent meshes of any shape inside volumes;
"cell-raycast" would refuse the torus, which is not convex (docs/scene-format.md).

It shows volfuse.Volume over a float32 array with an affine, volfuse.Mesh from arrays and
one scene dict holding both.

Run from the repository root after building:

    PYTHONPATH=build/python /usr/bin/python3 examples/python/field_and_mesh.py
    PYTHONPATH=build/python /usr/bin/python3 examples/python/field_and_mesh.py \\
        --output field_and_mesh.png --size 512 --grid 96
"""
import argparse

import numpy as np
from PIL import Image

import volfuse

# Blob centres (in [-1, 1]^3 of the grid), widths and amplitudes.
BLOBS = [((-0.4, -0.3, 0.0), 0.25, 1.0), ((0.45, 0.2, -0.2), 0.2, 0.8),
         ((0.0, 0.5, 0.45), 0.15, 0.6), ((0.1, -0.45, -0.5), 0.3, 0.5)]


def gaussian_blobs(n):
    """The field on an n x n x n grid, indexed [i, j, k], float32 in [0, 1]."""
    axis = np.linspace(-1, 1, n, dtype=np.float32)
    x, y, z = np.meshgrid(axis, axis, axis, indexing="ij")
    field = np.zeros((n, n, n), np.float32)
    for (cx, cy, cz), width, amplitude in BLOBS:
        r2 = (x - cx) ** 2 + (y - cy) ** 2 + (z - cz) ** 2
        field += amplitude * np.exp(-r2 / (2 * width ** 2))
    return field / field.max()


def rotation(axis, degrees):
    """The 3 x 3 rotation about `axis` (Rodrigues)."""
    a = np.asarray(axis, float) / np.linalg.norm(axis)
    t = np.radians(degrees)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(t) * k + (1 - np.cos(t)) * k @ k


def grid_affine(n, extent=(120.0, 90.0, 60.0)):
    """World (mm) from index for an n^3 grid spanning `extent`, turned 30 degrees about
    a tilted axis and centred on the origin."""
    affine = np.eye(4)
    affine[:3, :3] = rotation((0.3, 0.2, 1.0), 30) @ np.diag(np.array(extent) / (n - 1))
    affine[:3, 3] = -affine[:3, :3] @ np.full(3, (n - 1) / 2)
    return affine


def torus(major, minor, segments=96, rings=32):
    """A closed torus about the z axis: (vertices, triangles) with outward winding."""
    u = np.linspace(0, 2 * np.pi, segments, endpoint=False)
    v = np.linspace(0, 2 * np.pi, rings, endpoint=False)
    u, v = np.meshgrid(u, v, indexing="ij")
    ring = major + minor * np.cos(v)
    vertices = np.stack([ring * np.cos(u), ring * np.sin(u), minor * np.sin(v)], -1)
    i, j = np.meshgrid(np.arange(segments), np.arange(rings), indexing="ij")
    a = i * rings + j
    b = (i + 1) % segments * rings + j
    c = (i + 1) % segments * rings + (j + 1) % rings
    d = i * rings + (j + 1) % rings
    triangles = np.concatenate([np.stack([a, b, c], -1).reshape(-1, 3),
                                np.stack([a, c, d], -1).reshape(-1, 3)])
    return vertices.reshape(-1, 3), triangles


def scene(size, grid, renderer):
    field = volfuse.Volume(gaussian_blobs(grid), grid_affine(grid))
    vertices, triangles = torus(major=38.0, minor=7.0)
    vertices = vertices @ rotation((1.0, 0.0, 0.0), 55).T  # tilted through the blobs
    return volfuse.Scene({
        "image": {"size": [size, size], "background": [0.05, 0.05, 0.08, 1]},
        "camera": {"eye": [160, -220, 140], "target": [0, 0, 0], "up": [0, 0, 1],
                   "fov": 32},
        "volumes": [{"file": field, "window": [0.05, 1.0],
                     "transfer_function": {"preset": "viridis", "opacity_unit": 4.0}}],
        "meshes": [{"file": volfuse.Mesh(vertices, triangles), "color": [1.0, 0.45, 0.2],
                    "opacity": 0.35}],
        "render": {"renderer": renderer, "step": 0.5},
    })


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--output", default="field_and_mesh.png", help="the PNG to write")
    parser.add_argument("--size", type=int, default=512, help="image width and height")
    parser.add_argument("--grid", type=int, default=96, help="field voxels per axis")
    parser.add_argument("--renderer", default="abuffer",
                        help="abuffer (any mesh) or reference (CPU, slow)")
    args = parser.parse_args()
    image, stats = volfuse.render(scene(args.size, args.grid, args.renderer), dtype="uint8",
                                  return_stats=True)
    Image.fromarray(image).save(args.output)
    print("wrote %s (%s, %.0f ms)" % (args.output, args.renderer, stats["wall_ms"]))


if __name__ == "__main__":
    main()

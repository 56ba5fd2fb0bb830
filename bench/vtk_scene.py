"""A volfuse scene (docs/scene-format.md) reproduced in VTK 9.1: the shared half
of the VTK peers bench/vtk_raycast.py (one volume, vtkGPUVolumeRayCastMapper),
bench/vtk_multivolume.py (N volumes, vtkMultiVolume) and bench/vtk_peel.py (a
volume and translucent meshes, dual depth peeling).

What it reproduces, volume by volume:
- placement: world_from_index = scene transform x the NIfTI sform if
  sform_code > 0, else the qform if qform_code > 0, else the pixdim scaling;
  voxel centres at integer indices; patient RAS. `downsample: N` replaces the
  volume by the box average of its N x N x N blocks (numpy), dims floor(n / N),
  the high-end remainder dropped, new index j at old index N j + (N - 1) / 2.
  Every volume's corner voxel centres are checked against the header's rule.
- classification: s = clamp((v - lo) / (hi - lo)) by the window, the transfer
  function's points at raw values v = lo + s (hi - lo), alpha as the opacity of
  a slab `opacity_unit` thick (ScalarOpacityUnitDistance), trilinear
  interpolation, optional shading.
- the ray caster: vtkGPUVolumeRayCastMapper (GL, every peer) or, for
  vtk_raycast.py's `--mapper fixed-point`, VTK's CPU ray caster
  vtkFixedPointVolumeRayCastMapper, both with the same step, one ray per pixel
  and the same vtkVolumeProperty (so the same classification and shading).
- meshes: volfuse's triangles (an OFF file, polygons as fans; a sphere shape
  as volfuse's icosphere, vertex for vertex), placed by T * R * S, colour and
  opacity, flat two-sided Blinn-Phong with the light at the eye (volfuse's
  formula spliced into VTK's shader: VTK's own lighting differs, mesh_actor).
- the camera, the render window, the orbit frames and their timing: frame i of
  N is the scene camera orbited by i * 360 / N degrees about its up axis
  through the target (Azimuth), as `volfuse bench` does; a frame's time is the
  wall-clock time of renWin.Render() + renWin.WaitForCompletion() (glFinish).

Anything the peers cannot reproduce raises SceneError naming the file and key.
Matrices are row-major nested lists (column vectors), lengths in world units.
"""

import argparse
import json
import math
import os
import statistics
import sys
import time

import vtk


class SceneError(Exception):
    """A scene this peer cannot reproduce; the message names the file and key."""


def fail(scene_path, key, expected):
    raise SceneError(f"{scene_path}: {key}: {expected}")


# ----------------------------------------------------------------------------
# Small 4x4 helpers on row-major nested lists (world units, column vectors).


def mat_mul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def mat_apply(m, p):
    return [sum(m[i][k] * (p[k] if k < 3 else 1.0) for k in range(4)) for i in range(3)]


def identity():
    return [[1.0 if i == j else 0.0 for j in range(4)] for i in range(4)]


def from_vtk_matrix(m):
    return [[m.GetElement(i, j) for j in range(4)] for i in range(4)]


def to_vtk_matrix(rows):
    m = vtk.vtkMatrix4x4()
    for i in range(4):
        for j in range(4):
            m.SetElement(i, j, rows[i][j])
    return m


def scene_transform(scene_path, key, t):
    """The scene's placement of a volume, M = T * R * S, or 16 numbers column-major."""
    if t is None:
        return identity()
    if isinstance(t, list):
        if len(t) != 16:
            fail(scene_path, key, f"expected 16 numbers (column-major 4x4), got {len(t)}")
        return [[float(t[j * 4 + i]) for j in range(4)] for i in range(4)]
    tr = t.get("translate", [0, 0, 0])
    sc = t.get("scale", [1, 1, 1])
    rot = t.get("rotate", {"axis": [0, 0, 1], "angle": 0})
    T = identity()
    for i in range(3):
        T[i][3] = float(tr[i])
    S = identity()
    for i in range(3):
        S[i][i] = float(sc[i])
    ax = rot["axis"]
    n = math.sqrt(sum(a * a for a in ax))
    x, y, z = (a / n for a in ax)
    c, s = math.cos(math.radians(rot["angle"])), math.sin(math.radians(rot["angle"]))
    R = [
        [c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s, 0.0],
        [y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s, 0.0],
        [z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c), 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]
    return mat_mul(T, mat_mul(R, S))


# ----------------------------------------------------------------------------
# The volume: NIfTI reading, downsampling and world placement.


def header_world_from_index(header):
    """volfuse's world_from_index from the NIfTI header alone (nibabel's rule).

    Used only to check the reader's matrices: the two must agree on every
    corner voxel centre.
    """
    if header.GetSFormCode() > 0:
        rows = [header.GetSRowX(), header.GetSRowY(), header.GetSRowZ()]
        return [list(r) for r in rows] + [[0.0, 0.0, 0.0, 1.0]]
    pix = [header.GetPixDim(i) for i in range(1, 4)]
    if header.GetQFormCode() > 0:
        b, c, d = header.GetQuaternB(), header.GetQuaternC(), header.GetQuaternD()
        a = math.sqrt(max(0.0, 1.0 - (b * b + c * c + d * d)))
        qfac = -1.0 if header.GetPixDim(0) < 0 else 1.0
        R = [
            [a * a + b * b - c * c - d * d, 2 * (b * c - a * d), 2 * (b * d + a * c)],
            [2 * (b * c + a * d), a * a + c * c - b * b - d * d, 2 * (c * d - a * b)],
            [2 * (b * d - a * c), 2 * (c * d + a * b), a * a + d * d - c * c - b * b],
        ]
        scale = [abs(pix[0]), abs(pix[1]), abs(pix[2]) * qfac]
        off = [header.GetQOffsetX(), header.GetQOffsetY(), header.GetQOffsetZ()]
        rows = [[R[i][j] * scale[j] for j in range(3)] + [off[i]] for i in range(3)]
        return rows + [[0.0, 0.0, 0.0, 1.0]]
    m = identity()
    for i in range(3):
        m[i][i] = abs(pix[i])
    return m


def reader_world_from_data(header, reader):
    """The matrix from VTK data coordinates (origin + spacing * index) to world.

    vtkNIFTIImageReader's SFormMatrix/QFormMatrix have the spacing divided out
    and already account for any slice flip the reader made (qfac < 0), so they
    map data coordinates, not indices. No orientation at all: identity (the
    volume sits at the origin with its spacing, as in volfuse).
    """
    if header.GetSFormCode() > 0 and reader.GetSFormMatrix() is not None:
        return from_vtk_matrix(reader.GetSFormMatrix())
    if header.GetQFormCode() > 0 and reader.GetQFormMatrix() is not None:
        return from_vtk_matrix(reader.GetQFormMatrix())
    return identity()


def data_point(image, index):
    """VTK data coordinates of a (possibly fractional) index: origin + spacing * index."""
    origin, spacing = image.GetOrigin(), image.GetSpacing()
    return [origin[a] + spacing[a] * index[a] for a in range(3)]


def check_placement(scene_path, image, data_to_world, index_to_world):
    """Raises unless VTK's voxel centres land where volfuse's do (corners as a set)."""
    dims = image.GetDimensions()
    corners = [(i, j, k) for i in (0, dims[0] - 1) for j in (0, dims[1] - 1) for k in (0, dims[2] - 1)]
    vtk_pts = [mat_apply(data_to_world, data_point(image, c)) for c in corners]
    ref_pts = [mat_apply(index_to_world, list(c)) for c in corners]
    for p in ref_pts:
        if min(math.dist(p, q) for q in vtk_pts) > 1e-3:
            raise SceneError(
                f"{scene_path}: VTK's placement of the volume differs from volfuse's "
                f"(corner {p} has no match); bench/vtk_scene.py needs fixing for this file"
            )


def reversed_axes(image, data_to_world, index_to_world):
    """Per axis, whether VTK's index order runs against the file's (a reader slice flip).

    Decided by which end of the axis VTK's voxel 0 lands on in volfuse's index
    space; needed so that downsampling drops the file's high-end remainder.
    """
    dims = image.GetDimensions()
    p0 = mat_apply(data_to_world, data_point(image, (0, 0, 0)))
    flips = []
    for a in range(3):
        low = [0, 0, 0]
        high = [0, 0, 0]
        high[a] = dims[a] - 1
        d_low = math.dist(p0, mat_apply(index_to_world, low))
        d_high = math.dist(p0, mat_apply(index_to_world, high))
        flips.append(dims[a] > 1 and d_high < d_low)
    return flips


def box_average(scene_path, key, image, factor, flips):
    """A new vtkImageData: the mean of each factor^3 block, in the same data coordinates.

    The blocks start at the file's index 0 (VTK's last index on a reversed
    axis), so the file's high-end remainder is dropped. VTK data coordinates
    stay those of the input: new index j sits at input index
    offset + factor j + (factor - 1) / 2, hence the new origin and spacing, and
    the same data-to-world matrix places both. Values are float32.
    """
    import numpy as np  # only the multi-volume peer needs numpy (python3-numpy)
    from vtkmodules.util import numpy_support

    nx, ny, nz = image.GetDimensions()
    if min(nx, ny, nz) < factor:
        fail(scene_path, key, f"downsample {factor} is larger than the volume's dims {[nx, ny, nz]}")
    scalars = image.GetPointData().GetScalars()
    flat = numpy_support.vtk_to_numpy(scalars).astype(np.float64)
    arr = flat.reshape(nz, ny, nx)  # VTK point order: x fastest
    dims = [nx, ny, nz]
    new_dims = [n // factor for n in dims]
    offset = [(n % factor) if flip else 0 for n, flip in zip(dims, flips)]
    sub = arr[
        offset[2] : offset[2] + new_dims[2] * factor,
        offset[1] : offset[1] + new_dims[1] * factor,
        offset[0] : offset[0] + new_dims[0] * factor,
    ]
    blocks = sub.reshape(new_dims[2], factor, new_dims[1], factor, new_dims[0], factor)
    mean = blocks.mean(axis=(1, 3, 5)).astype(np.float32)

    out = vtk.vtkImageData()
    out.SetDimensions(*new_dims)
    spacing, origin = image.GetSpacing(), image.GetOrigin()
    out.SetSpacing(*(spacing[a] * factor for a in range(3)))
    out.SetOrigin(*(origin[a] + spacing[a] * (offset[a] + (factor - 1) / 2.0) for a in range(3)))
    out.SetDirectionMatrix(image.GetDirectionMatrix())
    array = numpy_support.numpy_to_vtk(mean.ravel(), deep=True)
    array.SetName(scalars.GetName() or "scalars")
    out.GetPointData().SetScalars(array)
    return out


def downsampled_index(index_to_world, factor):
    """world_from_index after `downsample: factor`: M * translate((N - 1) / 2) * scale(N)."""
    m = identity()
    for a in range(3):
        m[a][a] = float(factor)
        m[a][3] = (factor - 1) / 2.0
    return mat_mul(index_to_world, m)


def load_volume(scene_path, vol, key):
    """Reads the NIfTI file; returns (vtkImageData, world_from_data rows, slope, intercept).

    With `downsample: N` (N > 1) the image is the box-averaged one (float32).
    """
    file = vol.get("file")
    if file is None or file == "procedural":
        fail(scene_path, key + ".file", "expected a NIfTI file (.nii or .nii.gz)")
    path = os.path.join(os.path.dirname(os.path.abspath(scene_path)), file)
    if not (path.endswith(".nii") or path.endswith(".nii.gz")):
        fail(scene_path, key + ".file", f"expected a NIfTI file (.nii or .nii.gz), got {file}")
    if not os.path.exists(path):
        fail(scene_path, key + ".file", f"no such file {path} (run scripts/fetch-data)")
    factor = vol.get("downsample", 1)
    if not isinstance(factor, int) or isinstance(factor, bool) or factor < 1:
        fail(scene_path, key + ".downsample", f"expected an integer >= 1, got {factor!r}")
    reader = vtk.vtkNIFTIImageReader()
    reader.SetFileName(path)
    reader.Update()
    header = reader.GetNIFTIHeader()
    image = reader.GetOutput()
    if image.GetNumberOfScalarComponents() != 1:
        fail(scene_path, key + ".file", "expected a scalar (one-component) volume")
    placement = scene_transform(scene_path, key + ".transform", vol.get("transform"))
    data_to_world = mat_mul(placement, reader_world_from_data(header, reader))
    index_to_world = mat_mul(placement, header_world_from_index(header))
    check_placement(scene_path, image, data_to_world, index_to_world)
    if factor > 1:
        flips = reversed_axes(image, data_to_world, index_to_world)
        image = box_average(scene_path, key + ".downsample", image, factor, flips)
        check_placement(scene_path, image, data_to_world, downsampled_index(index_to_world, factor))
    return image, data_to_world, reader.GetRescaleSlope(), reader.GetRescaleIntercept()


# ----------------------------------------------------------------------------
# Classification: window and transfer function in VTK's terms.


def volume_property(scene_path, vol, key, image, slope, intercept):
    """vtkVolumeProperty with the scene's TF at raw values v = lo + s (hi - lo)."""
    tf = vol.get("transfer_function", {})
    if "points" not in tf:
        fail(scene_path, key + ".transfer_function", 'expected "points" (presets are not reproduced in VTK)')
    # The window is in the file's (rescaled) value units; VTK samples raw stored values.
    if slope == 0.0:
        slope, intercept = 1.0, 0.0
    if slope < 0.0:
        fail(scene_path, key + ".file", "a negative scl_slope is not supported")
    if "window" in vol:
        lo, hi = (float(x) for x in vol["window"])
    else:
        r = image.GetScalarRange()
        lo, hi = r[0] * slope + intercept, r[1] * slope + intercept
    if not hi > lo:
        fail(scene_path, key + ".window", f"expected lo < hi, got [{lo}, {hi}]")
    lo_raw, hi_raw = (lo - intercept) / slope, (hi - intercept) / slope

    color = vtk.vtkColorTransferFunction()
    color.SetColorSpaceToRGB()
    color.ClampingOn()  # outside the window the end values hold, as s is clamped
    opacity = vtk.vtkPiecewiseFunction()
    opacity.ClampingOn()
    points = sorted(tf["points"], key=lambda p: p[0])
    for n, p in enumerate(points):
        if len(p) != 5:
            fail(scene_path, f"{key}.transfer_function.points[{n}]", f"expected 5 numbers [s, r, g, b, a], got {len(p)}")
        v = lo_raw + float(p[0]) * (hi_raw - lo_raw)
        color.AddRGBPoint(v, p[1], p[2], p[3])
        opacity.AddPoint(v, p[4])
    # volfuse holds the end values outside the first/last point; pin them at the window ends.
    if points[0][0] > 0.0:
        color.AddRGBPoint(lo_raw, *points[0][1:4])
        opacity.AddPoint(lo_raw, points[0][4])
    if points[-1][0] < 1.0:
        color.AddRGBPoint(hi_raw, *points[-1][1:4])
        opacity.AddPoint(hi_raw, points[-1][4])

    prop = vtk.vtkVolumeProperty()
    prop.SetColor(color)
    prop.SetScalarOpacity(opacity)
    prop.SetScalarOpacityUnitDistance(float(tf.get("opacity_unit", 1.0)))
    prop.SetInterpolationTypeToLinear()
    prop.IndependentComponentsOn()
    # Shading lives in the property, so every mapper built on it honours it alike:
    # the GPU mapper's shader and the fixed-point mapper's encoded normals and
    # shading tables are both switched on by ShadeOn() and read these four
    # coefficients (volfuse's defaults where the scene gives none). vtk_raycast.py
    # lights both with the same headlight (volume_headlight: two-sided, with the
    # white ambient colour the fixed-point mapper needs).
    shading = vol.get("shading", {})
    if shading.get("enabled", False):
        prop.ShadeOn()
        prop.SetAmbient(shading.get("ambient", 0.3))
        prop.SetDiffuse(shading.get("diffuse", 0.7))
        prop.SetSpecular(shading.get("specular", 0.3))
        prop.SetSpecularPower(shading.get("shininess", 32))
    else:
        prop.ShadeOff()
    return prop, (lo, hi)


# ----------------------------------------------------------------------------
# Meshes: the same triangles as volfuse, placed and shaded as volfuse does.


def read_off(scene_path, key, path):
    """An OFF file's vertices and faces; polygons become fans (v0, vi, vi+1).

    Returns (points as [x, y, z] lists, triangles as index triples). Line
    based: "OFF" (counts may follow on the same line), the counts, one vertex
    per line, one face per line ("n i1 .. in", anything after, such as a face
    colour, ignored); "#" starts a comment.
    """
    with open(path) as f:
        lines = [t for t in (line.split("#", 1)[0].split() for line in f) if t]
    if not lines or lines[0][0] != "OFF":
        fail(scene_path, key + ".file", f"{path}: expected an OFF file starting with 'OFF'")
    if len(lines[0]) > 1:
        lines = [lines[0][1:]] + lines[1:]
    else:
        lines = lines[1:]
    try:
        nv, nf = int(lines[0][0]), int(lines[0][1])
        points = [[float(x) for x in lines[1 + i][:3]] for i in range(nv)]
        triangles = []
        for line in lines[1 + nv : 1 + nv + nf]:
            n = int(line[0])
            face = [int(x) for x in line[1 : 1 + n]]
            if len(face) != n:
                raise ValueError
            triangles += [(face[0], face[i], face[i + 1]) for i in range(1, n - 1)]
    except (IndexError, ValueError):
        fail(scene_path, key + ".file", f"{path}: truncated or malformed OFF data")
    if len(lines) < 1 + nv + nf or any(len(p) != 3 for p in points):
        fail(scene_path, key + ".file", f"{path}: truncated OFF data (expected {nv} vertices, {nf} faces)")
    if any(not 0 <= i < nv for t in triangles for i in t):
        fail(scene_path, key + ".file", f"{path}: a face index is out of range")
    return points, triangles


def icosphere(radius, subdivisions):
    """volfuse's make_sphere (src/geometry/shapes.cpp), vertex for vertex and face for face.

    The unit icosahedron, each level splitting every triangle into four with
    midpoints pushed back onto the unit sphere (shared by edge), then scaled.
    """
    g = (1.0 + math.sqrt(5.0)) / 2.0
    raw = [(-1, g, 0), (1, g, 0), (-1, -g, 0), (1, -g, 0), (0, -1, g), (0, 1, g),
           (0, -1, -g), (0, 1, -g), (g, 0, -1), (g, 0, 1), (-g, 0, -1), (-g, 0, 1)]

    def normalize(p):
        n = math.sqrt(sum(c * c for c in p))
        return [c / n for c in p]

    points = [normalize(p) for p in raw]
    triangles = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11),
                 (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6), (7, 1, 8),
                 (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9),
                 (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(subdivisions):
        midpoints = {}

        def midpoint(a, b):
            key = (min(a, b), max(a, b))
            if key not in midpoints:
                midpoints[key] = len(points)
                points.append(normalize([points[a][i] + points[b][i] for i in range(3)]))
            return midpoints[key]

        finer = []
        for a, b, c in triangles:
            ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
            finer += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        triangles = finer
    return [[c * radius for c in p] for p in points], triangles


def polydata(points, triangles):
    """vtkPolyData of triangles, model space, double-precision points, no normals.

    Without normals VTK's flat shading takes each fragment's normal from the
    screen derivatives of its view-space position: the face's geometric normal.
    """
    import numpy as np
    from vtkmodules.util import numpy_support

    pts = vtk.vtkPoints()
    pts.SetData(numpy_support.numpy_to_vtk(np.asarray(points, dtype=np.float64), deep=True))
    tri = np.asarray(triangles, dtype=np.int64)
    cells = np.hstack([np.full((len(tri), 1), 3, dtype=np.int64), tri]).ravel()
    array = vtk.vtkCellArray()
    array.SetCells(len(tri), numpy_support.numpy_to_vtkIdTypeArray(cells, deep=True))
    poly = vtk.vtkPolyData()
    poly.SetPoints(pts)
    poly.SetPolys(array)
    return poly


def load_mesh(scene_path, mesh, key):
    """A scene mesh's model-space (points, triangles): an OFF `file` or a sphere `shape`."""
    if ("file" in mesh) == ("shape" in mesh):
        fail(scene_path, key, 'expected exactly one of "file" and "shape"')
    if "shape" in mesh:
        shape = mesh["shape"]
        if shape.get("kind") != "sphere":
            fail(scene_path, key + ".shape.kind", f'expected "sphere" (the only shape this peer builds), '
                 f'got {shape.get("kind")!r}')
        return icosphere(float(shape.get("radius", 1.0)), int(shape.get("subdivisions", 2)))
    path = os.path.join(os.path.dirname(os.path.abspath(scene_path)), mesh["file"])
    if not path.lower().endswith(".off"):
        fail(scene_path, key + ".file", f"expected an .off file (the only format this peer reads), got {mesh['file']}")
    if not os.path.exists(path):
        fail(scene_path, key + ".file", f"no such file {path} (run scripts/fetch-data)")
    return read_off(scene_path, key, path)


# volfuse's mesh shading as a replacement of VTK's lighting code (GLSL, VTK 9.1's
# polydata fragment shader): ambientColor, diffuseColor and specularColor are
# VTK's uniforms already multiplied by the property's ambient, diffuse and
# specular; normalVCVSOutput is the flat normal (screen derivatives) and
# vertexVC the fragment's view-space position, the eye at the origin.
EXACT_LIGHTING = """//VTK::Light::Impl
  {
    float nv = abs(dot(normalize(normalVCVSOutput), normalize(-vertexVC.xyz)));
    vec3 lit = ambientColor + diffuseColor * nv + specularColor * pow(nv, specularPower);
    gl_FragData[0] = vec4(clamp(lit, 0.0, 1.0), opacity);
  }
"""


def mesh_actor(scene_path, mesh, key, lighting="exact"):
    """A vtkActor for scene mesh `key`: placement T * R * S, colour, opacity, flat shading.

    volfuse's mesh shading (include/volfuse/shading.hpp with the face normal n):
    clamp(rgb (ambient + diffuse |n.v|) + specular |n.v|^shininess), v the unit
    vector from the fragment to the eye. VTK 9.1's own lighting cannot give
    that: its headlight is directional (v is the view axis at every pixel), a
    positional light at the eye switches to Phong (reflect(l, n).v, the
    highlight twice as narrow), and no path clamps before blending. lighting
    "exact" (default) appends the formula above to VTK's lighting code through
    the actor's vtkShaderProperty (same uniforms, same cost); "vtk" keeps VTK's
    directional headlight (headlight()). Shading off: the bare colour.
    Returns (actor, triangle count).
    """
    points, triangles = load_mesh(scene_path, mesh, key)
    mapper = vtk.vtkPolyDataMapper()
    mapper.SetInputData(polydata(points, triangles))
    mapper.ScalarVisibilityOff()
    actor = vtk.vtkActor()
    actor.SetMapper(mapper)
    actor.SetUserMatrix(to_vtk_matrix(scene_transform(scene_path, key + ".transform", mesh.get("transform"))))
    prop = actor.GetProperty()
    color = mesh.get("color", [1.0, 1.0, 1.0])
    if len(color) != 3:
        fail(scene_path, key + ".color", f"expected 3 numbers, got {len(color)}")
    prop.SetColor(*color)
    prop.SetOpacity(float(mesh.get("opacity", 1.0)))
    prop.SetInterpolationToFlat()
    prop.BackfaceCullingOff()
    prop.FrontfaceCullingOff()
    shading = mesh.get("shading", {})
    if shading.get("enabled", True):
        prop.LightingOn()
        prop.SetAmbient(shading.get("ambient", 0.3))
        prop.SetDiffuse(shading.get("diffuse", 0.7))
        prop.SetSpecular(shading.get("specular", 0.3))
        prop.SetSpecularPower(shading.get("shininess", 32))
        prop.SetSpecularColor(1.0, 1.0, 1.0)
        if lighting == "exact":
            actor.GetShaderProperty().AddFragmentShaderReplacement(
                "//VTK::Light::Impl", True, EXACT_LIGHTING, False)
    else:
        prop.LightingOff()  # VTK then writes ambient + diffuse colour
        prop.SetAmbient(1.0)
        prop.SetDiffuse(0.0)
        prop.SetSpecular(0.0)
    return actor, len(triangles)


def headlight(renderer):
    """Replaces VTK's automatic light by one white headlight (directional, along the view axis).

    Two-sided lighting on: VTK turns each flat normal toward the camera.
    """
    renderer.AutomaticLightCreationOff()
    renderer.RemoveAllLights()
    light = vtk.vtkLight()
    light.SetLightTypeToHeadlight()
    light.SetColor(1.0, 1.0, 1.0)
    light.SetIntensity(1.0)
    renderer.AddLight(light)
    renderer.TwoSidedLightingOn()
    return light


def volume_headlight(renderer):
    """The light of the one-volume peer (vtk_raycast.py), for either mapper: one white
    headlight, two-sided, with a white ambient colour.

    VTK's lights default to a black ambient colour (vtkLight AmbientColor 0, 0, 0).
    The GPU mapper ignores it (its ambient term is the property's ambient times the
    sample colour), but the fixed-point mapper's shading tables
    (vtkEncodedGradientShader) multiply the ambient coefficient by it, so with
    VTK's automatic light its ambient term is zero: measured on Colin27 with
    ambient 1, diffuse 0, specular 0, an all-black head, against the reference's
    and the GPU mapper's full-colour one. A white ambient colour gives both
    volfuse's rgb * ambient; the GPU mapper's image is unchanged by it.
    """
    light = headlight(renderer)
    light.SetAmbientColor(1.0, 1.0, 1.0)
    return light


# ----------------------------------------------------------------------------
# Mapper settings, camera and render window.


def configure_mapper(mapper, step):
    """The ray settings both peers share: composite, `step` world units, one ray per pixel."""
    mapper.SetBlendModeToComposite()
    mapper.AutoAdjustSampleDistancesOff()
    mapper.LockSampleDistanceToInputSpacingOff()
    mapper.SetSampleDistance(step)
    mapper.SetImageSampleDistance(1.0)  # one ray per pixel
    mapper.UseJitteringOff()


MAPPERS = {"gpu": "vtkGPUVolumeRayCastMapper", "fixed-point": "vtkFixedPointVolumeRayCastMapper"}


def configure_fixed_point_mapper(mapper, step):
    """vtkFixedPointVolumeRayCastMapper (VTK's CPU ray caster) set up as configure_mapper
    sets up the GPU mapper: composite, `step` world units along every ray, one ray per pixel.

    Its settings that would take fewer samples than asked are off:
    - AutoAdjustSampleDistances (on by default): with it, a render allotted less
      than a second marches at InteractiveSampleDistance (default 2.0, four times
      our step) and ImageSampleDistance grows (up to MaximumImageSampleDistance,
      default 10) until the frame fits the time, i.e. fewer rays. Off, and both
      distances are pinned anyway: InteractiveSampleDistance = SampleDistance =
      step, image sample distance 1 with minimum and maximum 1.
    - LockSampleDistanceToInputSpacing: would replace the step by one derived
      from the spacing (about half a voxel here). Off.
    Space leaping (4x4x4-voxel blocks fully transparent under the transfer
    function are skipped) stays (it has no switch); like volfuse's
    brick trimming it drops no sample with opacity. Like the GPU mapper it
    applies the step in data coordinates (spacing-scaled, before the user
    matrix) and corrects opacity to 1 - (1 - alpha)^(step / unit), and it ends a
    ray at an accumulated opacity of 1 - 255/32767 (about 0.992; volfuse: 0.99).
    Threads: vtkMultiThreader's default, one per core, or LP_NUM_THREADS when
    set, so it gets as many as llvmpipe gives the GL renderers.
    """
    mapper.SetBlendModeToComposite()
    mapper.AutoAdjustSampleDistancesOff()
    mapper.LockSampleDistanceToInputSpacingOff()
    mapper.SetSampleDistance(step)
    mapper.SetInteractiveSampleDistance(step)
    mapper.SetMinimumImageSampleDistance(1.0)
    mapper.SetMaximumImageSampleDistance(1.0)
    mapper.SetImageSampleDistance(1.0)  # one ray per pixel
    mapper.IntermixIntersectingGeometryOff()  # one volume, no geometry: no z-buffer read
    threads = os.environ.get("LP_NUM_THREADS")
    if threads and threads.isdigit() and int(threads) > 0:
        mapper.SetNumberOfThreads(int(threads))


def make_mapper(kind, step):
    """A volume mapper of `kind` (a key of MAPPERS) configured for the scene's step."""
    if kind == "gpu":
        mapper = vtk.vtkGPUVolumeRayCastMapper()
        configure_mapper(mapper, step)
    elif kind == "fixed-point":
        mapper = vtk.vtkFixedPointVolumeRayCastMapper()
        configure_fixed_point_mapper(mapper, step)
    else:
        raise ValueError(f"unknown mapper {kind!r} (expected one of {sorted(MAPPERS)})")
    return mapper


def render_settings(scene, tag):
    """The scene's step; notes that VTK's early termination cannot be switched off."""
    render = scene.get("render", {})
    if not render.get("early_termination", True):
        print(f"{tag}: note: VTK always terminates rays early; early_termination=false is ignored",
              file=sys.stderr)
    return float(render.get("step", 0.5))


def single_volume(scene_path, vol, key, step, mapper_kind="gpu"):
    """One scene volume through its own mapper (vtkGPUVolumeRayCastMapper, or with
    mapper_kind "fixed-point" vtkFixedPointVolumeRayCastMapper), placed as volfuse
    places it: (the vtkVolume, the value window, its world box)."""
    image, data_to_world, slope, intercept = load_volume(scene_path, vol, key)
    prop, window = volume_property(scene_path, vol, key, image, slope, intercept)
    mapper = make_mapper(mapper_kind, step)
    mapper.SetInputData(image)
    volume = vtk.vtkVolume()
    volume.SetMapper(mapper)
    volume.SetProperty(prop)
    volume.SetUserMatrix(to_vtk_matrix(data_to_world))
    return volume, window, world_box(image, data_to_world)


def world_box(image, data_to_world):
    """The world bounds of the box spanning index [-0.5, n - 0.5] (volfuse's box)."""
    dims = image.GetDimensions()
    lo = [math.inf] * 3
    hi = [-math.inf] * 3
    for i in (-0.5, dims[0] - 0.5):
        for j in (-0.5, dims[1] - 0.5):
            for k in (-0.5, dims[2] - 0.5):
                p = mat_apply(data_to_world, data_point(image, (i, j, k)))
                lo = [min(lo[a], p[a]) for a in range(3)]
                hi = [max(hi[a], p[a]) for a in range(3)]
    return lo, hi


def union_box(boxes):
    """The union of (lo, hi) world boxes, what volfuse's default camera frames."""
    lo = [min(b[0][a] for b in boxes) for a in range(3)]
    hi = [max(b[1][a] for b in boxes) for a in range(3)]
    return lo, hi


def setup_camera(scene_path, scene, camera, box):
    """Sets the VTK camera to the scene's (volfuse defaults where keys are absent).

    The defaults are docs/scene-format.md's: ResetCamera's framing, the sphere about the
    target through the box's farthest corner fitting the tighter field of view, the eye
    on -y of the target (src/scene/build_scene.cpp, make_camera).
    """
    cam = scene.get("camera", {})
    lo, hi = box
    centre = [(lo[a] + hi[a]) / 2 for a in range(3)]
    target = cam.get("target", centre)
    corners = [[(lo, hi)[(i >> a) & 1][a] for a in range(3)] for i in range(8)]
    radius = max(math.dist(c, target) for c in corners) or 0.5
    width, height = scene.get("image", {}).get("size", [512, 512])
    aspect = width / height
    half_y = math.radians(float(cam.get("fov", 30))) / 2
    half_x = math.atan(math.tan(half_y) * aspect)
    distance = radius / math.sin(min(half_x, half_y))
    eye = cam.get("eye", [target[0], target[1] - distance, target[2]])
    camera.SetFocalPoint(*target)
    camera.SetPosition(*eye)
    camera.SetViewUp(*cam.get("up", [0, 0, 1]))
    camera.OrthogonalizeViewUp()  # volfuse orbits about the orthogonalised up
    projection = cam.get("projection", "perspective")
    if projection == "perspective":
        camera.ParallelProjectionOff()
        camera.UseHorizontalViewAngleOff()  # fov is vertical in both
        camera.SetViewAngle(float(cam.get("fov", 30)))
    elif projection == "orthographic":
        camera.ParallelProjectionOn()
        camera.SetParallelScale(float(cam.get("height", 2 * radius / min(aspect, 1.0))) / 2)
    else:
        fail(scene_path, "camera.projection", f'expected "perspective" or "orthographic", got "{projection}"')


def make_window(scene, volume):
    """A renderer holding `volume` and a render window of the scene's size; returns both."""
    size = scene.get("image", {}).get("size", [512, 512])
    background = scene.get("image", {}).get("background", [0, 0, 0, 1])
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(*background[:3])
    renderer.AddVolume(volume)
    ren_win = vtk.vtkRenderWindow()
    ren_win.SetSize(int(size[0]), int(size[1]))
    ren_win.AddRenderer(renderer)
    ren_win.SetMultiSamples(0)
    return renderer, ren_win


def gl_info(ren_win):
    """The GL vendor, renderer and version strings from ReportCapabilities()."""
    info = {}
    for line in ren_win.ReportCapabilities().splitlines():
        for name in ("vendor", "renderer", "version"):
            tag = f"OpenGL {name} string:"
            if line.startswith(tag):
                info[name] = line[len(tag):].strip()
    return info


def save_png(ren_win, path):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    grab = vtk.vtkWindowToImageFilter()
    grab.SetInput(ren_win)
    grab.SetInputBufferTypeToRGB()  # the background is opaque, as in volfuse
    grab.ReadFrontBufferOff()
    grab.Update()
    writer = vtk.vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputConnection(grab.GetOutputPort())
    writer.Write()


# ----------------------------------------------------------------------------
# Command line, the timed orbit and the result.


def parse_args(argv, description, add_options=None):
    """The peers' common command line; add_options(parser) adds a peer's own options."""
    p = argparse.ArgumentParser(description=description)
    p.add_argument("scene", help="volfuse scene JSON")
    p.add_argument("--frames", type=int, default=20, help="timed frames (orbit 360 degrees over them)")
    p.add_argument("--warmup", type=int, default=3, help="untimed frames first, at the scene camera")
    p.add_argument("--json", help="write the result here")
    p.add_argument("--save-first", metavar="PNG", help="save frame 0 (the scene camera) as PNG")
    if add_options:
        add_options(p)
    args = p.parse_args(argv)
    if args.frames < 1 or args.warmup < 0:
        p.error("--frames must be >= 1 and --warmup >= 0")
    return args


def load_scene(path):
    with open(path) as f:
        return json.load(f)


def time_orbit(args, scene, renderer, ren_win, box, tag):
    """Renders the warm-up and the timed orbit; returns (frame times in ms, GL info).

    The first Render() (shader build, texture upload) and the warm-up frames
    are untimed; frame 0 is saved outside its timed interval.
    """
    camera = renderer.GetActiveCamera()
    setup_camera(args.scene, scene, camera, box)
    renderer.ResetCameraClippingRange()
    ren_win.Render()
    gl = gl_info(ren_win)
    print(f"{tag}: VTK {vtk.vtkVersion.GetVTKVersion()}, GL renderer: {gl.get('renderer', '?')}, "
          f"version: {gl.get('version', '?')}, LP_NUM_THREADS={os.environ.get('LP_NUM_THREADS', 'default')}")

    for _ in range(args.warmup):
        ren_win.Render()
        ren_win.WaitForCompletion()

    frame_ms = []
    for i in range(args.frames):
        if i > 0:
            camera.Azimuth(360.0 / args.frames)
            renderer.ResetCameraClippingRange()
        t0 = time.perf_counter()
        ren_win.Render()
        ren_win.WaitForCompletion()  # glFinish: the frame is complete
        frame_ms.append((time.perf_counter() - t0) * 1000.0)
        if i == 0 and args.save_first:
            save_png(ren_win, args.save_first)  # outside the timed interval
    return frame_ms, gl


def report(args, scene, step, frame_ms, gl, tag, fields):
    """Prints the summary and writes the JSON result; `fields` are the peer's own keys.

    The keys after `fields` (frames, warmup, timing, *_wall_ms, frame_ms) are
    the same for both peers, so bench/run-* read either.
    """
    size = scene.get("image", {}).get("size", [512, 512])
    med, lo, hi = statistics.median(frame_ms), min(frame_ms), max(frame_ms)
    print(f"{tag}: {args.frames} frames ({args.warmup} warm-up), {size[0]}x{size[1]}, step {step}: "
          f"median {med:.1f} ms, min {lo:.1f} ms, max {hi:.1f} ms")
    if not args.json:
        return
    result = {
        "renderer": fields.pop("renderer"),
        "vtk_version": vtk.vtkVersion.GetVTKVersion(),
        "gl_vendor": gl.get("vendor"),
        "gl_renderer": gl.get("renderer"),
        "gl_version": gl.get("version"),
        "lp_num_threads": os.environ.get("LP_NUM_THREADS"),
        "scene": args.scene,
        "size": [int(size[0]), int(size[1])],
        "step": step,
    }
    result.update(fields)
    result.update({
        "frames": args.frames,
        "warmup": args.warmup,
        "timing": "wall clock of renWin.Render() + renWin.WaitForCompletion() (glFinish)",
        "median_wall_ms": med,
        "min_wall_ms": lo,
        "max_wall_ms": hi,
        "frame_ms": frame_ms,
    })
    os.makedirs(os.path.dirname(os.path.abspath(args.json)), exist_ok=True)
    with open(args.json, "w") as f:
        json.dump(result, f, indent=2)
        f.write("\n")


def run_main(main, tag):
    """Runs main(argv), turning a SceneError into a message and exit status 1."""
    try:
        sys.exit(main(sys.argv[1:]))
    except SceneError as e:
        print(f"{tag}: {e}", file=sys.stderr)
        sys.exit(1)

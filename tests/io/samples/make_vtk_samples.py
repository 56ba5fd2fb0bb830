#!/usr/bin/python3
# Writes the small VTK sample files beside this script with VTK itself (Debian's python3-vtk9),
# so the readers are tested against what real VTK writes, in every encoding it offers.
# Run once by hand: /usr/bin/python3 tests/io/samples/make_vtk_samples.py
# The voxel values are v(i, j, k) = i + 10 j + 100 k - 150 (array index from the extent start),
# 5 x 4 x 3 voxels. The expected numbers in tests/io/vti_test.cpp and vtk_test.cpp come from here.
import os
import vtk

HERE = os.path.dirname(os.path.abspath(__file__))
NX, NY, NZ = 5, 4, 3


def image(array_class, extent_start=(0, 0, 0), direction=None):
    im = vtk.vtkImageData()
    x0, y0, z0 = extent_start
    im.SetExtent(x0, x0 + NX - 1, y0, y0 + NY - 1, z0, z0 + NZ - 1)
    im.SetOrigin(10.0, 20.0, 30.0)
    im.SetSpacing(0.5, 2.0, 3.0)
    if direction is not None:
        im.SetDirectionMatrix(*direction)
    a = array_class()
    a.SetName("values")
    a.SetNumberOfTuples(NX * NY * NZ)
    for k in range(NZ):
        for j in range(NY):
            for i in range(NX):
                a.SetValue((k * NY + j) * NX + i, i + 10 * j + 100 * k - 150)
    im.GetPointData().SetScalars(a)
    return im


def write_vti(name, source, mode, compress, header64=False, big_endian=False, encode=False,
              block_size=None, pieces=1):
    w = vtk.vtkXMLImageDataWriter()
    w.SetFileName(os.path.join(HERE, name))
    if isinstance(source, vtk.vtkImageData):
        w.SetInputData(source)
    else:
        w.SetInputConnection(source.GetOutputPort())
    {"ascii": w.SetDataModeToAscii, "binary": w.SetDataModeToBinary,
     "appended": w.SetDataModeToAppended}[mode]()
    if compress:
        w.SetCompressorTypeToZLib()
    else:
        w.SetCompressorTypeToNone()
    if header64:
        w.SetHeaderTypeToUInt64()
    else:
        w.SetHeaderTypeToUInt32()
    if big_endian:
        w.SetByteOrderToBigEndian()
    w.SetEncodeAppendedData(1 if encode else 0)
    if block_size:
        w.SetBlockSize(block_size)
    w.SetNumberOfPieces(pieces)
    assert w.Write() == 1, name


def write_vtk(name, im, binary):
    w = vtk.vtkStructuredPointsWriter()
    w.SetFileName(os.path.join(HERE, name))
    w.SetInputData(im)
    if binary:
        w.SetFileTypeToBinary()
    else:
        w.SetFileTypeToASCII()
    assert w.Write() == 1, name


rot_z90 = (0, -1, 0, 1, 0, 0, 0, 0, 1)  # row-major: index x runs along world +y
write_vti("small_ascii.vti", image(vtk.vtkShortArray, (2, 1, 0), rot_z90), "ascii", False)
write_vti("small_binary.vti", image(vtk.vtkShortArray), "binary", False)
write_vti("small_binary_zlib.vti", image(vtk.vtkFloatArray), "binary", True, header64=True,
          block_size=64)
write_vti("small_appended_raw_zlib.vti", image(vtk.vtkIntArray), "appended", True, block_size=96)
write_vti("small_appended_raw_bigendian.vti", image(vtk.vtkDoubleArray), "appended", False,
          header64=True, big_endian=True)
write_vti("small_appended_base64.vti", image(vtk.vtkShortArray), "appended", True, encode=True)
# A streaming pipeline makes each Piece a real part of the extent (VTK's pieces of point data
# share their boundary layer). The file also holds VTK's RTData array before "values", so the
# reader must pick the array that PointData's Scalars attribute names.
source = vtk.vtkRTAnalyticSource()
source.SetWholeExtent(0, NX - 1, 0, NY - 1, 0, NZ - 1)
calc = vtk.vtkArrayCalculator()
calc.SetInputConnection(source.GetOutputPort())
for n, axis in (("x", 0), ("y", 1), ("z", 2)):
    calc.AddCoordinateScalarVariable(n, axis)
calc.SetFunction("x+10*y+100*z-150")
calc.SetResultArrayName("values")
calc.SetResultArrayType(vtk.VTK_SHORT)
place = vtk.vtkImageChangeInformation()
place.SetInputConnection(calc.GetOutputPort())
place.SetOutputOrigin(10.0, 20.0, 30.0)
place.SetOutputSpacing(0.5, 2.0, 3.0)
write_vti("small_pieces.vti", place, "appended", False, pieces=3)
write_vtk("small_short_binary.vtk", image(vtk.vtkShortArray), True)
write_vtk("small_float_binary.vtk", image(vtk.vtkFloatArray), True)
write_vtk("small_double_ascii.vtk", image(vtk.vtkDoubleArray), False)

# The world position VTK gives the first and last voxel of small_ascii.vti (its direction and
# extent start matter there); printed for the test to hard-code.
im = image(vtk.vtkShortArray, (2, 1, 0), rot_z90)
for ijk in [(2, 1, 0), (6, 4, 2)]:
    out = [0.0, 0.0, 0.0]
    im.TransformIndexToPhysicalPoint(ijk[0], ijk[1], ijk[2], out)
    print("small_ascii.vti voxel", ijk, "->", out)

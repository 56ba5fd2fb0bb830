# Tests of the volume readers (io/). Real-data tests skip when data/ is absent
# (scripts/fetch-data); synthetic files are written to a temporary folder.
add_library(volfuse_io_test_files STATIC io_test_files.cpp)
target_link_libraries(volfuse_io_test_files PUBLIC volfuse_io GTest::gtest ZLIB::ZLIB)

# Byte helpers, NIfTI, NRRD, MetaImage, INRIMAGE-4, raw + sidecar, load_volume() dispatch and
# damaged files; legacy VTK, VTK XML ImageData and DICOM readers; the volume readers' resource
# limits. samples/ holds small files
# written by VTK itself (samples/make_vtk_samples.py), found through vtk_sample().
target_compile_definitions(volfuse_io_test_files PRIVATE
    VOLFUSE_IO_SAMPLES="${CMAKE_CURRENT_SOURCE_DIR}/samples")
foreach(name raw_data nifti nrrd metaimage inrimage raw_sidecar load_volume damaged_files vtk vti
        dicom limits)
    volfuse_test(io_${name}_test LABEL cpu SOURCES ${name}_test.cpp
        LIBS volfuse_io volfuse_io_test_files)
endforeach()

# Triangle mesh readers (PLY, OBJ, STL, OFF): real files, synthetic files in every variant,
# and damaged files.
foreach(name mesh mesh_formats mesh_damaged)
    volfuse_test(io_${name}_test LABEL cpu SOURCES ${name}_test.cpp
        LIBS volfuse_io volfuse_io_test_files)
endforeach()

# Streamline readers (TrackVis .trk, MRtrix .tck) and molecule readers (PDB, mmCIF): real files,
# synthetic files in every variant, and damaged files.
foreach(name lines molecule)
    volfuse_test(io_${name}_test LABEL cpu SOURCES ${name}_test.cpp
        LIBS volfuse_io volfuse_io_test_files)
endforeach()

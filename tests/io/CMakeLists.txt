# Tests of the volume readers (io/). Real-data tests skip when data/ is absent
# (scripts/fetch-data); synthetic files are written to a temporary folder.
add_library(volfuse_io_test_files STATIC io_test_files.cpp)
target_link_libraries(volfuse_io_test_files PUBLIC volfuse_io GTest::gtest ZLIB::ZLIB)

# Byte helpers, NIfTI, NRRD, MetaImage, raw + sidecar, and load_volume() dispatch.
volfuse_test(io_raw_data_test LABEL cpu SOURCES raw_data_test.cpp
    LIBS volfuse_io volfuse_io_test_files)
volfuse_test(io_nifti_test LABEL cpu SOURCES nifti_test.cpp
    LIBS volfuse_io volfuse_io_test_files)
volfuse_test(io_nrrd_test LABEL cpu SOURCES nrrd_test.cpp
    LIBS volfuse_io volfuse_io_test_files)
volfuse_test(io_metaimage_test LABEL cpu SOURCES metaimage_test.cpp
    LIBS volfuse_io volfuse_io_test_files)
volfuse_test(io_raw_sidecar_test LABEL cpu SOURCES raw_sidecar_test.cpp
    LIBS volfuse_io volfuse_io_test_files)
volfuse_test(io_load_volume_test LABEL cpu SOURCES load_volume_test.cpp
    LIBS volfuse_io volfuse_io_test_files)
volfuse_test(io_damaged_files_test LABEL cpu SOURCES damaged_files_test.cpp
    LIBS volfuse_io volfuse_io_test_files)

# Legacy VTK, VTK XML ImageData and DICOM readers. samples/ holds small files written by VTK
# itself (samples/make_vtk_samples.py).
volfuse_test(io_vtk_test LABEL cpu SOURCES vtk_test.cpp LIBS volfuse_io volfuse_io_test_files)
volfuse_test(io_vti_test LABEL cpu SOURCES vti_test.cpp LIBS volfuse_io volfuse_io_test_files)
foreach(test io_vtk_test io_vti_test)
    target_compile_definitions(${test} PRIVATE
        VOLFUSE_IO_SAMPLES="${CMAKE_CURRENT_SOURCE_DIR}/samples")
endforeach()
volfuse_test(io_dicom_test LABEL cpu SOURCES dicom_test.cpp
    LIBS volfuse_io volfuse_io_test_files)

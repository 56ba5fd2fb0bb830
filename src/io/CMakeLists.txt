# Volume readers (NIfTI, NRRD, MetaImage, INRIMAGE-4, raw + JSON sidecar, VTK, DICOM) and their
# shared byte helpers; load_volume() dispatches by file name. Plain C++: no GL (DESIGN.md §3).
# Lists only files that exist.
add_library(volfuse_io STATIC
    load_volume.cpp
    raw_data.cpp
    inflate_stream.cpp
    voxel_payload.cpp
    mapped_file.cpp
    orientation.cpp
    text_fields.cpp
    nifti.cpp
    nrrd.cpp
    metaimage.cpp
    inrimage.cpp
    raw_sidecar.cpp
    vtk_legacy.cpp
    vti.cpp
    vtk_xml_array.cpp
    xml_tokenizer.cpp
    dicom_geometry.cpp
    dicom_structure.cpp
    dicom_codestream.cpp
    dicom_header.cpp
    dicom.cpp
    mesh/load_mesh.cpp
    mesh/mesh_common.cpp
    mesh/ply_header.cpp
    mesh/ply_values.cpp
    mesh/ply.cpp
    mesh/obj.cpp
    mesh/stl.cpp
    mesh/off.cpp
    lines/load_lines.cpp
    lines/trk_header.cpp
    lines/trk.cpp
    lines/tck.cpp
    molecule/load_molecule.cpp
    molecule/molecule_common.cpp
    molecule/pdb.cpp
    molecule/cif_tokens.cpp
    molecule/mmcif.cpp
)
target_include_directories(volfuse_io PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(volfuse_io PUBLIC volfuse_core ZLIB::ZLIB nlohmann_json::nlohmann_json)
# DICOM decoding (every transfer syntax GDCM supports) for dicom*.cpp.
target_link_libraries(volfuse_io PRIVATE gdcmMSFF)

# libFuzzer targets, one per reader (configured with VOLFUSE_FUZZ=ON by clang, in a build
# directory of its own; scripts/fuzz builds and runs them). fuzz_NAME.cpp feeds each input to
# one reader; fuzz_input.cpp writes it to a file; corpus/NAME/ holds its seeds.
add_library(volfuse_fuzz_input STATIC fuzz_input.cpp)
target_link_libraries(volfuse_fuzz_input PUBLIC volfuse_core)

set(VOLFUSE_FUZZ_TARGETS nrrd nifti metaimage vtk_legacy vti dicom raw_sidecar inrimage
    ply obj stl off trk tck pdb mmcif scene)
set(all_fuzzers "")
foreach(name IN LISTS VOLFUSE_FUZZ_TARGETS)
    add_executable(fuzz_${name} fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE volfuse_fuzz_input volfuse_io)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    list(APPEND all_fuzzers fuzz_${name})
endforeach()
# The scene target reaches past the public loader to the JSON, SceneDesc and builder steps.
target_link_libraries(fuzz_scene PRIVATE volfuse_scene nlohmann_json::nlohmann_json)
target_include_directories(fuzz_scene PRIVATE ${PROJECT_SOURCE_DIR}/src/scene)
add_custom_target(fuzzers DEPENDS ${all_fuzzers})

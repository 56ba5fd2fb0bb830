# Scene files (JSON) -> SceneDesc -> Scene, procedural test volumes and the built-in demo scene.
add_library(volfuse_scene STATIC
    json_reader.cpp
    parse_desc.cpp
    build_scene.cpp
    scene_loader.cpp
    procedural.cpp
    demo_scene.cpp
    scene_origin.cpp
    scene_writer.cpp)
target_include_directories(volfuse_scene PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(volfuse_scene
    PUBLIC volfuse_core volfuse_transfer volfuse_io volfuse_geometry
    PRIVATE nlohmann_json::nlohmann_json)

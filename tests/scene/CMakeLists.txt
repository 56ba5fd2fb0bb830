# Tests of scene: the JSON loader, procedural volumes, the demo scene.
volfuse_test(scene_test LABEL cpu SOURCES scene_test.cpp LIBS volfuse_scene)
target_include_directories(scene_test PRIVATE ${PROJECT_SOURCE_DIR}/src/scene)
volfuse_test(potential_test LABEL cpu SOURCES potential_test.cpp LIBS volfuse_scene)
target_include_directories(potential_test PRIVATE ${PROJECT_SOURCE_DIR}/src/scene)
volfuse_test(scene_writer_test LABEL cpu SOURCES scene_writer_test.cpp LIBS volfuse_scene)
target_compile_definitions(scene_writer_test PRIVATE VOLFUSE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

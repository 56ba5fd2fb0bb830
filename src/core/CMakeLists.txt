# Plain types shared by everything: volumes, cameras, images, progress.
add_library(volfuse_core STATIC voxel_data.cpp volume.cpp camera.cpp image.cpp png.cpp progress.cpp plot.cpp)
target_include_directories(volfuse_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(volfuse_core PUBLIC glm::glm PRIVATE PNG::PNG)

# Transfer functions, their presets, and pre-integration tables (plain C++, no GL).
# Private headers are included as "transfer/...".
add_library(volfuse_transfer STATIC transfer_function.cpp presets.cpp preintegration.cpp)
target_include_directories(volfuse_transfer PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/..>)
target_link_libraries(volfuse_transfer PUBLIC volfuse_core PRIVATE Threads::Threads)

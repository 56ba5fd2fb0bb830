add_subdirectory(volfuse)
if(VOLFUSE_BUILD_VIEWER)
    add_subdirectory(viewer)
endif()

# Helpers every test may use: where the fetched data is, image comparison with
# actual / expected / difference images written on failure.
add_library(volfuse_testing STATIC testing.cpp)
target_include_directories(volfuse_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(volfuse_testing PUBLIC volfuse_core GTest::gtest)

# A project that uses an installed volfuse (tests/install/install_consumer_test.cmake builds it
# against a scratch prefix): all it knows of the library is find_package and volfuse::volfuse.
cmake_minimum_required(VERSION 3.25)
project(volfuse_consumer LANGUAGES CXX)
find_package(volfuse REQUIRED)
add_executable(volfuse_consumer main.cpp)
target_link_libraries(volfuse_consumer PRIVATE volfuse::volfuse)

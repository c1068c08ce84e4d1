# A vehicle-software stand-in that links the installed biimaps library.
cmake_minimum_required(VERSION 3.25)
project(biimaps_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(biimaps REQUIRED CONFIG)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE biimaps::biimaps)

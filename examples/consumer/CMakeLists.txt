# A project that uses the installed tebvs library: find_package(tebvs), link tebvs::tebvs.
cmake_minimum_required(VERSION 3.16)
project(tebvs_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(tebvs 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE tebvs::tebvs)

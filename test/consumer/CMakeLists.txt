# A project built against the installed tebvs package (test/package/consumer.cmake
# installs, configures, builds and runs it): find_package(tebvs), tebvs::tebvs, its
# own core/options.h and its own nlohmann/json.hpp (another "version") on its
# include path.
cmake_minimum_required(VERSION 3.16)
project(tebvs_package_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(tebvs 0.1 REQUIRED)
find_package(Threads REQUIRED)
add_executable(package_consumer main.cc)
target_compile_options(package_consumer PRIVATE -Wall -Wextra -Werror)
target_include_directories(package_consumer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(package_consumer PRIVATE tebvs::tebvs Threads::Threads)
# Export the program's symbols (-rdynamic), as plugin hosts do: its nlohmann
# stub then competes with any copy the library exports.
set_target_properties(package_consumer PROPERTIES ENABLE_EXPORTS ON)

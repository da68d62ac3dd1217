cmake_minimum_required(VERSION 3.22)
project(oacbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(OACBENCH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(OACBENCH_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)

add_compile_options(-Wall -Wextra)
if(OACBENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 under -fsanitize=address warns "may be used uninitialized" inside
  # libstdc++'s <regex> (GCC bug 105616), a false positive in the standard
  # library; the Release build still checks our code with it.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

# Put the executable at build/oacbench, as the README and scripts expect.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

include(${CMAKE_SOURCE_DIR}/cmake/MuJoCoWheel.cmake)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)

add_compile_definitions(OACBENCH_VERSION="${PROJECT_VERSION}")
# The checkout's path reaches only the files that need it (core/paths.cpp and
# the tests), so objects elsewhere do not depend on where the checkout lies
# and a compiler cache can share them between checkouts.
set(OACBENCH_SOURCE_DIR_DEFINITION OACBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Every header is addressed from src/ ("sim/world.hpp"). The path is the same for
# every target; which library may include which is not the compiler's business
# but the layer check's (tools/check_layers.py, against docs/architecture.md).
include_directories(${PROJECT_SOURCE_DIR}/src)

add_subdirectory(src/core)
add_subdirectory(src/sim)
add_subdirectory(src/render)
add_subdirectory(src/vision)
add_subdirectory(src/robot)
add_subdirectory(src/grasp)
add_subdirectory(src/tactile)
add_subdirectory(src/learning)
add_subdirectory(src/embodiment)
add_subdirectory(src/harness)
add_subdirectory(src/strategies)
add_subdirectory(src/scoring)
add_subdirectory(src/skills)
add_subdirectory(src/results)
add_subdirectory(src/experiments)
add_subdirectory(src/app)

enable_testing()
find_package(GTest REQUIRED)
add_subdirectory(tests)

if(OACBENCH_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

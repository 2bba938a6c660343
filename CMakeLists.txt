# FVSS: Flight Visual Simulation System.
# One target per source folder (a "room", cmake/fvss_room.cmake), each compiled against only the
# folders it declares it uses, so the layers below are checked by the compiler:
#   runtime -> formats <- pipeline; runtime/fdm -> Eigen only; the pure mesher and the headless
#   measurement link no GDAL, OSG or assimp.
cmake_minimum_required(VERSION 3.25)
project(FVSS VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FVSS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FVSS_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(FVSS_TSAN "Build with ThreadSanitizer (make tsan)" OFF)
if(FVSS_SANITIZE AND FVSS_TSAN)
  message(FATAL_ERROR "FVSS_SANITIZE (AddressSanitizer) and FVSS_TSAN (ThreadSanitizer) cannot be combined")
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Warnings and sanitizers apply to our targets only, through this interface target.
add_library(fvss_warnings INTERFACE)
target_compile_options(fvss_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(FVSS_SANITIZE)
  target_compile_options(fvss_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                 -fno-sanitize-recover=undefined)
  target_link_options(fvss_warnings INTERFACE -fsanitize=address,undefined)
endif()
# ThreadSanitizer: our code instrumented; data races through third-party code are reported only
# where they reach ours (tests/tsan.supp names the third-party ones, each with its reason).
if(FVSS_TSAN)
  target_compile_options(fvss_warnings INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(fvss_warnings INTERFACE -fsanitize=thread)
endif()
# Fuzzing: our code gets libFuzzer's coverage plus ASan/UBSan; tests/fuzz links the fuzzers.
if(FVSS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FVSS_FUZZ needs clang: -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  target_compile_options(fvss_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                 -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(fvss_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Third-party libraries (Debian packages; `make deps` installs them).
find_package(GDAL CONFIG REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(meshoptimizer CONFIG REQUIRED)
find_package(assimp CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(EXPAT REQUIRED)
# Header-only since CGAL 5; its exact number types use GMP and MPFR.
find_package(CGAL CONFIG REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(Threads REQUIRED)
# The distributed build (pipeline/distributed): Open MPI from Debian. Only fvss-db links it.
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(OpenGL REQUIRED)
find_package(OpenSceneGraph 3.6 REQUIRED COMPONENTS osg osgDB osgUtil osgGA osgViewer osgText osgSim)

# FindOpenSceneGraph gives variables only: wrap them in one target the runtime links.
add_library(fvss_osg INTERFACE)
target_include_directories(fvss_osg SYSTEM INTERFACE ${OPENSCENEGRAPH_INCLUDE_DIRS})
target_link_libraries(fvss_osg INTERFACE ${OPENSCENEGRAPH_LIBRARIES} OpenGL::GL)

# The project version, for the tools' --version (only the mains see it, so a bump rebuilds little).
add_library(fvss_version INTERFACE)
target_compile_definitions(fvss_version INTERFACE FVSS_VERSION="${PROJECT_VERSION}")

# Includes are rooted at the repository, so a path names its room: "formats/tile_key.h"; each
# room sees only its own and its declared rooms' folders.
include(GNUInstallDirs)
include(cmake/fvss_room.cmake)

add_subdirectory(formats)
add_subdirectory(pipeline)
add_subdirectory(runtime)

# `make install`: the two tools on the PATH, and what the project provides (aircraft and vehicle
# definitions, configurations, routes, check-case initial states) under share/fvss.
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fvss
        PATTERN "*.py" EXCLUDE)

# Our own switch: some third-party config files force CTest's BUILD_TESTING off.
option(FVSS_TESTS "Build the tests and benchmarks" ON)
if(FVSS_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

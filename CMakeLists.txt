cmake_minimum_required(VERSION 3.25)
project(pssray VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PSSRAY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(PSSRAY_SANITIZE)
  # -O1: half the compile time of -O3 under ASan (measured: 91 s -> 45 s for the MLS
  # projection), and ASan's checks are the same.
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -O1)
  # -no-pie: a position-independent ASan+UBSan executable carries 1.36 million relative
  # relocations (the sanitizers' descriptors), which the loader applies at every start: 35% of
  # a start's CPU (0.45 -> 0.29 s measured), and ctest starts a process per case.
  add_link_options(-fsanitize=address,undefined -no-pie)
endif()
# ThreadSanitizer (not combinable with ASan). Debian's libtbb is not built with TSan, which
# then cannot see parallel_for hand work to its threads (about 1,500 false reports), so TSan
# builds run the parallel loops on std::threads instead (core/parallel.h). .ci/run builds
# only pssray_tsan_tests (below). -O2 -g1 instead of -O3 -g: full debug info of the Eigen
# code is most of the compile time, and line tables are all TSan's reports need.
option(PSSRAY_TSAN "Build with ThreadSanitizer" OFF)
if(PSSRAY_TSAN)
  if(PSSRAY_SANITIZE OR PSSRAY_FUZZ)
    message(FATAL_ERROR "PSSRAY_TSAN cannot be combined with PSSRAY_SANITIZE or PSSRAY_FUZZ")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -O2 -g1)
  add_link_options(-fsanitize=thread)
endif()
# libFuzzer targets (tests/fuzz/fuzz_*.cpp); needs clang: CC=clang CXX=clang++. See docs/robustness.md.
option(PSSRAY_FUZZ "Build the libFuzzer targets (clang) with ASan and UBSan" OFF)
if(PSSRAY_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PSSRAY_FUZZ needs clang: CC=clang CXX=clang++ cmake -DPSSRAY_FUZZ=ON ...")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---------------------------------------------------------------- dependencies
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(OpenEXR 3.1 REQUIRED CONFIG)
find_package(TinyGLTF REQUIRED CONFIG)
find_package(tinyobjloader REQUIRED CONFIG)
find_package(doctest 2.4 REQUIRED CONFIG)
include(doctest)
find_package(TBB 2021 REQUIRED CONFIG)
find_package(embree 3.13 REQUIRED CONFIG)
find_package(nanoflann 1.4 REQUIRED CONFIG)
find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(nlohmann_json 3.11 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# Our code never uses PCL's VTK-based parts; skipping the VTK search avoids a broken
# VTK::mpi link interface on Debian and saves configure time.
set(CMAKE_DISABLE_FIND_PACKAGE_VTK ON)
find_package(PCL 1.13 REQUIRED QUIET COMPONENTS common io kdtree search features)

set(PSSRAY_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

# Precompiled headers: Eigen alone costs ~2.8 s of every translation unit's ~4 s (measured on
# a pattern file), so precompiling it roughly halves a clean build. tools/build.sh (the README's
# commands, CI) turns it on. Off by default because ccache does not cache PCH builds unless
# told to (sloppiness pch_defines,time_macros), and hand builds use ccache.
option(PSSRAY_PCH "Precompile the standard library and Eigen headers" OFF)
set(PSSRAY_PCH_HEADERS <algorithm> <cmath> <map> <memory> <string> <vector> <Eigen/Core> <Eigen/Geometry>)
function(pssray_precompile target)
  if(PSSRAY_PCH)
    target_precompile_headers(${target} PRIVATE ${PSSRAY_PCH_HEADERS} ${ARGN})
  endif()
endfunction()

# ---------------------------------------------------------------- libraries
# PSSRAY_UNITY compiles each library's sources in batches of 8 per translation unit, which
# saves the headers' parse (most of a file's compile time) 7 times in 8. .ci/run uses it for the
# sanitizer build. It needs file-local names (anonymous namespaces) to differ within a library:
# shared helpers go in a header (e.g. core/math.h's fract and kPovrayEpsilon).
option(PSSRAY_UNITY "Unity-build the libraries (batches of 8 sources)" OFF)
# One library per folder; a new source file in a folder needs no CMake change.
function(pssray_library name glob)
  file(GLOB sources CONFIGURE_DEPENDS ${glob})
  if(NOT sources)  # a folder still being written: keep the target so dependents configure
    set(sources ${CMAKE_CURRENT_SOURCE_DIR}/core/empty_unit.cpp)
  endif()
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${PSSRAY_WARNINGS})
  pssray_precompile(${name})
  if(PSSRAY_UNITY)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
endfunction()

# core holds the texture system (core/texture/, patterns in core/texture/patterns/): the
# integrator evaluates it.
pssray_library(pssray_core "core/*.cpp;core/function/*.cpp;core/texture/*.cpp;core/texture/patterns/*.cpp;core/atmosphere/*.cpp;core/cameras/*.cpp")
target_link_libraries(pssray_core PUBLIC Eigen3::Eigen TBB::tbb PRIVATE OpenEXR::OpenEXR PkgConfig::STB)

# core/shapes/mesh/ is its own library (below): it reads mesh files through the point-cloud loaders.
pssray_library(pssray_shapes "core/shapes/*.cpp;core/shapes/sweep/*.cpp;core/shapes/implicit/*.cpp")
# text's glyph outlines (core/shapes/sweep/text.cpp)
find_package(Freetype REQUIRED)
target_link_libraries(pssray_shapes PUBLIC pssray_core PRIVATE Freetype::Freetype)

# Point clouds: loaders (PLY/PCD via PCL, glTF via tinygltf, XYZ) and normal estimation.
pssray_library(pssray_pointcloud "core/pointcloud/*.cpp")
target_link_libraries(pssray_pointcloud PUBLIC pssray_core
  PRIVATE TinyGLTF::TinyGLTF nanoflann::nanoflann pcl_common pcl_io pcl_kdtree pcl_search pcl_features)

# Point set surfaces: MLS/APSS projection and the ray intersector.
pssray_library(pssray_pss "core/pss/*.cpp")
target_link_libraries(pssray_pss PUBLIC pssray_pointcloud pssray_core PRIVATE embree nanoflann::nanoflann)

# Meshes: triangles, polygon, the mesh BVH and mesh files (PLY, OBJ via tinyobjloader, glTF).
pssray_library(pssray_mesh "core/shapes/mesh/*.cpp")
target_link_libraries(pssray_mesh PUBLIC pssray_core PRIVATE pssray_pointcloud TinyGLTF::TinyGLTF tinyobjloader::tinyobjloader)

pssray_library(pssray_csg "csg/*.cpp")
target_link_libraries(pssray_csg PUBLIC pssray_core)

pssray_library(pssray_parser "parser/*.cpp;parser/function/*.cpp;parser/texture/*.cpp;parser/language/*.cpp;parser/shapes/*.cpp")
target_link_libraries(pssray_parser PUBLIC pssray_csg pssray_shapes pssray_pss pssray_core)
target_link_libraries(pssray_parser PUBLIC pssray_mesh)

# ---------------------------------------------------------------- the command
add_executable(pssray app/main.cpp app/cli.cpp app/interrupt.cpp app/stats_report.cpp app/animation.cpp app/ini_file.cpp)
target_include_directories(pssray PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(pssray PRIVATE ${PSSRAY_WARNINGS})
target_link_libraries(pssray PRIVATE pssray_parser CLI11::CLI11 nlohmann_json::nlohmann_json)

# ---------------------------------------------------------------- tests
# tests/test_<module>_*.cpp; pssray_tests holds them all (ctest runs each case on its own).
# For work on one module, -DPSSRAY_DEV_MODULE=<module> adds dev_tests with only that
# module's tests, linked against only that module's library.
enable_testing()
add_library(pssray_doctest_main STATIC tests/doctest_main.cpp)
target_link_libraries(pssray_doctest_main PUBLIC doctest::doctest)
function(pssray_test_binary name glob)
  file(GLOB sources CONFIGURE_DEPENDS ${glob})
  add_executable(${name} ${sources} tests/test_support.cpp)
  target_compile_options(${name} PRIVATE ${PSSRAY_WARNINGS})
  target_compile_definitions(${name} PRIVATE PSSRAY_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  # Tests read back PNG and EXR files.
  target_link_libraries(${name} PRIVATE pssray_doctest_main ${ARGN} OpenEXR::OpenEXR PkgConfig::STB)
  pssray_precompile(${name} <doctest/doctest.h>)
  if(PSSRAY_UNITY)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
endfunction()
pssray_test_binary(pssray_tests "tests/test_*_*.cpp" pssray_parser)
target_compile_definitions(pssray_tests PRIVATE PSSRAY_BINARY="$<TARGET_FILE:pssray>")
add_dependencies(pssray_tests pssray)
# One ctest per doctest case (named as the case), so a failure names its case and ctest -R
# picks cases; the list is read from the binary after each build.
doctest_discover_tests(pssray_tests WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
# The bad-input corpus: one ctest per tests/bad_input/*.pov, named bad_input/<stem>, run by
# tests/bad_input/run_case.sh with this build's pssray from the repo root (the case's header
# says what stderr, exit code and time bound it expects; see the script).
file(GLOB PSSRAY_BAD_INPUT_CASES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/bad_input/*.pov)
foreach(case_file ${PSSRAY_BAD_INPUT_CASES})
  get_filename_component(stem ${case_file} NAME_WLE)
  get_filename_component(case_name ${case_file} NAME)
  add_test(NAME bad_input/${stem}
           COMMAND bash tests/bad_input/run_case.sh $<TARGET_FILE:pssray> tests/bad_input/${case_name}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
# The ThreadSanitizer selection: the threaded render and the point-set ball cache filled by
# several threads at once, nothing else, so the TSan step of .ci/run builds and runs in
# minutes (its scene is built in code: no parser). Not registered with ctest: .ci/run runs
# the binary with tests/tsan.supp.
if(PSSRAY_TSAN)
  add_executable(pssray_tsan_tests tests/test_pss_threads.cpp tests/test_render_threads.cpp tests/test_support.cpp)
  target_compile_options(pssray_tsan_tests PRIVATE ${PSSRAY_WARNINGS})
  target_compile_definitions(pssray_tsan_tests PRIVATE PSSRAY_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(pssray_tsan_tests PRIVATE pssray_doctest_main pssray_pss pssray_csg pssray_shapes)
  pssray_precompile(pssray_tsan_tests <doctest/doctest.h>)
endif()
set(PSSRAY_DEV_MODULE "" CACHE STRING "module whose tests alone go into dev_tests")
if(PSSRAY_DEV_MODULE)
  pssray_test_binary(dev_tests "tests/test_${PSSRAY_DEV_MODULE}_*.cpp" pssray_${PSSRAY_DEV_MODULE})
endif()

# Fuzz targets: each tests/fuzz/fuzz_<name>.cpp defines LLVMFuzzerTestOneInput. With
# PSSRAY_FUZZ it becomes the libFuzzer binary fuzz_<name>; in every other build it is linked
# with a replay driver into replay_<name>, and ctest replays tests/fuzz/regressions/<name>/
# (the inputs fuzzing once crashed on) through it.
file(GLOB PSSRAY_FUZZ_SOURCES CONFIGURE_DEPENDS tests/fuzz/fuzz_*.cpp)
foreach(src ${PSSRAY_FUZZ_SOURCES})
  get_filename_component(target ${src} NAME_WE)
  string(REGEX REPLACE "^fuzz_" "" name ${target})
  if(PSSRAY_FUZZ)
    add_executable(${target} ${src})
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    set(target replay_${name})
    add_executable(${target} ${src} tests/fuzz/replay_main.cpp)
    add_test(NAME fuzz_regressions/${name}
             COMMAND ${target} ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/regressions/${name})
  endif()
  target_compile_options(${target} PRIVATE ${PSSRAY_WARNINGS})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE pssray_parser)
endforeach()

# ---------------------------------------------------------------- benchmarks
# Off in the sanitizer builds of .ci/run, which need only what ctest runs.
option(PSSRAY_BENCH "Build the benchmark programs in bench/" ON)
set(PSSRAY_BENCH_SOURCES "")
if(PSSRAY_BENCH)
  file(GLOB PSSRAY_BENCH_SOURCES CONFIGURE_DEPENDS bench/bench_*.cpp)
endif()
foreach(src ${PSSRAY_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${PSSRAY_WARNINGS})
  target_link_libraries(${name} PRIVATE pssray_parser)
endforeach()

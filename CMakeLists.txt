# grainfrac: discrete-element engine for the fracture of brittle grains (C++20).
# Sources are collected per folder so that a new file needs no edit here.
cmake_minimum_required(VERSION 3.20)
project(grainfrac VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# OFF: a portable binary whose pair kernel picks its SIMD target at start (same bits). Not the
# default: its AVX-512 kernel compiles to more instructions than the -march=native one.
option(GRAINFRAC_NATIVE "Tune for the build machine (-march=native)" ON)
option(GRAINFRAC_BENCH "Build the Google Benchmark kernels" ON)
# AUTO: with MPI when it is found (tools/setup.sh installs OpenMPI), without it otherwise, so the
# two commands of the README stay the same; ON requires it, OFF never uses it.
set(GRAINFRAC_MPI AUTO CACHE STRING "Spread study cases over MPI ranks: AUTO, ON or OFF")
set_property(CACHE GRAINFRAC_MPI PROPERTY STRINGS AUTO ON OFF)
# Checking builds (CMakePresets.json names them; tools/test.sh runs them in CI):
set(GRAINFRAC_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined or thread")
option(GRAINFRAC_FUZZ "Build the libFuzzer targets of tests/fuzz/ (clang)" OFF)
option(GRAINFRAC_WERROR "Warnings are errors in the project's own code" OFF)
set(GRAINFRAC_TEST_SPEC "" CACHE STRING "Catch2 test spec of the cases ctest runs, e.g. [unit] (empty: all)")
# A checking build compiles the test files that hold its cases and the layers they use, not the
# whole suite (the TSan build: the [determinism] files over engine, scenes and lab).
set(GRAINFRAC_TEST_FILES "" CACHE STRING "The tests/ files of grainfrac_tests, e.g. test_main.cpp;test_determinism.cpp (empty: all)")
set(GRAINFRAC_TEST_LAYERS "grainfrac_case;grainfrac_calibration;grainfrac_studies;grainfrac_diagnosis"
  CACHE STRING "The layer libraries grainfrac_tests links")

# Determinism contract: no FP contraction, no fast-math (see README "Determinism").
# -fno-math-errno changes no result (sqrt stays the correctly rounded instruction); it only drops
# the errno-setting libm call that std::sqrt of a negative would make, whose call-clobbered
# registers made the kernels spill every live value around each sqrt.
add_compile_options(-Wall -Wextra -Werror=vla -ffp-contract=off -fno-fast-math -fno-math-errno)
if(GRAINFRAC_NATIVE)
  # A native binary runs only where it was built: the pair kernel's lanes are compiled for that
  # machine's SIMD target alone (Highway's static target) instead of one per target.
  add_compile_options(-march=native)
  add_compile_definitions(HWY_COMPILE_ONLY_STATIC)
endif()
if(GRAINFRAC_WERROR)
  # Dependencies' headers (Eigen, Highway, oneTBB, OpenVDB) come in as SYSTEM include directories
  # of their imported targets, so their warnings do not count.
  # GCC 12 warns on designated initializers that leave members at their defaults, which is
  # how the code uses them: that one warning stays a warning.
  add_compile_options(-Werror -Wno-error=missing-field-initializers)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # Two flow-sensitive warnings of GCC 12 fire inside library code inlined into ours, not on
    # our lines, and stay warnings (clang's -Werror build, the asan preset, has no exception):
    #  maybe-uninitialized: Eigen's AVX-512 packets start from _mm512_undefined_pd (GCC bug
    #    105593; 355 of them in run_case, response_library and curve_features, 2026-12-17);
    #  restrict: std::string concatenation in libstdc++ (GCC bug 105651; 8 in studies and tests).
    add_compile_options(-Wno-error=maybe-uninitialized -Wno-error=restrict)
  endif()
endif()
if(GRAINFRAC_SANITIZE)
  # -fno-sanitize-recover: a finding fails the test instead of printing and going on.
  add_compile_options(-fsanitize=${GRAINFRAC_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer
    -fsanitize-ignorelist=${CMAKE_SOURCE_DIR}/tests/sanitizers/ubsan.ignorelist)  # library false positives
  add_link_options(-fsanitize=${GRAINFRAC_SANITIZE})
endif()
if(GRAINFRAC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GRAINFRAC_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for the fuzzers, in every library
endif()
if(CMAKE_CXX_FLAGS MATCHES "fast-math")
  message(FATAL_ERROR "grainfrac must not be built with -ffast-math (breaks determinism and IEEE checks)")
endif()

list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB /usr/lib/cmake/OpenVDB)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB REQUIRED)
find_package(OpenVDB REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Catch2 REQUIRED)
find_package(hwy REQUIRED)  # Highway: the pair kernel's SIMD targets, chosen at run time
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only, from C++ (the C++ bindings are deprecated)
if(GRAINFRAC_MPI STREQUAL "ON")
  find_package(MPI REQUIRED COMPONENTS CXX)
elseif(GRAINFRAC_MPI STREQUAL "AUTO")
  find_package(MPI QUIET COMPONENTS CXX)
elseif(NOT GRAINFRAC_MPI STREQUAL "OFF")
  message(FATAL_ERROR "GRAINFRAC_MPI=${GRAINFRAC_MPI}: expected AUTO, ON or OFF")
endif()
set(GRAINFRAC_WITH_MPI OFF)
if(MPI_CXX_FOUND)
  set(GRAINFRAC_WITH_MPI ON)
endif()
message(STATUS "grainfrac: study cases over MPI ranks: ${GRAINFRAC_WITH_MPI} (GRAINFRAC_MPI=${GRAINFRAC_MPI})")

add_compile_definitions(GRAINFRAC_VERSION="${PROJECT_VERSION}" GRAINFRAC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# Precompiled headers: the standard headers (and for the tests Catch2) are parsed once instead of
# once a file: one header for the layers and the executable (the engine's, which the others
# reuse: their compile options are the same), one for the tests (README "Two commands": the CPU
# it saves). Not nlohmann/json or CLI11: loading json's took 0.7 s more a file than the
# standard ones, more than it saves in the few files that use it, and CLI11's global validators
# are compiled in every file that sees them. Only standard and third-party headers go in, never
# one of ours, and <iostream> stays out (its static initialiser would land in every file). The
# code is the same code: GCC lays out some objects' functions or picks their registers
# differently (the lab's objects are byte for byte those without, the engine's too but one whose
# functions come in another order), and the golden state hashes pin the results. Every file
# still includes what it uses: GRAINFRAC_PCH=OFF builds without, and tools/check_style.sh runs clang-tidy on each file without them. jobs (3
# files, built without the engine's options) has none.
option(GRAINFRAC_PCH "Precompile the standard and third-party headers most files include" ON)
set(GRAINFRAC_PCH_STD <algorithm> <array> <atomic> <chrono> <cmath> <cstddef> <cstdint> <cstdio>
  <cstdlib> <cstring> <filesystem> <fstream> <functional> <limits> <map> <memory> <numbers>
  <optional> <random> <set> <span> <sstream> <stdexcept> <string> <string_view> <utility> <vector>)
# ccache caches a file compiled with a precompiled header only with these sloppiness settings
# (without them it compiles every such file, uncached); set for this build's calls only, they
# replace for those calls any sloppiness of the user's ccache configuration.
if(GRAINFRAC_PCH AND CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache$")
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros
    ${CMAKE_CXX_COMPILER_LAUNCHER})
endif()
# grainfrac_precompile(TARGET HEADER...): TARGET's own header of the standard ones and those given.
function(grainfrac_precompile target)
  if(GRAINFRAC_PCH)
    target_precompile_headers(${target} PRIVATE ${GRAINFRAC_PCH_STD} ${ARGN})
  endif()
endfunction()
# grainfrac_skip_precompiled(FILE...): files GCC compiles without the header. GCC 12 forgets the
# `#pragma GCC diagnostic ignored` regions of a precompiled header, so in these files libstdc++'s
# own silencing of its -Warray-bounds and -Wstringop-overflow false positives (char_traits.h,
# string copies inlined into ours) is lost and -Werror fails. Each was found by a build: such a
# file fails to build with the header, it is never silently changed.
function(grainfrac_skip_precompiled)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    list(TRANSFORM ARGN PREPEND ${CMAKE_SOURCE_DIR}/)
    set_source_files_properties(${ARGN} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  endif()
endfunction()
# grainfrac_reuse_precompiled(TARGET...): each TARGET uses the engine's header.
function(grainfrac_reuse_precompiled)
  if(GRAINFRAC_PCH)
    foreach(target ${ARGN})
      target_precompile_headers(${target} REUSE_FROM grainfrac_engine)
    endforeach()
  endif()
endfunction()

# One static library per layer; each links only the layers below it:
#   engine (ecs, kernels) <- scenes <- lab <- io <- case, studies, calibration;
#   jobs (threads and MPI ranks, below nothing of ours) <- studies, calibration, diagnosis;
#   calibration, io <- diagnosis;
#   the grainfrac executable (tools/commands) <- case, calibration, studies, diagnosis.
# grainfrac_layer(TARGET FOLDER...): every .cpp of the folders, globbed, so a new file needs no
# edit here.
function(grainfrac_layer target)
  set(patterns)
  foreach(folder ${ARGN})
    list(APPEND patterns ${CMAKE_SOURCE_DIR}/${folder}/*.cpp)
  endforeach()
  file(GLOB sources CONFIGURE_DEPENDS ${patterns})
  add_library(${target} STATIC ${sources})
  target_include_directories(${target} PUBLIC ${CMAKE_SOURCE_DIR})
endfunction()

grainfrac_layer(grainfrac_engine ecs kernels)        # the world and the step
target_link_libraries(grainfrac_engine PUBLIC TBB::tbb hwy::hwy)
grainfrac_layer(grainfrac_scenes scenes)             # scene files, specimen builders, genesis
target_link_libraries(grainfrac_scenes PUBLIC grainfrac_engine
  PRIVATE OpenVDB::openvdb tomlplusplus::tomlplusplus)
grainfrac_layer(grainfrac_lab tools/lab)             # compression protocol and its analysis
target_link_libraries(grainfrac_lab PUBLIC grainfrac_scenes PRIVATE Eigen3::Eigen)
grainfrac_layer(grainfrac_io tools/io)               # summary record, tables, VTK, plots
target_link_libraries(grainfrac_io PUBLIC grainfrac_lab nlohmann_json::nlohmann_json)
grainfrac_layer(grainfrac_case tools/case)           # one scene end to end into its folder
target_link_libraries(grainfrac_case PUBLIC grainfrac_io)
grainfrac_layer(grainfrac_calibration tools/calibration)  # micro-parameters from measured data
target_link_libraries(grainfrac_calibration PUBLIC grainfrac_lab nlohmann_json::nlohmann_json
  PRIVATE grainfrac_io grainfrac_jobs Eigen3::Eigen tomlplusplus::tomlplusplus)
grainfrac_layer(grainfrac_jobs tools/jobs)           # independent jobs over threads and MPI ranks
target_link_libraries(grainfrac_jobs PUBLIC TBB::tbb)
if(GRAINFRAC_WITH_MPI)
  target_sources(grainfrac_jobs PRIVATE ${CMAKE_SOURCE_DIR}/tools/jobs/mpi/ranks_mpi.cpp)
  target_link_libraries(grainfrac_jobs PRIVATE MPI::MPI_CXX)
else()
  target_sources(grainfrac_jobs PRIVATE ${CMAKE_SOURCE_DIR}/tools/jobs/serial/ranks_serial.cpp)
endif()
grainfrac_layer(grainfrac_studies tools/studies)     # parameter sweeps over seeds
target_link_libraries(grainfrac_studies PUBLIC grainfrac_io grainfrac_jobs PRIVATE tomlplusplus::tomlplusplus)
grainfrac_layer(grainfrac_diagnosis tools/diagnosis)  # measured data set -> the cause of a discrepancy
target_link_libraries(grainfrac_diagnosis PUBLIC grainfrac_calibration grainfrac_io
  PRIVATE grainfrac_jobs Eigen3::Eigen tomlplusplus::tomlplusplus)
grainfrac_precompile(grainfrac_engine)
grainfrac_skip_precompiled(tools/calibration/calibration_cache.cpp tools/calibration/calibration_targets.cpp
  tools/calibration/measured_data.cpp tests/test_calibration.cpp tests/test_curve_target.cpp tests/test_diagnosis.cpp
  tests/test_joint_planes.cpp)

file(GLOB GRAINFRAC_COMMAND_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tools/commands/*.cpp)
add_executable(grainfrac ${CMAKE_SOURCE_DIR}/tools/grainfrac_main.cpp ${GRAINFRAC_COMMAND_SOURCES})
target_link_libraries(grainfrac PRIVATE grainfrac_case grainfrac_calibration grainfrac_studies grainfrac_diagnosis
  CLI11::CLI11)
grainfrac_reuse_precompiled(grainfrac_scenes grainfrac_lab grainfrac_io grainfrac_case grainfrac_calibration
  grainfrac_studies grainfrac_diagnosis grainfrac)

enable_testing()
if(GRAINFRAC_TEST_FILES)
  list(TRANSFORM GRAINFRAC_TEST_FILES PREPEND ${CMAKE_SOURCE_DIR}/tests/ OUTPUT_VARIABLE GRAINFRAC_TEST_SOURCES)
else()
  file(GLOB GRAINFRAC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
endif()
add_executable(grainfrac_tests ${GRAINFRAC_TEST_SOURCES})
target_link_libraries(grainfrac_tests PRIVATE ${GRAINFRAC_TEST_LAYERS} Catch2::Catch2)
target_compile_definitions(grainfrac_tests PRIVATE GRAINFRAC_BINARY="$<TARGET_FILE:grainfrac>")
grainfrac_precompile(grainfrac_tests <catch2/catch.hpp>)
# The sanitizer presets compile the layers and the executable as unity files (CMAKE_UNITY_BUILD:
# eight sources a compile, each header parsed once for them; README "Reliability": the CPU it
# saves). The tests stay one file a compile: their helpers share names from file to file (scratch,
# kR), each in its own anonymous namespace, which a unity file would make one namespace.
set_target_properties(grainfrac_tests PROPERTIES UNITY_BUILD OFF)
# The runner defines CATCH_CONFIG_RUNNER before it includes Catch2, which the header must see.
set_source_files_properties(${CMAKE_SOURCE_DIR}/tests/test_main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
if(grainfrac_case IN_LIST GRAINFRAC_TEST_LAYERS)
  add_dependencies(grainfrac_tests grainfrac)  # the command-line cases run the executable
endif()
include(Catch)
# --warn NoTests: an entry whose name matches no Catch2 case (a name that ctest split at a ';')
# exits 2 and fails, instead of printing "No tests ran" and counting as passed. The label lets
# tools/test.sh check that ctest has exactly one entry per Catch2 case.
set(test_spec)
if(GRAINFRAC_TEST_SPEC)
  set(test_spec TEST_SPEC "${GRAINFRAC_TEST_SPEC}")
endif()
catch_discover_tests(grainfrac_tests ${test_spec} EXTRA_ARGS --warn NoTests PROPERTIES LABELS catch2)
if(GRAINFRAC_WITH_MPI)
  # The lattice study under mpirun (2 ranks, 3 oversubscribed, more ranks than cases, a failing
  # case): the same result files as the local run (tests/mpi/study_ranks.sh).
  add_test(NAME mpi_study_ranks
    COMMAND bash ${CMAKE_SOURCE_DIR}/tests/mpi/study_ranks.sh $<TARGET_FILE:grainfrac> ${MPIEXEC_EXECUTABLE})
  # COST: ctest starts it first (its 75 s, one launch after another, overlap the Catch2 cases
  # instead of running alone at the end of a parallel ctest).
  set_tests_properties(mpi_study_ranks PROPERTIES LABELS mpi COST 1000)
  if(GRAINFRAC_SANITIZE MATCHES "address")
    # OpenMPI leaves its MPI_Init allocations to the exit, from plugins it has unloaded by then,
    # so LeakSanitizer can neither name nor suppress them: leak checking off for this entry only
    # (ASan and UBSan stay on; a leak of ours shows in the single-process cases).
    set_tests_properties(mpi_study_ranks PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
endif()

if(GRAINFRAC_FUZZ)
  # One libFuzzer executable per tests/fuzz/fuzz_*.cpp (tools/test.sh runs each for a bounded time
  # on its seed corpus tests/fuzz/corpus/<name>/).
  file(GLOB GRAINFRAC_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/fuzz/fuzz_*.cpp)
  foreach(src ${GRAINFRAC_FUZZ_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE grainfrac_calibration)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

if(GRAINFRAC_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB GRAINFRAC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${GRAINFRAC_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE grainfrac_scenes benchmark::benchmark)
  endforeach()
  # Smoke tests: the benchmarks run and print their figures (they are not timed here).
  add_test(NAME bench_throughput_runs
    COMMAND grainfrac_throughput --case fcc500 --threads 1 --threads 2 --steps 50)
  set_tests_properties(bench_throughput_runs PROPERTIES PASS_REGULAR_EXPRESSION "fcc500 +2 ")
  add_test(NAME bench_kernels_run
    COMMAND bench_kernels --benchmark_filter=BM_Integrate/1 --benchmark_min_time=0.01)
  set_tests_properties(bench_kernels_run PROPERTIES PASS_REGULAR_EXPRESSION "ns/item=")
endif()

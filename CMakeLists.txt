cmake_minimum_required(VERSION 3.18)
project(wetgran LANGUAGES C CXX VERSION 0.1.0)

# Cohesion styles for the packaged LIGGGHTS 3.8 (Debian's liggghts + libliggghts-dev),
# compiled into a drop-in `liggghts` executable without patching or rebuilding LIGGGHTS.

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 11)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
# Our template instantiations stay private to the executable: none of them may interpose on the
# library's own copies of the same inline functions.
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

find_package(MPI REQUIRED COMPONENTS CXX)
find_path(LIGGGHTS_INCLUDE_DIR contact_models.h PATH_SUFFIXES liggghts
          DOC "directory with LIGGGHTS' headers (libliggghts-dev)")
find_library(LIGGGHTS_LIBRARY NAMES liggghts DOC "libliggghts.so (libliggghts-dev)")
if(NOT LIGGGHTS_INCLUDE_DIR OR NOT LIGGGHTS_LIBRARY)
    message(FATAL_ERROR "LIGGGHTS not found: apt-get install liggghts libliggghts-dev")
endif()
get_filename_component(LIGGGHTS_LIBRARY_REAL "${LIGGGHTS_LIBRARY}" REALPATH)

include(cmake/LiggghtsStyles.cmake)
set(WETGRAN_GENERATED_DIR "${CMAKE_BINARY_DIR}/generated")
liggghts_generate_styles(
    LIGGGHTS_INCLUDE_DIR "${LIGGGHTS_INCLUDE_DIR}"
    PLUGIN_DIR "${CMAKE_SOURCE_DIR}/src-plugin"
    OUT_DIR "${WETGRAN_GENERATED_DIR}"
    LIBRARY "${LIGGGHTS_LIBRARY_REAL}")

# Header-only force laws, free of LIGGGHTS (unit-tested on their own).
add_library(wetgran_laws INTERFACE)
target_include_directories(wetgran_laws INTERFACE "${CMAKE_SOURCE_DIR}/src-plugin")

add_executable(liggghts
    src-plugin/main.cpp
    src-plugin/run_time_styles.cpp
    src-plugin/fused/register_fused_pairs.cpp
    src-plugin/integrate/fix_nve_sphere_gravity.cpp
    src-plugin/liquid/compute_liquid_migration.cpp
    src-plugin/liquid/fix_liquid_migration.cpp
    src-plugin/neighlist/fix_neighlist_bonded.cpp
    src-plugin/pair_history_names.cpp
    src-plugin/register_generic.cpp
    src-plugin/register_models.cpp
    src-plugin/register_variants.cpp
    src-plugin/sector/axial_balance.cpp
    src-plugin/sector/comm_sector.cpp
    src-plugin/sector/domain_sector.cpp
    src-plugin/sector/fix_periodic_sector.cpp
    src-plugin/sector/install_sector.cpp
    src-plugin/sector/wall_history_names.cpp
    ${WETGRAN_VARIANT_SOURCES})
target_include_directories(liggghts PRIVATE
    "${WETGRAN_GENERATED_DIR}" "${CMAKE_SOURCE_DIR}/src-plugin")
# SYSTEM: LIGGGHTS' own headers are not ours to warn about.
target_include_directories(liggghts SYSTEM PRIVATE "${LIGGGHTS_INCLUDE_DIR}")
target_link_libraries(liggghts PRIVATE wetgran_laws "${LIGGGHTS_LIBRARY}" MPI::MPI_CXX)
target_compile_options(liggghts PRIVATE -Wall -Wno-unused-variable -Wno-unused-but-set-variable -Wno-maybe-uninitialized)
# The fused pair loop, compiled for this machine's vector units: without contraction into FMA
# (-ffp-contract=off) every operation rounds as in LIGGGHTS' own loop, so the trajectory stays
# the same to the bit (tests/decks/test_fused_loop.py); no errno from sqrt (-fno-math-errno);
# line tables (-g, no change to the code) so that `perf annotate -l` points at its source lines.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native WETGRAN_HAS_MARCH_NATIVE)  # also for the cg kernel below
set_source_files_properties(src-plugin/fused/register_fused_pairs.cpp PROPERTIES COMPILE_OPTIONS
    "-ffp-contract=off;-fno-math-errno;-g;$<$<BOOL:${WETGRAN_HAS_MARCH_NATIVE}>:-march=native>")
# The integrator with gravity: no contraction into FMA either (fix gravity's and nve/sphere's
# operations round as in the library; doc/fix_nve_sphere_gravity.md).
set_source_files_properties(src-plugin/integrate/fix_nve_sphere_gravity.cpp PROPERTIES COMPILE_OPTIONS
    "-ffp-contract=off")
install(TARGETS liggghts RUNTIME DESTINATION bin)

# The interpreter that imports numpy, pandas and pytest: Debian's /usr/bin/python3 first
# (a pyenv python3 on PATH does not see Debian's python3-* packages).
set(_candidates /usr/bin/python3)
find_program(_path_python NAMES python3)
list(APPEND _candidates ${_path_python})
set(WETGRAN_PYTHON "" CACHE FILEPATH "Python 3 with numpy, pandas, matplotlib and pytest")
if(NOT WETGRAN_PYTHON)
    foreach(candidate IN LISTS _candidates)
        execute_process(COMMAND ${candidate} -c "import numpy, pandas, matplotlib, pytest"
                        RESULT_VARIABLE bad OUTPUT_QUIET ERROR_QUIET)
        if(bad EQUAL 0)
            set(WETGRAN_PYTHON "${candidate}" CACHE FILEPATH "" FORCE)
            break()
        endif()
    endforeach()
endif()
if(NOT WETGRAN_PYTHON)
    message(FATAL_ERROR "no python3 imports numpy, pandas, matplotlib and pytest: "
                        "apt-get install python3-numpy python3-pandas python3-matplotlib python3-pytest")
endif()
message(STATUS "postproc and the deck tests use ${WETGRAN_PYTHON}")


# postproc's compiled deposition kernel, a Python extension for that interpreter (pybind11-dev),
# put in build/postproc/ where postproc/kernel.py looks for it.
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE "${WETGRAN_PYTHON}")
find_package(pybind11 CONFIG)
if(NOT pybind11_FOUND)
    message(FATAL_ERROR "pybind11 not found: apt-get install pybind11-dev python3-dev")
endif()
pybind11_add_module(_cg_kernel postproc/kernel/cg_kernel.cpp)
# Built where it runs (scripts/setup.sh on each machine), so it may use that machine's
# instructions: inline floor/sqrt and FMA make it ~2x faster than the x86-64 baseline.
target_compile_options(_cg_kernel PRIVATE -O3 -fno-math-errno -Wall $<$<BOOL:${WETGRAN_HAS_MARCH_NATIVE}>:-march=native>)
set_target_properties(_cg_kernel PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/postproc")

include(CTest)
if(BUILD_TESTING)
    add_subdirectory(tests)
endif()

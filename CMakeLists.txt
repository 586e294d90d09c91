# USER-SDPD superbuild: LAMMPS built from source with the package compiled in,
# the stand-alone plugin, and the test suite.
cmake_minimum_required(VERSION 3.16)
project(usersdpd CXX C)

set(SDPD_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(SDPD_PACKAGE_DIR ${SDPD_DIR}/src/USER-SDPD)

# ---- where LAMMPS comes from ------------------------------------------------
set(SDPD_LAMMPS_CACHE "/var/cache/sdpd-lammps" CACHE PATH
    "Folder where tools/setup unpacks Debian's LAMMPS source package")
set(LAMMPS_SOURCE_DIR "${SDPD_LAMMPS_CACHE}/lammps-4Feb2025" CACHE PATH
    "LAMMPS source tree to build against (top folder, containing cmake/ and src/)")
if(NOT EXISTS ${LAMMPS_SOURCE_DIR}/cmake/CMakeLists.txt)
  message(FATAL_ERROR "USER-SDPD: no LAMMPS tree at LAMMPS_SOURCE_DIR=${LAMMPS_SOURCE_DIR}. "
          "Run tools/setup (fetches Debian's lammps source package) or pass -DLAMMPS_SOURCE_DIR=<tree>.")
endif()
message(STATUS "USER-SDPD: building against LAMMPS in ${LAMMPS_SOURCE_DIR}")

# ---- LAMMPS configuration ----------------------------------------------------
set(BUILD_MPI ON CACHE BOOL "" FORCE)
set(FFT FFTW3 CACHE STRING "" FORCE)
set(LAMMPS_EXCEPTIONS ON CACHE BOOL "")
set(BUILD_SHARED_LIBS OFF CACHE BOOL "")
# packages our styles use, and the ones the side-by-side benchmarks compare against
foreach(pkg RIGID MOLECULE PLUGIN DPD-SMOOTH SPH COLLOID RHEO BPM)
  set(PKG_${pkg} ON CACHE BOOL "" FORCE)
endforeach()
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM} CACHE STRING "")
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM} CACHE STRING "")
endif()

# AddressSanitizer + UndefinedBehaviorSanitizer on the package and its tests;
# the LAMMPS core stays uninstrumented (and so comes from ccache).
option(SDPD_SANITIZE "Instrument USER-SDPD and its tests with ASan + UBSan" OFF)
set(SDPD_SANITIZE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)

# Our styles are registered with LAMMPS's style-header generator right after
# LAMMPS's project() call, so the generated style_*.h headers list them.
file(GLOB SDPD_SOURCES CONFIGURE_DEPENDS ${SDPD_PACKAGE_DIR}/[^.]*.cpp)
list(FILTER SDPD_SOURCES EXCLUDE REGEX "sdpdplugin\\.cpp$")
set(CMAKE_PROJECT_lammps_INCLUDE ${SDPD_DIR}/cmake/register-user-sdpd.cmake)

add_subdirectory(${LAMMPS_SOURCE_DIR}/cmake lammps)

target_sources(lammps PRIVATE ${SDPD_SOURCES})
# the density pass's kernel batch (sdpd_kernel_batch.h) vectorises only without
# errno and trap semantics; neither flag changes a floating-point result
set(SDPD_SOURCE_FLAGS -fno-math-errno -fno-trapping-math)
if(SDPD_SANITIZE)
  list(APPEND SDPD_SOURCE_FLAGS ${SDPD_SANITIZE_FLAGS})
  target_link_options(lmp PRIVATE -fsanitize=address,undefined)
endif()
set_source_files_properties(${SDPD_SOURCES} TARGET_DIRECTORY lammps
                            PROPERTIES COMPILE_OPTIONS "${SDPD_SOURCE_FLAGS}")
target_include_directories(lammps PRIVATE ${SDPD_PACKAGE_DIR})
# LAMMPS 4Feb2025 finds Debian's LAPACK for RHEO but does not link it (it only
# does so for ELECTRODE/ML-POD); the bundled linalg is absent from Debian's source.
find_package(LAPACK)
if(LAPACK_FOUND)
  target_link_libraries(lammps PRIVATE ${LAPACK_LIBRARIES})
endif()
# compute hydrocluster's structure factor uses FFTW3 directly (Debian libfftw3-dev)
find_path(SDPD_FFTW3_INCLUDE fftw3.h REQUIRED)
find_library(SDPD_FFTW3_LIBRARY fftw3 REQUIRED)
target_include_directories(lammps PRIVATE ${SDPD_FFTW3_INCLUDE})
target_link_libraries(lammps PRIVATE ${SDPD_FFTW3_LIBRARY})

# ---- plugin for other LAMMPS builds (plugin load sdpdplugin.so) -------------
set_source_files_properties(${SDPD_SOURCES} PROPERTIES COMPILE_OPTIONS "${SDPD_SOURCE_FLAGS}")
add_library(sdpdplugin MODULE ${SDPD_PACKAGE_DIR}/sdpdplugin.cpp ${SDPD_SOURCES})
target_include_directories(sdpdplugin PRIVATE ${SDPD_PACKAGE_DIR} ${LAMMPS_SOURCE_DIR}/src
                           ${LAMMPS_SOURCE_DIR}/src/RIGID)
target_compile_definitions(sdpdplugin PRIVATE $<TARGET_PROPERTY:lammps,INTERFACE_COMPILE_DEFINITIONS>)
find_package(MPI REQUIRED COMPONENTS CXX)
target_link_libraries(sdpdplugin PRIVATE MPI::MPI_CXX ${SDPD_FFTW3_LIBRARY})
target_include_directories(sdpdplugin PRIVATE ${SDPD_FFTW3_INCLUDE})
set_target_properties(sdpdplugin PROPERTIES PREFIX "" SUFFIX ".so"
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# ---- tests -------------------------------------------------------------------
option(SDPD_TESTS "Build the USER-SDPD test suite" ON)
if(SDPD_TESTS)
  enable_testing()
  add_subdirectory(unittest)
endif()

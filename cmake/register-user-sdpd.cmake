# Included by LAMMPS's cmake/CMakeLists.txt right after its project() call
# (CMAKE_PROJECT_lammps_INCLUDE). Registers the USER-SDPD style headers so that
# LAMMPS's generated style_*.h files include them.
include(${CMAKE_CURRENT_SOURCE_DIR}/Modules/StyleHeaderUtils.cmake)
RegisterStyles(${SDPD_PACKAGE_DIR})

# USER-SDPD test suite (ctest)
find_package(GTest REQUIRED)
include(GoogleTest)

# ---- header-only physics (no LAMMPS) -----------------------------------------
add_executable(test_sdpd_physics test_kernel.cpp test_eos.cpp test_random.cpp test_lubrication.cpp
               test_body_pairs.cpp test_boundary.cpp test_isotropy.cpp test_fluid_fraction.cpp test_units.cpp)
target_include_directories(test_sdpd_physics PRIVATE ${SDPD_PACKAGE_DIR})
target_link_libraries(test_sdpd_physics PRIVATE GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_sdpd_physics TEST_PREFIX "physics:")
if(SDPD_SANITIZE)
  target_compile_options(test_sdpd_physics PRIVATE ${SDPD_SANITIZE_FLAGS})
  target_link_options(test_sdpd_physics PRIVATE -fsanitize=address,undefined)
endif()

# ---- LAMMPS's force-style harness (unittest/force-styles of the LAMMPS tree),
#      built against Debian's GoogleTest and libyaml ------------------------------
list(APPEND CMAKE_MODULE_PATH ${LAMMPS_SOURCE_DIR}/cmake/Modules)
find_package(YAML REQUIRED)
set(HARNESS_DIR ${LAMMPS_SOURCE_DIR}/unittest/force-styles)
set(SDPD_HARNESS_INPUTS ${CMAKE_CURRENT_SOURCE_DIR}/force-styles)
# yaml_writer.cpp and error_stats.cpp are in force-styles/ up to LAMMPS 4Feb2025, in unittest/ later
set(HARNESS_SHARED_SOURCES)
foreach(src yaml_writer.cpp error_stats.cpp)
  if(EXISTS ${HARNESS_DIR}/${src})
    list(APPEND HARNESS_SHARED_SOURCES ${HARNESS_DIR}/${src})
  else()
    list(APPEND HARNESS_SHARED_SOURCES ${LAMMPS_SOURCE_DIR}/unittest/${src})
  endif()
endforeach()
add_library(sdpd_style_tests STATIC ${HARNESS_SHARED_SOURCES}
            ${HARNESS_DIR}/test_config_reader.cpp ${HARNESS_DIR}/test_main.cpp)
target_compile_definitions(sdpd_style_tests PRIVATE TEST_INPUT_FOLDER=${SDPD_HARNESS_INPUTS})
target_include_directories(sdpd_style_tests PUBLIC ${HARNESS_DIR} ${LAMMPS_SOURCE_DIR}/src
                           ${LAMMPS_SOURCE_DIR}/unittest ${YAML_INCLUDE_DIRS})
target_link_libraries(sdpd_style_tests PUBLIC GTest::gmock GTest::gtest lammps ${YAML_LIBRARIES})

add_executable(test_pair_style ${HARNESS_DIR}/test_pair_style.cpp)
target_link_libraries(test_pair_style PRIVATE sdpd_style_tests)
add_executable(test_fix_timestep ${HARNESS_DIR}/test_fix_timestep.cpp)
target_link_libraries(test_fix_timestep PRIVATE sdpd_style_tests)
if(SDPD_SANITIZE)
  target_link_options(test_pair_style PRIVATE -fsanitize=address,undefined)
  target_link_options(test_fix_timestep PRIVATE -fsanitize=address,undefined)
endif()

file(GLOB SDPD_PAIR_YAML CONFIGURE_DEPENDS ${SDPD_HARNESS_INPUTS}/*-pair-*.yaml)
foreach(yaml ${SDPD_PAIR_YAML})
  get_filename_component(name ${yaml} NAME_WE)
  add_test(NAME harness:${name} COMMAND test_pair_style ${yaml}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
file(GLOB SDPD_FIX_YAML CONFIGURE_DEPENDS ${SDPD_HARNESS_INPUTS}/fix-timestep-*.yaml)
foreach(yaml ${SDPD_FIX_YAML})
  get_filename_component(name ${yaml} NAME_WE)
  add_test(NAME harness:${name} COMMAND test_fix_timestep ${yaml}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()

# ---- error messages for bad input (each must be a clear LAMMPS ERROR) -----------
set(INPUTS ${CMAKE_CURRENT_SOURCE_DIR}/inputs)
# the Lees-Edwards input of validation case bulk_einstein, also used by the tests
set(LEES_EDWARDS ${SDPD_DIR}/examples/validation/bulk_einstein/in.lees_edwards)
function(sdpd_error_test name pair coeff regex)
  set(extra ${ARGN})
  add_test(NAME error:${name}
           COMMAND lmp -log none -echo none -in ${INPUTS}/in.fluid-base
                   -var pair "${pair}" -var coeff "${coeff}" ${extra})
  set_tests_properties(error:${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
sdpd_error_test(viscosity "sdpd/quintic 0 -1 5" "1 1 1 10 0.3"
                "ERROR: Pair style sdpd/quintic: viscosity must be > 0, got -1")
sdpd_error_test(temperature "sdpd/quintic -2 1 5" "1 1 1 10 0.3"
                "ERROR: Pair style sdpd/quintic: temperature must be >= 0, got -2")
sdpd_error_test(seed "sdpd/quintic 0 1 0" "1 1 1 10 0.3"
                "ERROR: Pair style sdpd/quintic: seed must be > 0, got 0")
sdpd_error_test(form "sdpd/quintic 0 1 5 viscous C" "1 1 1 10 0.3"
                "ERROR: Pair style sdpd/quintic: viscous must be A or B, got C")
sdpd_error_test(extrapolate "sdpd/quintic 0 1 5 extrapolate tangent" "1 1 1 10 0.3"
                "ERROR: Pair style sdpd/quintic: extrapolate must be rigid or surface, got tangent")
sdpd_error_test(boundary-pressure "sdpd/quintic 0 1 5 boundary_pressure dirichlet" "1 1 1 10 0.3"
                "ERROR: Pair style sdpd/quintic: boundary_pressure must be neumann or hamiltonian, got dirichlet")
sdpd_error_test(isotropic-form "sdpd/quintic 0 1 5 viscous A isotropic yes" "1 1 1 10 0.3"
                "ERROR: Pair style sdpd/quintic: isotropic yes needs viscous B")
sdpd_error_test(isotropic-3d "sdpd/quintic 0 1 5 isotropic yes" "1 1 1 10 0.3"
                "ERROR: Pair style sdpd/quintic: isotropic yes is implemented for 2d only" -var dim 3)
sdpd_error_test(keyword "sdpd/quintic 0 1 5 foo 1" "1 1 1 10 0.3"
                "ERROR: Pair style sdpd/quintic: unknown keyword foo")
sdpd_error_test(rho0 "sdpd/quintic 0 1 5" "1 1 0 10 0.3"
                "ERROR: Pair style sdpd/quintic: rho0 must be > 0, got 0")
sdpd_error_test(soundspeed "sdpd/quintic 0 1 5" "1 1 1 -3 0.3"
                "ERROR: Pair style sdpd/quintic: sound speed must be > 0, got -3")
sdpd_error_test(cutoff "sdpd/quintic 0 1 5" "1 1 1 10 0"
                "ERROR: Pair style sdpd/quintic: cutoff must be > 0, got 0")
sdpd_error_test(ncoeff "sdpd/quintic 0 1 5" "1 1 1 10"
                "ERROR: Pair style sdpd/quintic: pair_coeff needs I J rho0 c rc, got 4 arguments")
sdpd_error_test(ghostvel "sdpd/quintic 0 1 5" "1 1 1 10 0.3"
                "ERROR: Pair style sdpd/quintic needs ghost atom velocities: use comm_modify vel yes"
                -var ghostvel no)
# physically dubious: time step above the viscous and sound limits gives warnings
sdpd_error_test(dt-warning "sdpd/quintic 0 1 5" "1 1 1 10 0.3"
                "WARNING: Pair style sdpd/quintic: timestep 0.5 exceeds the viscous limit.*WARNING: Pair style sdpd/quintic: timestep 0.5 exceeds the sound"
                -var dt 0.5)

# liquid presets (pair_style sdpd/quintic liquid FILE NAME seed, potentials/liquids.sdpd)
set(LIQUIDS ${SDPD_DIR}/potentials/liquids.sdpd)
sdpd_error_test(liquid-units "sdpd/quintic liquid ${LIQUIDS} water-25C 5" "1 1 liquid 10 0.3"
                "ERROR: Pair style sdpd/quintic: liquid presets need units si, cgs, micro or nano, not lj")
sdpd_error_test(liquid-name "sdpd/quintic liquid ${LIQUIDS} water-26C 5" "1 1 liquid 10 0.3"
                "ERROR.*: Pair style sdpd/quintic: liquid water-26C is not in .*liquids.sdpd \\(it has: water-10C"
                -var units micro)
sdpd_error_test(liquid-file "sdpd/quintic liquid no-such.sdpd water-25C 5" "1 1 liquid 10 0.3"
                "ERROR.*: Pair style sdpd/quintic: cannot open liquid file no-such.sdpd" -var units micro)
sdpd_error_test(liquid-file-units "sdpd/quintic liquid ${INPUTS}/liquids-lj-units.sdpd water-25C 5" "1 1 liquid 10 0.3"
                "ERROR.*: Pair style sdpd/quintic: liquid file .*liquids-lj-units.sdpd must say UNITS: si in its first line, not 'lj'"
                -var units micro)
sdpd_error_test(liquid-file-line "sdpd/quintic liquid ${INPUTS}/liquids-short-line.sdpd water-25C 5" "1 1 liquid 10 0.3"
                "ERROR.*: Pair style sdpd/quintic: liquid file .*: needs NAME T rho0 eta per line, got: water-25C 298.15 997.0"
                -var units micro)
sdpd_error_test(liquid-coeff "sdpd/quintic 0 1 5" "1 1 liquid 10 0.3"
                "ERROR: Pair style sdpd/quintic: pair_coeff rho0 liquid needs pair_style sdpd/quintic liquid")
sdpd_error_test(liquid-temperature "sdpd/quintic 0 1 5 temperature 3" "1 1 1 10 0.3"
                "ERROR: Pair style sdpd/quintic: temperature is a keyword of liquid presets only")
# the values in the run's units: water at 25 C is 0.997 g/cm^3 and 0.0089 P in cgs, glycerol at
# 20 C 1.261 pg/um^3 and 1410 pg/(um us) in micro units, there found through LAMMPS_POTENTIALS
function(sdpd_liquid_test name units pair regex)
  add_test(NAME pair:liquid-${name}
           COMMAND lmp -log none -echo none -in ${INPUTS}/in.fluid-base -var units ${units}
                   -var pair "sdpd/quintic liquid ${pair}" -var coeff "1 1 liquid 10 0.3")
  set_tests_properties(pair:liquid-${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}.*Loop time"
                       FAIL_REGULAR_EXPRESSION "ERROR" ENVIRONMENT "LAMMPS_POTENTIALS=${SDPD_DIR}/potentials")
endfunction()
sdpd_liquid_test(cgs cgs "${LIQUIDS} water-25C 5"
                 "liquid water-25C from .*: T = 298.15 K, rho0 = 0.997, eta = 0.0089 \\(cgs units\\)")
sdpd_liquid_test(micro micro "liquids.sdpd glycerol-20C 5 temperature 0"
                 "liquid glycerol-20C from liquids.sdpd: T = 0 K, rho0 = 1.261, eta = 1410 \\(micro units\\)")
add_test(NAME pair:liquid-preset
         COMMAND lmp -log none -echo none -in ${INPUTS}/in.liquid-preset -var file ${LIQUIDS})
set_tests_properties(pair:liquid-preset PROPERTIES
  PASS_REGULAR_EXPRESSION "liquid preset: mean temperature .* PASS" FAIL_REGULAR_EXPRESSION "FAIL|ERROR")

# examples/water_couette: water-25C in micro units, the wall stress against eta gammadot in Pa
add_test(NAME example:water_couette
         COMMAND lmp -log none -echo none -in ${SDPD_DIR}/examples/water_couette/in.water_couette
                 -var liquids ${LIQUIDS})
set_tests_properties(example:water_couette PROPERTIES
  PASS_REGULAR_EXPRESSION "water_couette: wall shear stress .* PASS" FAIL_REGULAR_EXPRESSION "FAIL|ERROR")

# examples/bulk_shear: Lees-Edwards shear of its 24 disks for 0.05 strain units (it runs and reports)
add_test(NAME example:bulk_shear
         COMMAND lmp -log none -echo none -in ${SDPD_DIR}/examples/bulk_shear/in.bulk_shear
                 -var data ${SDPD_DIR}/examples/bulk_shear/data.bulk -var nstrain 0.05 -var skip 0.02)
set_tests_properties(example:bulk_shear PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PASS_REGULAR_EXPRESSION "bulk_shear: phi 0.3, relative viscosity [0-9.]+ over strain 0.02 to 0.05"
  FAIL_REGULAR_EXPRESSION "ERROR")

# ---- plugin: load sdpdplugin.so into lmp and run ------------------------------
add_test(NAME plugin:load
         COMMAND lmp -log none -echo none -in ${INPUTS}/in.plugin -var plugin $<TARGET_FILE:sdpdplugin>
                 -var input_dir ${INPUTS} -var pair "sdpd/quintic 0 1 5" -var coeff "1 1 1 10 0.3"
                 -var dt 0.0001 -var nrun 10)
set_tests_properties(plugin:load PROPERTIES
  PASS_REGULAR_EXPRESSION "pair style plugin sdpd/quintic.*Loop time"
  FAIL_REGULAR_EXPRESSION "ERROR")

# ---- validation, quick forms (tools/validate --quick CASE) ----------------------
# one test per case of tools/validate's CASES list, read from it so that no case
# is left out (reconfigured when the file changes)
file(READ ${SDPD_DIR}/tools/validate _validate_source)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SDPD_DIR}/tools/validate)
string(REGEX MATCH "CASES = \\[[^]]*\\]" _cases_block "${_validate_source}")
string(REGEX MATCHALL "\"[a-z0-9_]+\"" _quoted_cases "${_cases_block}")
string(REPLACE "\"" "" VALIDATION_CASES "${_quoted_cases}")
if(NOT VALIDATION_CASES)
  message(FATAL_ERROR "USER-SDPD: no CASES = [...] list found in ${SDPD_DIR}/tools/validate")
endif()
foreach(case ${VALIDATION_CASES})
  add_test(NAME validate-quick:${case}
           COMMAND /usr/bin/python3 ${SDPD_DIR}/tools/validate --quick ${case}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/validate-quick)
  set_tests_properties(validate-quick:${case} PROPERTIES ENVIRONMENT "SDPD_LMP=$<TARGET_FILE:lmp>"
                       FAIL_REGULAR_EXPRESSION "FAIL|ERROR")
endforeach()

# ---- legacy make: Install.sh copies the package files into src/ and removes them
add_test(NAME legacy:install-sh
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_install_sh.sh ${SDPD_PACKAGE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/legacy-make)

# ---- fix rigid/noslip-boundary: bad input and dubious setups -----------------------
function(sdpd_fix_error_test name fixargs regex)
  add_test(NAME error:fix-${name}
           COMMAND lmp -log none -echo none -in ${INPUTS}/in.walls-base -var fixargs "${fixargs}" ${ARGN})
  set_tests_properties(error:fix-${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
sdpd_fix_error_test(noshape "molecule wall 1 plane 0 1 0 0"
  "ERROR: Fix rigid/noslip-boundary: give the shape of the suspended bodies")
# a tilted (triclinic) box runs; in Lees-Edwards shear the solids must be in fix deform's group
sdpd_fix_error_test(triclinic "molecule wall 1 plane 0 1 0 0 wall 2 plane 0 -1 0 -1"
  "Loop time" -var triclinic yes)
add_test(NAME error:fix-deform-group
         COMMAND lmp -log none -echo none -in ${LEES_EDWARDS} -var nrun 10
                 -var data ${INPUTS}/data.two-disks -var deformgroup fluid)
set_tests_properties(error:fix-deform-group PROPERTIES PASS_REGULAR_EXPRESSION
  "ERROR: Fix rigid/noslip-boundary: with fix deform remap v, the solids' atoms must be in the group of fix deform")
sdpd_fix_error_test(wallbody "molecule wall 3 plane 0 1 0 0 wall 1 plane 0 -1 0 -1"
  "ERROR: Numeric index 3 is out of bounds \\(1-2\\)")
sdpd_fix_error_test(shape "molecule shape cube radius 1 wall 1 plane 0 1 0 0 wall 2 plane 0 -1 0 -1"
  "ERROR: Fix rigid/noslip-boundary: shape must be disk, sphere or general, got cube")
sdpd_fix_error_test(sphere2d "molecule shape sphere radius 1"
  "ERROR: Fix rigid/noslip-boundary: shape sphere needs dimension 3")
sdpd_fix_error_test(normal "molecule wall 1 plane 0 0 0 0 wall 2 plane 0 -1 0 -1"
  "ERROR: Fix rigid/noslip-boundary: wall 1 has a zero normal")
sdpd_fix_error_test(pair "molecule wall 1 plane 0 1 0 0 wall 2 plane 0 -1 0 -1"
  "ERROR: Fix rigid/noslip-boundary needs pair style sdpd/quintic" -var pair "zero 0.3" -var coeff "* *")
sdpd_fix_error_test(inside "molecule wall 1 plane 0 1 0 0 wall 2 plane 0 -1 0 -1"
  "ERROR: Fix rigid/noslip-boundary: fluid atom [0-9]+ lies inside a solid by more than r_c/3" -var fluidgap 0.2)
sdpd_fix_error_test(shallow-inside "molecule wall 1 plane 0 1 0 0 wall 2 plane 0 -1 0 -1"
  "WARNING: Fix rigid/noslip-boundary: [0-9]+ fluid atoms lie inside solids, by at most 0.05 \\(< r_c/3" -var fluidgap 0.1)
sdpd_fix_error_test(thin-layer "molecule wall 1 plane 0 1 0 0 wall 2 plane 0 -1 0 -1"
  "WARNING: Fix rigid/noslip-boundary: boundary layer of body 1 is 0.3 thick, thinner than the cutoff 0.45"
  -var rc 0.45)
# T > 0: the fluid-boundary friction, up to beta_max times a fluid pair's, needs dt below
# the viscous limit 1.25e-3 over beta_max 20
sdpd_fix_error_test(thermal-beta "molecule wall 1 plane 0 1 0 0 wall 2 plane 0 -1 0 -1"
  "WARNING: Pair style sdpd/quintic: timestep 0.0001 exceeds the viscous limit over beta_max at T > 0, 6.25e-05"
  -var pair "sdpd/quintic 1 1 5 beta_max 20")
# T > 0 with the Neumann boundary pressure and c = 300 = 30 thermal speeds sqrt(kB T/m)
# of the fluid (m 0.01): the free solids would heat; hamiltonian and c = 150 (15) do not warn
sdpd_fix_error_test(neumann-heating "molecule wall 1 plane 0 1 0 0 wall 2 plane 0 -1 0 -1"
  "WARNING: Pair style sdpd/quintic: sound speed is 30 thermal speeds of a fluid particle \\(above 20\\) at T > 0"
  -var pair "sdpd/quintic 1 1 5" -var coeff "* * 1 300")
# the same run without the warning: it finishes, and the warning's text must not appear
function(sdpd_fix_no_warning_test name pair coeff)
  sdpd_fix_error_test(${name} "molecule wall 1 plane 0 1 0 0 wall 2 plane 0 -1 0 -1" "Loop time"
                      -var pair "${pair}" -var coeff "${coeff}" ${ARGN})
  set_tests_properties(error:fix-${name} PROPERTIES FAIL_REGULAR_EXPRESSION "thermal speeds|ERROR")
endfunction()
sdpd_fix_no_warning_test(neumann-heating-hamiltonian "sdpd/quintic 1 1 5 boundary_pressure hamiltonian" "* * 1 300")
# the walls' particles, 100 times heavier here, do not count (with them c15 would warn)
sdpd_fix_no_warning_test(neumann-heating-c15 "sdpd/quintic 1 1 5" "* * 1 150" -var wallmass 1.0)

# ---- fix rigid/noslip-boundary: momentum of fluid + disk (full-solid mass) conserved
add_test(NAME fix:disk-momentum COMMAND lmp -log none -echo none -in ${INPUTS}/in.disk-momentum)
set_tests_properties(fix:disk-momentum PROPERTIES PASS_REGULAR_EXPRESSION "disk momentum: PASS"
                     FAIL_REGULAR_EXPRESSION "FAIL|ERROR")

# ---- tools/build_suspension: runs with its snippet, refuses impossible requests
add_test(NAME tools:build-suspension
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_builder.sh ${SDPD_DIR} $<TARGET_FILE:lmp>
                 ${CMAKE_CURRENT_BINARY_DIR}/builder)
set_tests_properties(tools:build-suspension PROPERTIES PASS_REGULAR_EXPRESSION "build_suspension: OK")

# ---- restart: 200 + 200 steps = 200 + write/read_restart + 200 (bodies + fluid, T = 0)
add_test(NAME fix:restart
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.sh $<TARGET_FILE:lmp> ${INPUTS}
                 ${CMAKE_CURRENT_BINARY_DIR}/restart)
set_tests_properties(fix:restart PROPERTIES PASS_REGULAR_EXPRESSION "restart: max difference .* \\(PASS\\)")
# the same with the hamiltonian boundary pressure, which the second part must read from the restart file
add_test(NAME fix:restart-hamiltonian
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.sh $<TARGET_FILE:lmp> ${INPUTS}
                 ${CMAKE_CURRENT_BINARY_DIR}/restart-hamiltonian in.disk-restart -var bpressure hamiltonian)
set_tests_properties(fix:restart-hamiltonian PROPERTIES PASS_REGULAR_EXPRESSION
                     "restart: max difference .* \\(PASS\\)")
# in Lees-Edwards shear with the disk across the top boundary (the box tilt and the
# body velocities of the images come back from the restart file)
add_test(NAME fix:restart-lees-edwards
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.sh $<TARGET_FILE:lmp> ${INPUTS}
                 ${CMAKE_CURRENT_BINARY_DIR}/restart-lees-edwards in.disk-restart -var shear 0.1 -var yd 5.6)
set_tests_properties(fix:restart-lees-edwards PROPERTIES PASS_REGULAR_EXPRESSION
                     "restart: max difference .* \\(PASS\\)")

# ---- fix lubricate/split: bad input, overlaps, sweep count at its maximum -----------
function(sdpd_lub_test name lubargs regex)
  add_test(NAME error:lub-${name}
           COMMAND lmp -log none -echo none -in ${INPUTS}/in.disks-base -var INPUTS ${INPUTS}
                   -var lubargs "${lubargs}" ${ARGN})
  set_tests_properties(error:lub-${name} PROPERTIES PASS_REGULAR_EXPRESSION "${regex}")
endfunction()
sdpd_lub_test(norigid "nosuch" "ERROR: Fix lubricate/split: rigid fix ID nosuch does not exist")
sdpd_lub_test(notrigid "nve" "ERROR: Fix lubricate/split: fix nve is nve, not rigid/noslip-boundary")
sdpd_lub_test(sc "solids sc 1.5" "ERROR: Fix lubricate/split: sc 1.5 is beyond the pair cutoff 0.9")
sdpd_lub_test(sweeps "solids sweeps 3 8"
  "ERROR: Fix lubricate/split: initial sweep count must be a power of 2, got 3")
sdpd_lub_test(sweeps-order "solids sweeps 8 4"
  "ERROR: Fix lubricate/split: maximum sweep count 4 is below the initial one 8")
sdpd_lub_test(keyword "solids foo 1" "ERROR: Fix lubricate/split: unknown keyword foo")
sdpd_lub_test(repulsion "solids repulsion -1 auto"
  "ERROR: Fix lubricate/split: repulsion F0 must be >= 0, got -1")
sdpd_lub_test(gap_tol "solids gap_tol 0" "ERROR: Fix lubricate/split: gap_tol must be > 0, got 0")
sdpd_lub_test(passes "solids passes 0" "ERROR: Fix lubricate/split: passes must be >= 1, got 0")
sdpd_lub_test(kick "solids kick late" "ERROR: Fix lubricate/split: kick must be spread or first, got late")
sdpd_lub_test(sc_tangential "solids tangential yes sc_tangential 0"
  "ERROR: Fix lubricate/split: sc_tangential must be > 0, got 0")
sdpd_lub_test(sc_tangential-cut "solids tangential yes sc_tangential 1.2"
  "ERROR: Fix lubricate/split: sc_tangential 1.2 is beyond the pair cutoff 0.9")
sdpd_lub_test(sc_tangential-alone "solids sc_tangential 0.3"
  "ERROR: Fix lubricate/split: sc_tangential 0.3 needs tangential yes")
# the rigid fix's own setup checks on disks (cell list of the centres)
sdpd_lub_test(rigid-overlap "solids"
  "ERROR: Fix rigid/noslip-boundary: solids 1 and 2 overlap \\(gap -0.1\\)"
  -var shiftx -0.2)
sdpd_lub_test(rigid-inside "solids"
  "ERROR: Fix rigid/noslip-boundary: fluid atom [0-9]+ lies inside a solid by more than r_c/3" -var shifty 0.6)
sdpd_lub_test(overlap "solids" "ERROR: Fix lubricate/split: solids 1 and 2 overlap \\(gap -0.09[0-9]*\\) at step 2"
  -var overlap yes)
sdpd_lub_test(max-sweeps "solids sweeps 2 2 tol 1e-9"
  "WARNING: Fix lubricate/split: 2 sweeps did not reach tol 1e-09 at step 1" -var vapproach 1.0)

add_test(NAME error:lub-tangential-3d COMMAND lmp -log none -echo none -in ${INPUTS}/in.lub-3d-tangential)
set_tests_properties(error:lub-tangential-3d PROPERTIES PASS_REGULAR_EXPRESSION
  "ERROR: Fix lubricate/split: tangential yes is for 2D disks")

# ---- fix lubricate/split tangential yes: the 2D sliding and pumping corrections, momentum
add_test(NAME fix:lub-tangential
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_tangential.sh ${SDPD_DIR} $<TARGET_FILE:lmp>
                 ${INPUTS} ${CMAKE_CURRENT_BINARY_DIR}/lub-tangential)
set_tests_properties(fix:lub-tangential PROPERTIES PASS_REGULAR_EXPRESSION "tangential: .* \\(PASS\\)")

# ---- fix lubricate/split: restart continues exactly (adaptive sweep state included)
add_test(NAME fix:lub-restart
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_restart.sh $<TARGET_FILE:lmp> ${INPUTS}
                 ${CMAKE_CURRENT_BINARY_DIR}/lub-restart in.lub-restart)
set_tests_properties(fix:lub-restart PROPERTIES PASS_REGULAR_EXPRESSION "restart: max difference .* \\(PASS\\)")

# ---- compute hydrocluster: hand-made configurations with known clusters (1 and 4 ranks)
add_test(NAME compute:hydrocluster
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_hydrocluster.py ${SDPD_DIR}
                 $<TARGET_FILE:lmp> ${INPUTS} ${CMAKE_CURRENT_BINARY_DIR}/hydrocluster)
set_tests_properties(compute:hydrocluster PROPERTIES PASS_REGULAR_EXPRESSION "check_hydrocluster: OK")

# a tilting box narrows: the pair search stops when half its width falls below its reach
add_test(NAME error:lub-tilted-width
         COMMAND lmp -log none -echo none -in ${LEES_EDWARDS} -var data ${INPUTS}/data.two-disks
                 -var lub yes -var lubextra "sc 0.7" -var gdot 1.0 -var nrun 400)
string(CONCAT _narrow "ERROR: Fix lubricate/split: two radii plus the interaction range \\(2.7\\) exceed "
       "half the periodic box width 5.39644 in dimension 1 at step 244")
set_tests_properties(error:lub-tilted-width PROPERTIES PASS_REGULAR_EXPRESSION "${_narrow}")

# ---- Lees-Edwards shear (fix deform remap v): invariance under a shift across the
# boundary, a disk crossing it, a lubricated pair across it on 1, 2 and 4 ranks
# (unittest/check_lees_edwards.py; the Einstein viscosity: validate-quick:bulk_einstein)
foreach(mode invariance crossing pair)
  add_test(NAME fix:lees-edwards-${mode}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_lees_edwards.py ${mode} ${SDPD_DIR}
                   $<TARGET_FILE:lmp> ${INPUTS} ${CMAKE_CURRENT_BINARY_DIR}/lees-edwards-${mode})
  set_tests_properties(fix:lees-edwards-${mode} PROPERTIES
                       PASS_REGULAR_EXPRESSION "check_lees_edwards ${mode}: OK" FAIL_REGULAR_EXPRESSION "FAIL")
endforeach()

# ---- compute stress/atom sums to the global virial, lubrication and repulsion included
add_test(NAME fix:stress-atom
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_stress_atom.py ${SDPD_DIR} $<TARGET_FILE:lmp>
                 ${INPUTS} ${CMAKE_CURRENT_BINARY_DIR}/stress-atom)
set_tests_properties(fix:stress-atom PROPERTIES PASS_REGULAR_EXPRESSION "check_stress_atom: OK"
                     FAIL_REGULAR_EXPRESSION "FAIL")

# ---- tools/shear_report and tools/shear_sweep on a tiny run; clear errors on bad input
add_test(NAME tools:shear
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_shear_tools.sh ${SDPD_DIR} $<TARGET_FILE:lmp>
                 ${CMAKE_CURRENT_BINARY_DIR}/shear-tools)
set_tests_properties(tools:shear PROPERTIES PASS_REGULAR_EXPRESSION "shear tools: OK")

# The checks of the Python references in tools/sdpdtools: check_NAME.py takes the
# tools folder and prints "NAME: OK" when all its expectations hold.
function(add_reference_check name)
  add_test(NAME tools:${name}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_${name}.py ${SDPD_DIR}/tools)
  set_tests_properties(tools:${name} PROPERTIES PASS_REGULAR_EXPRESSION "${name}: OK")
endfunction()

# ---- the two-cylinder Stokes reference of validation case M1 (two_disks)
add_reference_check(stokes2d)

# ---- the unsteady Stokes responses of a disk and a sphere (validation case B2: impulse2d, impulse3d)
add_reference_check(unsteady_stokes)

# ---- Jeffrey & Onishi's Y^A, two spheres sliding past each other (validation case B4: slide3d)
add_reference_check(jeffrey_onishi)

# ---- sdpdtools.lammps.run reuses a finished run of the same input and variables
add_test(NAME tools:run_reuse
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_run_reuse.py ${SDPD_DIR}/tools
                 $<TARGET_FILE:lmp> ${CMAKE_CURRENT_BINARY_DIR}/run-reuse)
set_tests_properties(tools:run_reuse PROPERTIES PASS_REGULAR_EXPRESSION "run_reuse: OK")

# ---- two_disks (M1) in parts: stopped by its wall-time limit and continued from restart files
add_test(NAME tools:two_disks_parts
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_two_disks_parts.py ${SDPD_DIR}/tools
                 $<TARGET_FILE:lmp> ${CMAKE_CURRENT_BINARY_DIR}/two-disks-parts)
set_tests_properties(tools:two_disks_parts PROPERTIES PASS_REGULAR_EXPRESSION "two_disks_parts: OK")

# ---- two_disks (M1) reported again from its committed trajectories rewrites them as they are
add_test(NAME tools:two_disks_report
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_two_disks_report.py ${SDPD_DIR}/tools
                 ${CMAKE_CURRENT_BINARY_DIR}/two-disks-report)
set_tests_properties(tools:two_disks_report PROPERTIES PASS_REGULAR_EXPRESSION "two_disks_report: OK")

# ---- tools/validate keeps the notes of a case's summary.txt when it is rerun
add_test(NAME tools:summary_notes
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_summary_notes.py ${SDPD_DIR}/tools
                 ${CMAKE_CURRENT_BINARY_DIR}/summary-notes)
set_tests_properties(tools:summary_notes PROPERTIES PASS_REGULAR_EXPRESSION "summary_notes: OK")

# ---- the confined (channel) Stokes reference of torque2d and jeffery2d
add_reference_check(stokes_channel)

# ---- the periodic-slit point-force reference of wall3d (T3)
add_reference_check(slit_stokes)

# ---- the triply periodic Stokeslet: the point-force estimate of squeeze3d's images (B4)
add_reference_check(periodic_stokes)

# ---- form B's viscosity on a sheared lattice (the reference of channel's wall-stress check)
add_reference_check(lattice_viscosity)

# ---- centre atoms (build_suspension --centers): no effect on the dynamics, on the body centres
add_test(NAME fix:centers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_centers.sh ${SDPD_DIR} $<TARGET_FILE:lmp> ${INPUTS}
                 ${CMAKE_CURRENT_BINARY_DIR}/centers)
set_tests_properties(fix:centers PROPERTIES PASS_REGULAR_EXPRESSION "centers: .* \\(PASS\\)")

# ---- pair sdpd/quintic bb yes: boundary particles of different solids interact
add_test(NAME pair:bb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_bb.sh ${SDPD_DIR} $<TARGET_FILE:lmp> ${INPUTS}
                 ${CMAKE_CURRENT_BINARY_DIR}/bb)
set_tests_properties(pair:bb PROPERTIES PASS_REGULAR_EXPRESSION "bb: .* \\(PASS\\)")

# ---- polydisperse solids (d_radius): lubrication with the reduced radius, momentum
add_test(NAME fix:polydisperse
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_polydisperse.sh ${SDPD_DIR} $<TARGET_FILE:lmp>
                 ${INPUTS} ${CMAKE_CURRENT_BINARY_DIR}/polydisperse)
set_tests_properties(fix:polydisperse PROPERTIES PASS_REGULAR_EXPRESSION "polydisperse: .* \\(PASS\\)")

# ---- shape general: per-particle surface data rotate with the body (1 and 2 ranks)
add_test(NAME fix:general-shape
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_general_shape.sh ${SDPD_DIR} $<TARGET_FILE:lmp>
                 ${INPUTS} ${CMAKE_CURRENT_BINARY_DIR}/general-shape)
set_tests_properties(fix:general-shape PROPERTIES PASS_REGULAR_EXPRESSION "general shape: .* \\(PASS\\)")
# a radius of curvature (7th surface column) below the cutoff
add_test(NAME error:fix-curvature-below-cutoff
         COMMAND bash -c "mkdir -p curvature && cd curvature && ${SDPD_DIR}/tools/build_suspension --dim 2 --box 6 6 --dx 0.1 --rc 0.45 --at 3 3 --curvature -o data.curv > /dev/null && $<TARGET_FILE:lmp> -log none -echo none -in ${INPUTS}/in.general-rotation -var data data.curv -var ncol 7 -var rc 1.2 -var nrun 0"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(error:fix-curvature-below-cutoff PROPERTIES PASS_REGULAR_EXPRESSION
  "WARNING: Fix rigid/noslip-boundary: the smallest radius of curvature of the surfaces, 1, is below the cutoff 1.2")
sdpd_fix_error_test(general-property "molecule shape general d2_nosuch wall 1 plane 0 1 0 0 wall 2 plane 0 -1 0 -1"
  "ERROR: Fix rigid/noslip-boundary: surface property d2_nosuch is not a per-atom floating-point array with 6 or 7 columns")

# ---- pair sdpd/quintic: energy conservation of the inviscid fluid, with the
#      hamiltonian and the Neumann boundary pressure
add_test(NAME pair:energy
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_energy.sh ${SDPD_DIR} $<TARGET_FILE:lmp> ${INPUTS}
                 ${CMAKE_CURRENT_BINARY_DIR}/energy)
set_tests_properties(pair:energy PROPERTIES PASS_REGULAR_EXPRESSION "energy: all checks PASS")

# ---- pair sdpd/quintic pb auto: no spurious force between nearly touching solids at rest
add_test(NAME pair:pb-auto
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_pb_auto.sh ${SDPD_DIR} $<TARGET_FILE:lmp> ${INPUTS}
                 ${CMAKE_CURRENT_BINARY_DIR}/pb-auto)
set_tests_properties(pair:pb-auto PROPERTIES PASS_REGULAR_EXPRESSION "pb-auto: .* \\(PASS\\)")

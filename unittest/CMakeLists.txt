# USER-SDPD test suite (ctest)
find_package(GTest REQUIRED)
include(GoogleTest)

# ---- header-only physics (no LAMMPS) -----------------------------------------
add_executable(test_sdpd_physics test_kernel.cpp test_eos.cpp test_random.cpp)
target_include_directories(test_sdpd_physics PRIVATE ${SDPD_PACKAGE_DIR})
target_link_libraries(test_sdpd_physics PRIVATE GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_sdpd_physics TEST_PREFIX "physics:")

include(GoogleTest)
# tests/<area>/*.cpp -> test_<area>, linked to that area's library, label `unit`.
function(cytosol_tests area)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(srcs)
    add_executable(test_${area} ${srcs})
    target_link_libraries(test_${area} PRIVATE ${ARGN} GTest::gtest_main)
    gtest_discover_tests(test_${area} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

cytosol_tests(units cytosol_units)
cytosol_tests(fluid cytosol_fluid cytosol_units)
cytosol_tests(mesh cytosol_mesh)
cytosol_tests(membrane cytosol_membrane)
cytosol_tests(particles cytosol_particles)
cytosol_tests(confinement cytosol_confinement)
cytosol_tests(coupling cytosol_coupling cytosol_membrane cytosol_mesh cytosol_units)
cytosol_tests(scene cytosol_scene)
cytosol_tests(harness cytosol_harness)
# A new effect and a new protocol, registered by the test (kept apart: the registries grow).
cytosol_tests(extending cytosol_harness)

# Hard cases and nothing lost (issue 8), label `stability`: the kill-and-resume tests run
# the cytosol program itself.
file(GLOB stability_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/stability/*.cpp)
add_executable(test_stability ${stability_srcs})
target_link_libraries(test_stability PRIVATE cytosol_harness GTest::gtest_main)
target_compile_definitions(test_stability PRIVATE CYTOSOL_EXE="$<TARGET_FILE:cytosol>")
add_dependencies(test_stability cytosol)
gtest_discover_tests(test_stability PROPERTIES LABELS stability TIMEOUT 120 DISCOVERY_TIMEOUT 60)

add_subdirectory(reproduction)

# The Python report (label `report`): unit tests on synthetic results, and a
# headless-Chromium check of the rendered page (skipped when Chromium is absent).
add_test(NAME report.unit COMMAND /usr/bin/python3 -m unittest test_report test_regressions test_model_change test_peer
                                  test_plotting
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/tests/report)
add_test(NAME report.browser COMMAND /usr/bin/python3 -m unittest test_browser
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/tests/report)
add_test(NAME report.model_change_cli COMMAND /usr/bin/python3 -m unittest test_model_change_cli
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/tests/report)
set_tests_properties(report.model_change_cli PROPERTIES ENVIRONMENT CYTOSOL=$<TARGET_FILE:cytosol>)
set_tests_properties(report.unit report.browser report.model_change_cli PROPERTIES LABELS report TIMEOUT 300)
set_tests_properties(report.browser PROPERTIES SKIP_REGULAR_EXPRESSION "skipped=")

# Snapshots (issue 34, label `snapshots`): the program's VTK files read back with VTK's readers.
add_test(NAME snapshots.vtk COMMAND /usr/bin/python3 -m unittest test_snapshots
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}/tests/snapshots)
set_tests_properties(snapshots.vtk PROPERTIES ENVIRONMENT CYTOSOL=$<TARGET_FILE:cytosol>
                     LABELS snapshots TIMEOUT 600 RUN_SERIAL TRUE)

# The cluster path (issue 31, label `cluster`): a one-node Slurm on this machine runs a tier as a
# job array, merges it and requeues a task mid-point (tests/cluster/test_slurm.sh; it installs
# Slurm if missing; CYTOSOL_SKIP_SLURM=1 skips it).
add_test(NAME cluster.slurm COMMAND ${CMAKE_SOURCE_DIR}/tests/cluster/test_slurm.sh)
set_tests_properties(cluster.slurm PROPERTIES ENVIRONMENT CYTOSOL=$<TARGET_FILE:cytosol>
                     LABELS cluster TIMEOUT 900 RUN_SERIAL TRUE SKIP_RETURN_CODE 77)

# Every case's quick tier is one ctest test (label `reproduction`); it passes only
# when the run exits 0, i.e. every check passed. Each run takes every OpenMP thread, so
# the tests run one at a time even under `ctest -j` (two at once on two cores ran the
# cell cases 5-9x slower).
file(GLOB cases CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/cases/*.json)
foreach(case ${cases})
  get_filename_component(name ${case} NAME_WE)
  add_test(NAME reproduction.${name}
    COMMAND cytosol run ${case} --tier quick --out ${CMAKE_BINARY_DIR}/results)
  set_tests_properties(reproduction.${name} PROPERTIES LABELS reproduction TIMEOUT 900 RUN_SERIAL TRUE)
endforeach()

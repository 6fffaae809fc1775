# libFuzzer targets (issue 8), built by ci/fuzz with clang and -DCYTOSOL_FUZZ=ON: fuzz/<x>.cpp
# -> fuzz_<x>. The libraries are instrumented by the CMAKE_CXX_FLAGS ci/fuzz passes.
file(GLOB targets CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${targets})
  get_filename_component(name ${src} NAME_WE)
  add_executable(fuzz_${name} ${src})
  target_link_libraries(fuzz_${name} PRIVATE cytosol_harness)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()

find_package(benchmark REQUIRED)
# bench/<area>_*.cpp -> bench_<area>
function(cytosol_bench area)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}_*.cpp)
  if(srcs)
    add_executable(bench_${area} ${srcs} ${CMAKE_CURRENT_SOURCE_DIR}/roofline.cpp)
    target_link_libraries(bench_${area} PRIVATE ${ARGN} benchmark::benchmark_main)
  endif()
endfunction()

cytosol_bench(fluid cytosol_fluid cytosol_units)
cytosol_bench(membrane cytosol_membrane cytosol_mesh)
cytosol_bench(particles cytosol_particles)
cytosol_bench(coupling cytosol_coupling cytosol_membrane cytosol_mesh)
cytosol_bench(drag cytosol_harness)
cytosol_bench(rbc cytosol_harness)
cytosol_bench(scene cytosol_solver)

add_subdirectory(peers)

# One library per area so each builds and tests on its own; sources are globbed
# so adding a file needs no edit here.
function(cytosol_area area)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp)
  if(srcs)
    add_library(cytosol_${area} STATIC ${srcs})
    target_link_libraries(cytosol_${area} PUBLIC cytosol_flags ${ARGN})
  else()
    add_library(cytosol_${area} INTERFACE)
    target_link_libraries(cytosol_${area} INTERFACE cytosol_flags ${ARGN})
  endif()
endfunction()

cytosol_area(core)
cytosol_area(units cytosol_core)
cytosol_area(fluid cytosol_core)
cytosol_area(mesh cytosol_core)
cytosol_area(membrane cytosol_mesh cytosol_scene)
cytosol_area(particles cytosol_core cytosol_scene)
cytosol_area(confinement cytosol_particles cytosol_mesh cytosol_scene)
cytosol_area(coupling cytosol_fluid cytosol_units cytosol_scene)
cytosol_area(scene cytosol_core)
cytosol_area(external cytosol_fluid cytosol_scene)

add_library(cytosol_solver INTERFACE)
target_link_libraries(cytosol_solver INTERFACE cytosol_units cytosol_fluid cytosol_mesh
  cytosol_membrane cytosol_particles cytosol_confinement cytosol_coupling cytosol_external cytosol_scene)

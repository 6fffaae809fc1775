# Peer codes, optional: each target exists only when its Debian package is
# installed (ci/deps-peers), and is left out of `all` (Palabos's headers take
# minutes to compile); bench/peers/run builds and runs it.
find_path(PALABOS_INCLUDE_DIR palabos3D.h PATH_SUFFIXES palabos)
find_library(PALABOS_LIBRARY plb)
find_library(TINYXML_LIBRARY tinyxml)
# MPI is probed only beside Palabos: python3-vtk9 (ci/deps) brings Open MPI's wrappers without
# its headers, and FindMPI's probe of those stops the configure.
if(PALABOS_INCLUDE_DIR AND PALABOS_LIBRARY)
  find_package(MPI COMPONENTS CXX QUIET)
  find_package(Python3 COMPONENTS Development QUIET)  # Palabos's co-processor header uses it
endif()
if(PALABOS_INCLUDE_DIR AND PALABOS_LIBRARY AND TINYXML_LIBRARY AND MPI_CXX_FOUND AND Python3_Development_FOUND)
  add_executable(peer_palabos_box EXCLUDE_FROM_ALL palabos_box.cpp)
  # Debian builds libplb with MPI; its headers must see the same configuration.
  target_compile_definitions(peer_palabos_box PRIVATE PLB_MPI_PARALLEL PLB_USE_POSIX)
  # Palabos's own headers are not -Wall clean (std::auto_ptr and more).
  target_compile_options(peer_palabos_box PRIVATE -w
    $<$<AND:$<BOOL:${CYTOSOL_NATIVE}>,$<CONFIG:Release>>:-march=native>)
  target_include_directories(peer_palabos_box SYSTEM PRIVATE ${PALABOS_INCLUDE_DIR})
  target_link_libraries(peer_palabos_box PRIVATE ${PALABOS_LIBRARY} ${TINYXML_LIBRARY} MPI::MPI_CXX Python3::Python Eigen3::Eigen)
endif()

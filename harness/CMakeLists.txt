find_package(nlohmann_json 3 REQUIRED)
file(GLOB harness_srcs CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/protocols/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/measure/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plan/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/snapshot/*.cpp)
list(REMOVE_ITEM harness_srcs ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
if(harness_srcs)
  add_library(cytosol_harness STATIC ${harness_srcs})
  set(scope PUBLIC)
else()
  add_library(cytosol_harness INTERFACE)
  set(scope INTERFACE)
endif()
target_link_libraries(cytosol_harness ${scope} cytosol_solver nlohmann_json::nlohmann_json)
target_compile_definitions(cytosol_harness ${scope} CYTOSOL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
  add_executable(cytosol main.cpp)
  target_link_libraries(cytosol PRIVATE cytosol_harness)
endif()

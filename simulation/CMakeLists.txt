# simulation/: particles -> ISPH -> snapshots. Eigen, SuiteSparse, HDF5, OpenMP only (no GIS, no meshes).
file(GLOB_RECURSE SIMULATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(inundate_simulation STATIC ${SIMULATION_SOURCES})
target_include_directories(inundate_simulation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(inundate_simulation
  PUBLIC OpenMP::OpenMP_CXX
  PRIVATE Eigen3::Eigen ${HDF5_C_LIBRARIES} nlohmann_json::nlohmann_json)
target_include_directories(inundate_simulation PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(inundate_simulation PRIVATE ${HDF5_C_DEFINITIONS})

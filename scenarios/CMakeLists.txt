# scenarios/: the scene-graph model, YAML loading and validation.
file(GLOB_RECURSE SCENARIOS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(inundate_scenarios STATIC ${SCENARIOS_SOURCES})
target_include_directories(inundate_scenarios PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(inundate_scenarios PRIVATE yaml-cpp)

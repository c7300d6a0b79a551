# tools/: the `inundate` command; the only place where every library meets.
file(GLOB TOOLS_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM TOOLS_LIB_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
add_library(inundate_tools STATIC ${TOOLS_LIB_SOURCES})
target_include_directories(inundate_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(inundate_tools PUBLIC inundate_geometry inundate_simulation inundate_scenarios
  PRIVATE nlohmann_json::nlohmann_json spdlog::spdlog GDAL::GDAL yaml-cpp)
target_compile_definitions(inundate_tools PRIVATE INUNDATE_VERSION="${PROJECT_VERSION}")

add_executable(inundate ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
target_link_libraries(inundate PRIVATE inundate_tools CLI11::CLI11 spdlog::spdlog)
target_compile_definitions(inundate PRIVATE INUNDATE_VERSION="${PROJECT_VERSION}")

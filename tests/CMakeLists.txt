include(GoogleTest)
set(INUNDATE_TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

# Fast unit tests (seconds), one executable per library so that each builds on its own.
foreach(lib scenarios simulation geometry tools)
  file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/${lib}/*.cpp)
  if(UNIT_SOURCES)
    add_executable(unit_${lib} ${UNIT_SOURCES})
    target_link_libraries(unit_${lib} PRIVATE inundate_${lib} GTest::gtest_main ${HDF5_C_LIBRARIES})
    target_include_directories(unit_${lib} PRIVATE ${HDF5_C_INCLUDE_DIRS})
    target_compile_definitions(unit_${lib} PRIVATE INUNDATE_TEST_DATA="${INUNDATE_TEST_DATA}"
      INUNDATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    gtest_discover_tests(unit_${lib} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  endif()
endforeach()

# Validation against reference data (minutes): each test prints its error and threshold.
file(GLOB VALIDATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp)
if(VALIDATION_SOURCES)
  add_executable(validation_tests ${VALIDATION_SOURCES})
  target_link_libraries(validation_tests PRIVATE inundate_tools GTest::gtest_main ${HDF5_C_LIBRARIES})
  target_include_directories(validation_tests PRIVATE ${HDF5_C_INCLUDE_DIRS})
  target_compile_definitions(validation_tests PRIVATE INUNDATE_TEST_DATA="${INUNDATE_TEST_DATA}"
    INUNDATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # COST: on a fresh build (no cost data yet) ctest starts the long validation runs first, the unit tests fill in.
  gtest_discover_tests(validation_tests PROPERTIES LABELS validation TIMEOUT 3600 COST 1000 DISCOVERY_TIMEOUT 60)
endif()

# City data through `inundate build`'s pipeline (seconds each): geometry checks and bad input.
file(GLOB CITY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/city/*.cpp)
if(CITY_SOURCES)
  add_executable(city_tests ${CITY_SOURCES})
  target_link_libraries(city_tests PRIVATE inundate_tools GTest::gtest_main ${HDF5_C_LIBRARIES})
  target_include_directories(city_tests PRIVATE ${HDF5_C_INCLUDE_DIRS})
  target_compile_definitions(city_tests PRIVATE INUNDATE_TEST_DATA="${INUNDATE_TEST_DATA}"
    INUNDATE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(city_tests PROPERTIES LABELS city TIMEOUT 600 DISCOVERY_TIMEOUT 60)
endif()

# The command end to end.
file(GLOB CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(t ${CLI_TESTS})
  get_filename_component(n ${t} NAME_WE)
  add_test(NAME cli.${n} COMMAND bash ${t} $<TARGET_FILE:inundate> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.${n} PROPERTIES LABELS cli TIMEOUT 900)
endforeach()

# Validation report (not a test): prints every validation error of the foundation issue against its threshold.
add_executable(validation_report ${CMAKE_CURRENT_SOURCE_DIR}/report/validation_report.cpp)
target_link_libraries(validation_report PRIVATE inundate_tools)
target_compile_definitions(validation_report PRIVATE INUNDATE_TEST_DATA="${INUNDATE_TEST_DATA}")

# The city-data tests check results against GDAL/OGR directly (PROJ transformations, raw raster reads).
if(TARGET unit_geometry)
  target_link_libraries(unit_geometry PRIVATE GDAL::GDAL)
endif()
# The products and batch tests write and read GeoTIFFs with GDAL.
if(TARGET unit_tools)
  target_link_libraries(unit_tools PRIVATE GDAL::GDAL nlohmann_json::nlohmann_json)
endif()

# Benchmarks: print figures, never registered with ctest.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_bodies ${CMAKE_CURRENT_SOURCE_DIR}/bench/bodies_contacts_bench.cpp)
  target_link_libraries(bench_bodies PRIVATE inundate_simulation benchmark::benchmark)
endif()
# The body share of a coupled fluid–body step (plain figures, not Google Benchmark: a step takes seconds).
add_executable(bench_coupled_bodies ${CMAKE_CURRENT_SOURCE_DIR}/bench/coupled_bodies_bench.cpp)
target_link_libraries(bench_coupled_bodies PRIVATE inundate_tools)
# How the one-particle-thick water at a shoreline couples along the slope (a diagnostic; README, "The shoreline").
add_executable(probe_shoreline_film ${CMAKE_CURRENT_SOURCE_DIR}/bench/shoreline_film_probe.cpp)
target_link_libraries(probe_shoreline_film PRIVATE inundate_tools)
# Diagnostic: growth rates of still water over a slope from one step's Jacobian (README, "The shoreline").
add_executable(probe_shoreline_jacobian ${CMAKE_CURRENT_SOURCE_DIR}/bench/shoreline_jacobian_probe.cpp)
target_link_libraries(probe_shoreline_jacobian PRIVATE inundate_tools Eigen3::Eigen)

# geometry/: scene -> solids -> particles. GDAL, CGAL and OpenVDB are private: their headers stay in src/.
file(GLOB_RECURSE GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(inundate_geometry STATIC ${GEOMETRY_SOURCES})
target_include_directories(inundate_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(inundate_geometry PUBLIC inundate_simulation inundate_scenarios
  PRIVATE GDAL::GDAL CGAL::CGAL OpenVDB::openvdb)

# Geometry of the bodies (no CGAL): profiles, exact distance, areas and volumes.
add_library(ft_geometry axisymmetric_body.cpp shapes.cpp sizing.cpp bow_shock.cpp case_geometry.cpp)
target_include_directories(ft_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ft_geometry PUBLIC ft_core)

# The one CGAL translation unit.
add_library(ft_cgal_mesher cgal_mesher.cpp generate_mesh.cpp)
target_link_libraries(ft_cgal_mesher PUBLIC ft_geometry PRIVATE CGAL::CGAL)

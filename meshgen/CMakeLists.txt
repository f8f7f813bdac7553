# Geometry of the bodies (no CGAL): profiles, exact distance, areas and volumes.
add_library(ft_geometry axisymmetric_body.cpp shapes.cpp sizing.cpp size_field.cpp adaptation.cpp bow_shock.cpp newtonian.cpp
            case_geometry.cpp)
# nanoflann (Debian libnanoflann-dev, header only): the size field's k-d tree.
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp)
if(NOT NANOFLANN_INCLUDE_DIR)
  message(FATAL_ERROR "nanoflann.hpp not found: install libnanoflann-dev (make deps)")
endif()
target_include_directories(ft_geometry PRIVATE ${NANOFLANN_INCLUDE_DIR})
target_include_directories(ft_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ft_geometry PUBLIC ft_core)

# The second generator, through the Gmsh library (OpenCASCADE geometry), read back by the .msh importer.
add_library(ft_gmsh_mesher gmsh_mesher.cpp)
target_include_directories(ft_gmsh_mesher PRIVATE ${GMSH_INCLUDE_DIR})
target_link_libraries(ft_gmsh_mesher PUBLIC ft_geometry PRIVATE ft_mesh_files ${GMSH_LIBRARY})

# The one CGAL translation unit, and the case's way to either generator.
add_library(ft_cgal_mesher cgal_mesher.cpp generate_mesh.cpp)
target_link_libraries(ft_cgal_mesher PUBLIC ft_geometry PRIVATE CGAL::CGAL ft_gmsh_mesher ft_mesh_files)

# The solver core: no VTK, no CGAL (fast to compile, easy to test).
add_library(ft_core
  mesh/tet_mesh.cpp
  mesh/renumber.cpp
  mesh/quality.cpp
  mesh/box_mesh.cpp
  io/case_schema.cpp
  io/case_file.cpp
  io/native_mesh.cpp
  io/checkpoint.cpp
  io/input_file.cpp
  io/json_input.cpp
  io/output_file.cpp
  io/temporary_file.cpp
  flow/flux.cpp
  flow/residual.cpp
  flow/reconstruction.cpp
  flow/loads.cpp
  flow/total_enthalpy.cpp
  flow/bow_shock_position.cpp
  time/runge_kutta.cpp
  time/dual_time.cpp
  time/lu_sgs.cpp
  motion/spring_analogy.cpp
  motion/ale_geometry.cpp
  run/newton_krylov.cpp
  run/steady.cpp
  run/unsteady.cpp
  run/unsteady_run.cpp
  run/step_schemes.cpp
  dynamics/pitch_derivatives.cpp
)
target_include_directories(ft_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ft_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)

# The edge: mesh files through VTK (.vtu) and the Gmsh library (.msh), and the dispatcher by
# file extension. Only this library and the viz/ one see VTK.
add_library(ft_mesh_files
  io/isolated_reader.cpp
  io/vtu_mesh.cpp
  io/vtu_declared_sizes.cpp
  io/gmsh_mesh.cpp
  io/mesh_files.cpp
  io/vtu_fields.cpp
)
target_include_directories(ft_mesh_files PRIVATE ${GMSH_INCLUDE_DIR})
target_link_libraries(ft_mesh_files PUBLIC ft_core PRIVATE ${VTK_IO_LIBRARIES} ${GMSH_LIBRARY})
vtk_module_autoinit(TARGETS ft_mesh_files MODULES ${VTK_IO_LIBRARIES})

# Domain decomposition: METIS's partition of the cells and each part's piece with its ghost
# cells (no MPI: the pieces can be built and checked in one process).
add_library(ft_parallel
  parallel/partition.cpp
  parallel/sub_mesh.cpp
  parallel/partition_stats.cpp
)
target_include_directories(ft_parallel PRIVATE ${METIS_INCLUDE_DIR})
target_link_libraries(ft_parallel PUBLIC ft_core PRIVATE ${METIS_LIBRARY})

# The halo exchange and the reductions across MPI ranks (FREETRIM_MPI).
if(FREETRIM_MPI)
  add_library(ft_mpi parallel/halo.cpp)
  target_link_libraries(ft_mpi PUBLIC ft_parallel MPI::MPI_CXX)
endif()

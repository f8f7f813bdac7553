add_executable(freetrim main.cpp mesh_step.cpp run_case.cpp bench.cpp sweep.cpp study.cpp)
target_link_libraries(freetrim PRIVATE ft_verify ft_cgal_mesher ft_mesh_files ft_geometry ft_core CLI11::CLI11)

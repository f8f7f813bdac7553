# The commit the binary is built from, whether tracked files had local changes, and the build
# type: cmake/build_info.cmake writes them at every build and rewrites the source only when they
# change (an unchanged tree recompiles and relinks nothing). Outside a git work tree: "unknown".
set(FREETRIM_BUILD_INFO_CPP ${CMAKE_BINARY_DIR}/generated/build_info.cpp)
add_custom_target(build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${FREETRIM_BUILD_INFO_CPP}
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -DVERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${FREETRIM_BUILD_INFO_CPP}
  VERBATIM)
add_library(ft_build_info STATIC ${FREETRIM_BUILD_INFO_CPP})
target_include_directories(ft_build_info PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(ft_build_info build_info)

# Under mpirun the commands run distributed (ranks.hpp); without MPI, in one process.
if(FREETRIM_MPI)
  set(FREETRIM_RANKS_CPP ranks_mpi.cpp)
else()
  set(FREETRIM_RANKS_CPP ranks_serial.cpp)
endif()
add_executable(freetrim main.cpp ${FREETRIM_RANKS_CPP} placement.cpp distributed_compare.cpp bench_distributed.cpp verify_distributed.cpp mesh_step.cpp adapt.cpp estimate.cpp pitch_derivatives.cpp run_case.cpp resume_check.cpp output_folder.cpp bench.cpp partition.cpp sweep.cpp study.cpp mesh_study.cpp variant_study.cpp report.cpp
               report/common.cpp report/run.cpp report/collections.cpp report/verify.cpp report/uncertainty.cpp report/bench_history.cpp ${FREETRIM_GLX_SHIM})
# OSMesa first (docs/platform.md); ENABLE_EXPORTS lets the GLX shim interpose libGLEW's imports.
target_link_libraries(freetrim PRIVATE ${OSMESA_LIBRARY} ft_viz ft_verify ft_cgal_mesher ft_mesh_files ft_geometry ft_parallel ft_core
                      ft_build_info CLI11::CLI11)
if(FREETRIM_MPI)
  target_link_libraries(freetrim PRIVATE ft_mpi)
endif()
set_target_properties(freetrim PROPERTIES ENABLE_EXPORTS ON)
install(TARGETS freetrim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

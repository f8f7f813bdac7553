# The verification suite: one source per verification, all reachable as `freetrim verify NAME`.
add_library(ft_verify verification.cpp freestream_fixed.cpp manufactured.cpp mms.cpp taylor_maccoll.cpp cone.cpp sphere.cpp freestream_moving.cpp deformation_limit.cpp temporal_order.cpp consistency.cpp frame_invariance.cpp uniqueness.cpp trim_solver.cpp pitch_damping.cpp mesh_families.cpp adaptation.cpp)
target_include_directories(ft_verify PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ft_verify PUBLIC ft_core PRIVATE ft_mesh_files ft_cgal_mesher ft_geometry)
# The exact cone solution is used by the unit tests too.
target_compile_definitions(ft_verify PRIVATE FREETRIM_SOURCE_DIR="${FREETRIM_SOURCE_DIR}" FREETRIM_DATA_DIR="${FREETRIM_DATA_DIR}")

include(GoogleTest)
add_executable(unit_tests
  test_profile.cpp
  test_newtonian.cpp
  test_oscillator_fit.cpp
  test_sizing.cpp
  test_adaptation.cpp
  test_motion.cpp
  test_case_file.cpp
  test_tet_mesh.cpp
  test_mesh_files.cpp
  test_flux.cpp
  test_residual.cpp
  test_note_switches.cpp
  test_equations.cpp
  test_taylor_maccoll.cpp
  test_grid_convergence.cpp
  test_study_verdict.cpp
  test_mesh_families.cpp
  test_adaptation_check.cpp
  test_variant_study.cpp
  test_mesh_study.cpp
  test_sweep_angles.cpp
  test_steady.cpp
  test_checkpoint.cpp
  test_inputs.cpp
  test_partition.cpp
  ${CMAKE_SOURCE_DIR}/app/resume_check.cpp
  ${CMAKE_SOURCE_DIR}/app/mesh_study.cpp
  ${CMAKE_SOURCE_DIR}/app/variant_study.cpp
)
target_link_libraries(unit_tests PRIVATE ft_verify ft_mesh_files ft_geometry ft_parallel ft_core GTest::gtest_main)
target_compile_definitions(unit_tests PRIVATE FREETRIM_SOURCE_DIR="${FREETRIM_SOURCE_DIR}")
target_include_directories(unit_tests PRIVATE ${GMSH_INCLUDE_DIR} ${CMAKE_SOURCE_DIR}/app)
target_link_libraries(unit_tests PRIVATE ${GMSH_LIBRARY} ${VTK_IO_LIBRARIES})
vtk_module_autoinit(TARGETS unit_tests MODULES ${VTK_IO_LIBRARIES})
# ctest runs two tests at once on the 2-core machines: each test gets one OpenMP thread, since
# oversubscribed OpenMP threads spin-wait and slow everything several-fold.
set(FREETRIM_TEST_ENV "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE")
# (label "unit": what `make debug` runs under the sanitizers)
# (ENVIRONMENT last: PROPERTIES is a list, and the environment's list is spliced into it)
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit ENVIRONMENT "${FREETRIM_TEST_ENV}")

# Tests that mesh with CGAL or Gmsh (seconds each): the meshers' contracts on real capsule meshes.
add_executable(mesher_tests test_mesher.cpp test_gmsh_mesher.cpp)
target_link_libraries(mesher_tests PRIVATE ft_cgal_mesher ft_mesh_files ft_geometry ft_core GTest::gtest_main)
target_compile_definitions(mesher_tests PRIVATE FREETRIM_SOURCE_DIR="${FREETRIM_SOURCE_DIR}")
gtest_discover_tests(mesher_tests DISCOVERY_TIMEOUT 60 PROPERTIES COST 50 ENVIRONMENT "${FREETRIM_TEST_ENV}")

# What users read: the README's generated table and docs/verification.md match their record, links
# resolve, the README stays short, no tracked file points outside the repository; and each of
# those checks catches a planted defect (the negative control).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs_check.py)
add_test(NAME docs_negative COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs_check.py --negative)

# The code follows .clang-format (clang-format --dry-run --Werror on the tracked C++ files);
# skipped (exit 77) where clang-format is not installed.
add_test(NAME format COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/format_check.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(format PROPERTIES SKIP_RETURN_CODE 77)

# What runs the freetrim command or renders (FREETRIM_RENDERING ON).
if(FREETRIM_RENDERING)
  # Bad inputs on the command line, and the table of what each gets (docs/bad_inputs.md).
  add_test(NAME bad_inputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs_test.sh $<TARGET_FILE:freetrim> ${CMAKE_SOURCE_DIR})
  add_test(NAME cli COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:freetrim> ${CMAKE_SOURCE_DIR})
  add_test(NAME shipped_cases COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shipped_cases_test.sh $<TARGET_FILE:freetrim> ${CMAKE_SOURCE_DIR})
  # make verify's resumption (verify/run_all.sh) with a stand-in for the programs: seconds.
  add_test(NAME verify_resume COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_all_test.sh $<TARGET_FILE:freetrim> ${CMAKE_SOURCE_DIR})

  # The verification programs themselves (MMS, free-stream preservation, cones, moving meshes,
  # temporal order, ...) are `make verify`'s: `make verify QUICK=1` runs each on the coarse mesh
  # against its threshold (CI runs it after these tests). Here: the benchmark's contract only (its
  # exit code: the residuals the same bits on 1 and 2 threads).
  add_test(NAME bench_smoke COMMAND freetrim bench --level coarse --threads 2 --repeats 2 --case ${CMAKE_SOURCE_DIR}/cases/note_case3.json --json)

  set_tests_properties(cli bad_inputs bench_smoke shipped_cases PROPERTIES ENVIRONMENT "${FREETRIM_TEST_ENV}")
  # The longest tests first (ctest starts the highest COST first; on a clean clone it has no
  # timings of its own yet): the command-line test alone is about half the suite's wall time.
  set_tests_properties(cli PROPERTIES COST 1000)
  set_tests_properties(bad_inputs verify_resume shipped_cases PROPERTIES COST 100)

  # Headless rendering: its own executable, with the GLX shim compiled in and OSMesa linked first
  # (docs/platform.md), run with DISPLAY unset.
  add_executable(viz_tests test_viz.cpp test_report_uncertainty.cpp test_report_bench_history.cpp
                 ${CMAKE_SOURCE_DIR}/app/report/common.cpp ${CMAKE_SOURCE_DIR}/app/report/uncertainty.cpp
                 ${CMAKE_SOURCE_DIR}/app/report/bench_history.cpp ${FREETRIM_GLX_SHIM})
  target_include_directories(viz_tests PRIVATE ${CMAKE_SOURCE_DIR}/app)
  target_link_libraries(viz_tests PRIVATE ${OSMESA_LIBRARY} ft_viz ft_mesh_files ft_parallel ft_core ft_build_info GTest::gtest_main)
  set_target_properties(viz_tests PROPERTIES ENABLE_EXPORTS ON)
  gtest_discover_tests(viz_tests PROPERTIES ENVIRONMENT_MODIFICATION "DISPLAY=unset:")

  # The reports as a browser shows them (report_browser_test.sh): small outputs of each kind, their
  # reports loaded in headless Chromium, every picture and the video checked; the check must also
  # catch a broken picture. Skipped (exit 77) where Chromium is not installed.
  add_test(NAME report_browser COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.sh $<TARGET_FILE:freetrim> ${CMAKE_SOURCE_DIR})
  set_tests_properties(report_browser PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "${FREETRIM_TEST_ENV}" COST 100)
endif()

# The distributed run on two MPI ranks against the serial run (FREETRIM_MPI): residuals,
# four-stage steps, a steady solution's loads and a free pitch; on one rank, bit for bit. --oversubscribe: two ranks on any machine;
# --allow-run-as-root: CI runs as root.
if(FREETRIM_MPI)
  add_executable(mpi_tests mpi/test_distributed.cpp)
  target_link_libraries(mpi_tests PRIVATE ft_mpi ft_core GTest::gtest)
  target_include_directories(mpi_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(mpi_tests PRIVATE FREETRIM_SOURCE_DIR="${FREETRIM_SOURCE_DIR}")
  add_test(NAME mpi_2_ranks COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG} 2
                                    $<TARGET_FILE:mpi_tests>)
  add_test(NAME mpi_1_rank COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root ${MPIEXEC_NUMPROC_FLAG} 1
                                   $<TARGET_FILE:mpi_tests>)
  # (vader's single-copy transfers need ptrace rights that containers often withhold)
  set_tests_properties(mpi_2_ranks PROPERTIES PROCESSORS 2 ENVIRONMENT
                       "${FREETRIM_TEST_ENV};OMPI_MCA_btl_vader_single_copy_mechanism=none")
  set_tests_properties(mpi_1_rank PROPERTIES ENVIRONMENT
                       "${FREETRIM_TEST_ENV};OMPI_MCA_btl_vader_single_copy_mechanism=none")
  # The freetrim command under mpirun (tests/mpi_run_test.sh): pieces, resume, errors, report, bench.
  if(FREETRIM_RENDERING)
    add_test(NAME mpi_run COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_run_test.sh $<TARGET_FILE:freetrim>
                                  ${CMAKE_SOURCE_DIR} ${MPIEXEC_EXECUTABLE})
    set_tests_properties(mpi_run PROPERTIES PROCESSORS 2 COST 100 ENVIRONMENT "${FREETRIM_TEST_ENV}")
  endif()
endif()
# The note's method to trim on 1 process and on N ranks (a benchmark, not a test):
# mpiexec --bind-to none -n 2 build/bin/trim_bench. (The steady iteration's and the residual's
# scaling: mpiexec -n 2 build/bin/freetrim bench.)
if(FREETRIM_MPI)
  add_executable(trim_bench mpi/trim_bench.cpp ${CMAKE_SOURCE_DIR}/app/distributed_compare.cpp
                            ${CMAKE_SOURCE_DIR}/app/ranks_mpi.cpp ${CMAKE_SOURCE_DIR}/app/placement.cpp)
  target_include_directories(trim_bench PRIVATE ${CMAKE_SOURCE_DIR}/app)
  target_link_libraries(trim_bench PRIVATE ft_mpi ft_cgal_mesher ft_mesh_files ft_core)
  target_compile_definitions(trim_bench PRIVATE FREETRIM_SOURCE_DIR="${FREETRIM_SOURCE_DIR}")
endif()

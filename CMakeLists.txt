cmake_minimum_required(VERSION 3.25)
# C is required: VTK's MPI module fails to configure without it (docs/platform.md).
project(freetrim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FREETRIM_NATIVE "Compile with -march=native (not portable)" OFF)
option(FREETRIM_SANITIZE "Build with AddressSanitizer and UBSan (use with Debug)" OFF)
option(FREETRIM_WERROR "Treat compiler warnings as errors (CI)" OFF)
# OFF: the solver, the meshers, the verification library and their unit tests, without VTK's
# rendering modules and OSMesa; no freetrim command, no pictures (VTK's file modules stay: the
# .vtu mesh files).
option(FREETRIM_RENDERING "Build the headless renderer, the reports and the freetrim command" ON)
# CTest's switch: OFF builds no test and needs no GoogleTest. CGAL's CMake files declare it too,
# OFF by default: a build folder configured before this option existed holds CGAL's OFF (its help
# text), which is nobody's choice.
get_property(FREETRIM_TESTING_HELP CACHE BUILD_TESTING PROPERTY HELPSTRING)
if(FREETRIM_TESTING_HELP STREQUAL "Build the testing tree.")
  set(BUILD_TESTING ON CACHE BOOL "Build the tests" FORCE)
endif()
option(BUILD_TESTING "Build the tests" ON)

# Portable -O3 by default; warnings on everywhere.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow)
if(FREETRIM_WERROR)
  add_compile_options(-Werror)
endif()
if(FREETRIM_NATIVE)
  add_compile_options(-march=native)
endif()
if(FREETRIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# Fuzzing (fuzz/): libFuzzer targets for the readers, with clang, under ASan and UBSan; only the
# libraries they need are built.
option(FREETRIM_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
if(FREETRIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "FREETRIM_FUZZ needs clang (cmake -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(CGAL 5.5 REQUIRED)
# VTK for files (the solver's edge) and, separately, for headless rendering (viz/).
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonMisc IOXML)
set(VTK_IO_LIBRARIES ${VTK_LIBRARIES})
if(FREETRIM_RENDERING)
  find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel FiltersSources FiltersCore
               FiltersGeometry FiltersExtraction RenderingCore RenderingOpenGL2 RenderingFreeType
               RenderingAnnotation RenderingContext2D RenderingContextOpenGL2 ChartsCore ViewsContext2D
               IOImage IOXML InteractionStyle)
  set(VTK_RENDER_LIBRARIES ${VTK_LIBRARIES})
  find_library(OSMESA_LIBRARY OSMesa REQUIRED)
endif()
find_library(GMSH_LIBRARY gmsh REQUIRED)
# Domain decomposition (solver/parallel/): METIS partitions the mesh; MPI runs the pieces. Without
# MPI the project builds and runs as a single process.
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
option(FREETRIM_MPI "Build the MPI halo exchange and its multi-rank tests (needs an MPI library)" ON)
if(FREETRIM_MPI AND NOT FREETRIM_FUZZ)
  find_package(MPI COMPONENTS CXX)
  if(NOT MPI_CXX_FOUND)
    message(WARNING "MPI not found: building without the MPI halo exchange (FREETRIM_MPI=OFF)")
    set(FREETRIM_MPI OFF)
  endif()
else()
  set(FREETRIM_MPI OFF)
endif()
find_path(GMSH_INCLUDE_DIR gmsh.h REQUIRED)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
endif()

# Source directory as a compile-time constant, for tests and defaults that locate cases/; an
# installed freetrim reads the cases it installed (share/freetrim/cases) where the source is gone.
set(FREETRIM_SOURCE_DIR ${CMAKE_SOURCE_DIR})
include(GNUInstallDirs)
set(FREETRIM_DATA_DIR ${CMAKE_INSTALL_FULL_DATADIR}/freetrim)

add_subdirectory(solver)
if(FREETRIM_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()
add_subdirectory(meshgen)
add_subdirectory(verify)
if(FREETRIM_RENDERING)
  add_subdirectory(viz)
  add_subdirectory(app)
endif()

if(BUILD_TESTING)
  enable_testing()
  add_subdirectory(tests)
endif()

# cmake --install: the freetrim command (app/) and the case files it runs by name.
install(DIRECTORY cases/ DESTINATION ${CMAKE_INSTALL_DATADIR}/freetrim/cases)

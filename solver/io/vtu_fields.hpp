#pragma once
// Flow fields through VTK: the volume (.vtu: density, velocity, pressure, Mach, Cp per cell), the
// body surface (.vtu: Cp and pressure per body triangle) and .pvd series for unsteady runs.
#include <string>
#include <utility>
#include <vector>

#include "flow/gas.hpp"
#include "mesh/tet_mesh.hpp"

namespace ft::io {

// The cell arrays a .vtu holds (name, VTK type, components): what a .pvtu over its pieces lists.
struct CellArray {
  std::string name, type;
  int components = 1;
};

// fallback_steps (optional): per cell, the steps in which the positivity fallback fired there.
// density_residual (optional): per cell, the steady residual's density component over the cell's
// volume (where a steady solution is not converged). cells >= 0: only cells [0, cells) and their
// nodes (a distributed run's piece without its ghosts).
std::vector<CellArray> write_volume_fields(const std::string& path, const mesh::TetMesh& m,
                                           const std::vector<flow::State>& q, const flow::FreeStream& fs,
                                           const std::vector<int32_t>* fallback_steps = nullptr,
                                           const std::vector<double>* density_residual = nullptr,
                                           mesh::Index cells = -1);
// boundary_pressure[b]: pressure on boundary face n_interior_faces + b. cells >= 0: only the body
// faces of cells [0, cells).
std::vector<CellArray> write_body_surface(const std::string& path, const mesh::TetMesh& m,
                                          const std::vector<double>& boundary_pressure, const flow::FreeStream& fs,
                                          mesh::Index cells = -1);
// The .pvtu that ParaView (and vtkXMLPUnstructuredGridReader) opens as one grid: the pieces'
// paths relative to it, and the cell arrays every piece holds.
void write_pvtu(const std::string& path, const std::vector<std::string>& pieces, const std::vector<CellArray>& arrays);
// A ParaView collection: (time, file relative to the .pvd) pairs.
void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& steps);

}  // namespace ft::io

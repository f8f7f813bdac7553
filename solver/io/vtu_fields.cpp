#include "vtu_fields.hpp"

#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkEndian.h>
#include <vtkErrorCode.h>
#include <vtkNew.h>
#include <vtkIntArray.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cerrno>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <unordered_map>

#include "mesh/raw_mesh.hpp"
#include "output_file.hpp"
#include "vtk_errors.hpp"

namespace ft::io {

namespace {
vtkNew<vtkDoubleArray> array(const char* name, int components, vtkIdType n) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(n);
  return a;
}

// The XML form of an attribute value (a name is data, never markup).
std::string escaped(const std::string& v) {
  std::string e;
  for (char ch : v) {
    switch (ch) {
      case '&':
        e += "&amp;";
        break;
      case '<':
        e += "&lt;";
        break;
      case '>':
        e += "&gt;";
        break;
      case '"':
        e += "&quot;";
        break;
      case '\'':
        e += "&apos;";
        break;
      default:
        e += ch;
    }
  }
  return e;
}

// Written to a temporary and renamed: ParaView, the report or a study never read half a file.
std::vector<CellArray> write(const std::string& path, vtkUnstructuredGrid* grid) {
  const std::string tmp = temporary_for(path);
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  vtkNew<VtkErrorCatcher> errors;
  errors->watch(w);
  w->SetFileName(tmp.c_str());
  w->SetInputData(grid);
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  errno = 0;
  if (w->Write() != 1 || w->GetErrorCode() != vtkErrorCode::NoError) {
    const int err = errno;
    if (err) write_failed(tmp, path, err);
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw OutputError(path + ": writing the .vtu failed (" + vtkErrorCode::GetStringFromErrorCode(w->GetErrorCode()) +
                      "): " + errors->message);
  }
  move_into_place(tmp, path);
  std::vector<CellArray> arrays;
  vtkCellData* data = grid->GetCellData();
  for (int i = 0; i < data->GetNumberOfArrays(); ++i) {
    vtkDataArray* a = data->GetArray(i);
    arrays.push_back({a->GetName(), a->GetDataType() == VTK_INT ? "Int32" : "Float64", a->GetNumberOfComponents()});
  }
  return arrays;
}
}  // namespace

std::vector<CellArray> write_volume_fields(const std::string& path, const mesh::TetMesh& m,
                                           const std::vector<flow::State>& q, const flow::FreeStream& fs,
                                           const std::vector<int32_t>* fallback_steps,
                                           const std::vector<double>* density_residual, mesh::Index cells) {
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  const vtkIdType nc = cells < 0 ? m.n_cells() : cells;
  // The nodes of the cells written, in the mesh's order.
  std::vector<vtkIdType> point(size_t(m.n_nodes()), -1);
  for (vtkIdType c = 0; c < nc; ++c)
    for (mesh::Index n : m.cell_nodes[size_t(c)]) point[size_t(n)] = 0;
  for (mesh::Index i = 0; i < m.n_nodes(); ++i)
    if (point[size_t(i)] == 0) point[size_t(i)] = pts->InsertNextPoint(m.x[i].data());
  grid->SetPoints(pts);
  grid->Allocate(nc);
  for (vtkIdType c = 0; c < nc; ++c) {
    const auto& t = m.cell_nodes[size_t(c)];
    const vtkIdType ids[4] = {point[size_t(t[0])], point[size_t(t[1])], point[size_t(t[2])], point[size_t(t[3])]};
    grid->InsertNextCell(VTK_TETRA, 4, ids);
  }
  auto rho = array("density", 1, nc), vel = array("velocity", 3, nc), p = array("pressure", 1, nc),
       mach = array("mach", 1, nc), cp = array("cp", 1, nc);
  const double q_inf = fs.dynamic_pressure(), p_inf = fs.pressure();
  for (vtkIdType c = 0; c < nc; ++c) {
    const flow::Primitive w = fs.gas.primitive(q[c]);
    rho->SetValue(c, w.rho);
    vel->SetTuple(c, w.u.data());
    p->SetValue(c, w.p);
    mach->SetValue(c, w.u.norm() / fs.gas.sound_speed(w.rho, w.p));
    cp->SetValue(c, (w.p - p_inf) / q_inf);
  }
  for (auto* a : {rho.Get(), vel.Get(), p.Get(), mach.Get(), cp.Get()}) grid->GetCellData()->AddArray(a);
  if (fallback_steps) {
    vtkNew<vtkIntArray> fb;
    fb->SetName("fallback_steps");
    fb->SetNumberOfValues(nc);
    for (vtkIdType c = 0; c < nc; ++c) fb->SetValue(c, (*fallback_steps)[c]);
    grid->GetCellData()->AddArray(fb);
  }
  if (density_residual) {
    auto r = array("density_residual", 1, nc);
    for (vtkIdType c = 0; c < nc; ++c) r->SetValue(c, (*density_residual)[c]);
    grid->GetCellData()->AddArray(r);
  }
  return write(path, grid);
}

std::vector<CellArray> write_body_surface(const std::string& path, const mesh::TetMesh& m,
                                          const std::vector<double>& boundary_pressure, const flow::FreeStream& fs,
                                          mesh::Index cells) {
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  std::unordered_map<mesh::Index, vtkIdType> local;
  std::vector<double> p;
  for (mesh::Index f = m.n_interior_faces; f < m.n_faces(); ++f) {
    const mesh::Index b = f - m.n_interior_faces;
    if (m.boundary_tag[b] != mesh::kBody || (cells >= 0 && m.face_owner[f] >= cells)) continue;
    vtkIdType ids[3];
    for (int k = 0; k < 3; ++k) {
      const mesh::Index n = m.face_nodes[f][k];
      auto [it, fresh] = local.try_emplace(n, pts->GetNumberOfPoints());
      if (fresh) pts->InsertNextPoint(m.x[n].data());
      ids[k] = it->second;
    }
    std::swap(ids[1], ids[2]);  // normals out of the body, for rendering
    grid->InsertNextCell(VTK_TRIANGLE, 3, ids);
    p.push_back(boundary_pressure[b]);
  }
  grid->SetPoints(pts);
  const vtkIdType nf = vtkIdType(p.size());
  auto pa = array("pressure", 1, nf), cp = array("cp", 1, nf);
  for (vtkIdType i = 0; i < nf; ++i) {
    pa->SetValue(i, p[i]);
    cp->SetValue(i, (p[i] - fs.pressure()) / fs.dynamic_pressure());
  }
  grid->GetCellData()->AddArray(pa);
  grid->GetCellData()->AddArray(cp);
  return write(path, grid);
}

#ifdef VTK_WORDS_BIGENDIAN
constexpr const char* kByteOrder = "BigEndian";
#else
constexpr const char* kByteOrder = "LittleEndian";
#endif

void write_pvtu(const std::string& path, const std::vector<std::string>& pieces, const std::vector<CellArray>& arrays) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" version=\"0.1\" byte_order=\"" << kByteOrder
      << "\" header_type=\"UInt64\">\n"
      << "  <PUnstructuredGrid GhostLevel=\"0\">\n"
      << "    <PPoints>\n      <PDataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"/>\n"
      << "    </PPoints>\n    <PCellData>\n";
  for (const auto& a : arrays)
    out << "      <PDataArray type=\"" << a.type << "\" Name=\"" << escaped(a.name) << "\" NumberOfComponents=\""
        << a.components << "\"/>\n";
  out << "    </PCellData>\n";
  for (const auto& p : pieces) out << "    <Piece Source=\"" << escaped(p) << "\"/>\n";
  out << "  </PUnstructuredGrid>\n</VTKFile>\n";
  write_file_atomic(path, out.str());
}

void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& steps) {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n"
      << std::setprecision(12);
  for (const auto& [t, file] : steps)
    out << "    <DataSet timestep=\"" << t << "\" part=\"0\" file=\"" << escaped(file) << "\"/>\n";
  out << "  </Collection>\n</VTKFile>\n";
  write_file_atomic(path, out.str());
}

}  // namespace ft::io

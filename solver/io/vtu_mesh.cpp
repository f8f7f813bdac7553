// Mesh <-> VTK XML unstructured grid (.vtu), through VTK. One file holds the tetrahedra and the
// boundary triangles; the cell array "boundary_tag" is 0 on tetrahedra and the patch tag
// (1 body, 2 farfield) on triangles, so ParaView shows the patches directly.
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkIdList.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <string>

#include "mesh_files.hpp"

namespace ft::io {

using mesh::MeshError;

namespace {
constexpr const char* kTagArray = "boundary_tag";

// Collects VTK error messages (instead of letting VTK print them and carry on).
class ErrorCatcher : public vtkCommand {
 public:
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override {
    if (message.empty() && data) message = static_cast<const char*>(data);
  }
  std::string message;
};
}  // namespace

void write_vtu_mesh(const std::string& path, const mesh::RawMesh& m) {
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(vtkIdType(m.nodes.size()));
  for (size_t i = 0; i < m.nodes.size(); ++i)
    points->SetPoint(vtkIdType(i), m.nodes[i].data());
  grid->SetPoints(points);
  grid->Allocate(vtkIdType(m.tets.size() + m.boundary_faces.size()));
  vtkNew<vtkIntArray> tags;
  tags->SetName(kTagArray);
  tags->SetNumberOfValues(vtkIdType(m.tets.size() + m.boundary_faces.size()));
  vtkIdType cell = 0;
  for (const auto& t : m.tets) {
    const vtkIdType ids[4] = {t[0], t[1], t[2], t[3]};
    grid->InsertNextCell(VTK_TETRA, 4, ids);
    tags->SetValue(cell++, 0);
  }
  for (size_t f = 0; f < m.boundary_faces.size(); ++f) {
    const auto& t = m.boundary_faces[f];
    const vtkIdType ids[3] = {t[0], t[1], t[2]};
    grid->InsertNextCell(VTK_TRIANGLE, 3, ids);
    tags->SetValue(cell++, m.boundary_tags[f]);
  }
  grid->GetCellData()->AddArray(tags);
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  vtkNew<ErrorCatcher> errors;
  writer->AddObserver(vtkCommand::ErrorEvent, errors);
  writer->SetFileName(path.c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  if (writer->Write() != 1 || !errors->message.empty())
    throw MeshError(path + ": writing the .vtu failed: " + errors->message);
}

mesh::RawMesh read_vtu_mesh(const std::string& path) {
  vtkNew<vtkXMLUnstructuredGridReader> reader;
  vtkNew<ErrorCatcher> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  if (!reader->CanReadFile(path.c_str()))
    throw MeshError(path + ": not a readable VTK XML unstructured grid (.vtu)");
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkUnstructuredGrid* grid = reader->GetOutput();
  if (!errors->message.empty())
    throw MeshError(path + ": corrupt or truncated .vtu: " + errors->message);
  if (!grid || grid->GetNumberOfPoints() == 0 || grid->GetNumberOfCells() == 0)
    throw MeshError(path + ": the .vtu holds no points or no cells (corrupt or truncated?)");
  vtkDataArray* tag_array = grid->GetCellData()->GetArray(kTagArray);
  if (!tag_array)
    throw MeshError(path + ": the .vtu has no cell array \"" + std::string(kTagArray) +
                    "\"; the solver needs boundary triangles tagged 1 (body) and 2 (farfield)");

  mesh::RawMesh m;
  m.nodes.resize(size_t(grid->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) grid->GetPoint(i, m.nodes[i].data());
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) {
    const int type = grid->GetCellType(c);
    grid->GetCellPoints(c, ids);
    if (type == VTK_TETRA) {
      m.tets.push_back({mesh::Index(ids->GetId(0)), mesh::Index(ids->GetId(1)),
                        mesh::Index(ids->GetId(2)), mesh::Index(ids->GetId(3))});
    } else if (type == VTK_TRIANGLE) {
      const int tag = int(tag_array->GetComponent(c, 0));
      if (tag != mesh::kBody && tag != mesh::kFarField)
        throw MeshError(path + ": boundary triangle (cell " + std::to_string(c) + ") has tag " +
                        std::to_string(tag) + "; tags are 1 (body) and 2 (farfield)");
      m.boundary_faces.push_back({mesh::Index(ids->GetId(0)), mesh::Index(ids->GetId(1)),
                                  mesh::Index(ids->GetId(2))});
      m.boundary_tags.push_back(tag);
    } else if (type != VTK_VERTEX && type != VTK_LINE) {
      throw MeshError(path + ": cell " + std::to_string(c) + " has VTK type " +
                      std::to_string(type) +
                      "; freetrim needs linear tetrahedra (10) and boundary triangles (5)");
    }
  }
  if (m.tets.empty()) throw MeshError(path + ": the .vtu holds no tetrahedra");
  if (m.boundary_faces.empty())
    throw MeshError(path + ": the .vtu holds no boundary triangles; the solver needs the body "
                           "and farfield patches as triangles tagged in \"boundary_tag\"");
  return m;
}

}  // namespace ft::io

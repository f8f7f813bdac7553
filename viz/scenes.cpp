#include "scenes.hpp"

#include <stdexcept>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkCellDataToPointData.h>
#include <vtkClipPolyData.h>
#include <vtkCutter.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphere.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkThreshold.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <filesystem>

#include "offscreen.hpp"

namespace ft::viz {

namespace {
vtkSmartPointer<vtkUnstructuredGrid> read_vtu(const std::string& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error(path + ": no such file");
  auto r = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  r->SetFileName(path.c_str());
  r->Update();
  vtkUnstructuredGrid* g = r->GetOutput();
  if (!g || g->GetNumberOfCells() == 0) throw std::runtime_error(path + ": no cells (not a VTU mesh?)");
  return g;
}

void add_title(vtkRenderer* ren, const std::string& title) {
  vtkNew<vtkTextActor> t;
  t->SetInput(title.c_str());
  t->GetTextProperty()->SetFontSize(22);
  t->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  t->SetDisplayPosition(20, 20);
  ren->AddActor2D(t);
}

// A line of small print at the top: what the picture shows and how it is oriented.
void add_note(vtkRenderer* ren, const std::string& note, int height) {
  vtkNew<vtkTextActor> t;
  t->SetInput(note.c_str());
  t->GetTextProperty()->SetFontSize(14);
  t->GetTextProperty()->SetColor(0.25, 0.25, 0.25);
  t->SetDisplayPosition(20, height - 30);
  ren->AddActor2D(t);
}

// Side view of the body: looking along +y onto the x-z plane, x to the right, z up.
void side_view(vtkRenderer* ren, double cx, double cz, double half_height) {
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetFocalPoint(cx, 0, cz);
  cam->SetPosition(cx, -20, cz);
  cam->SetViewUp(0, 0, 1);
  cam->SetParallelProjection(true);
  cam->SetParallelScale(half_height);
  ren->ResetCameraClippingRange();
}
}  // namespace

void render_surface_grid(const std::string& mesh_vtu, const std::string& title, const std::string& png, int width,
                         int height) {
  auto grid = read_vtu(mesh_vtu);
  if (!grid->GetCellData()->GetArray("boundary_tag")) throw std::runtime_error(mesh_vtu + ": no boundary_tag array");
  vtkNew<vtkThreshold> body;  // the body triangles (tag 1)
  body->SetInputData(grid);
  body->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "boundary_tag");
  body->SetLowerThreshold(0.5);
  body->SetUpperThreshold(1.5);
  body->SetThresholdFunction(vtkThreshold::THRESHOLD_BETWEEN);
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputConnection(body->GetOutputPort());
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(surface->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.80, 0.85, 0.92);
  actor->GetProperty()->EdgeVisibilityOn();
  actor->GetProperty()->SetEdgeColor(0.15, 0.2, 0.35);
  actor->GetProperty()->SetLineWidth(1.0);
  auto window = make_window(width, height);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(1, 1, 1);
  ren->AddActor(actor);
  window->AddRenderer(ren);
  // Three-quarter view from the heat shield's side.
  vtkCamera* cam = ren->GetActiveCamera();
  cam->SetFocalPoint(0.4, 0, 0);
  cam->SetPosition(-1.2, -3.0, 1.1);
  cam->SetViewUp(0, 0, 1);
  ren->ResetCamera();
  cam->Zoom(1.2);
  actor->GetProperty()->SetAmbient(0.35);
  actor->GetProperty()->SetDiffuse(0.65);
  add_title(ren, title);
  surface->Update();
  add_note(ren, std::to_string(surface->GetOutput()->GetNumberOfCells()) +
                    " body triangles; three-quarter view from the heat-shield side, x aft, z up", height);
  write_png(window, png);
}

void render_pressure(const std::string& fields_vtu, const std::string& title, const std::string& png, double cp_min,
                     double cp_max, int width, int height, double body_radius) {
  auto grid = read_vtu(fields_vtu);
  if (!grid->GetCellData()->GetArray("cp")) throw std::runtime_error(fields_vtu + ": no cp cell array");
  vtkNew<vtkCellDataToPointData> points;  // smooth contours from the cell values
  points->SetInputData(grid);
  points->PassCellDataOff();
  // The symmetry plane.
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0, 0, 0);
  plane->SetNormal(0, 1, 0);
  vtkNew<vtkCutter> cut;
  cut->SetInputConnection(points->GetOutputPort());
  cut->SetCutFunction(plane);
  // The body: the boundary near the centre of gravity (the far field is further out), its
  // near half (y < 0) so that the plane behind it shows.
  vtkNew<vtkDataSetSurfaceFilter> boundary;
  boundary->SetInputConnection(points->GetOutputPort());
  vtkNew<vtkSphere> near;
  near->SetCenter(0.3, 0, 0);
  near->SetRadius(body_radius);
  vtkNew<vtkClipPolyData> near_body;
  near_body->SetInputConnection(boundary->GetOutputPort());
  near_body->SetClipFunction(near);
  near_body->InsideOutOn();
  vtkNew<vtkClipPolyData> body;  // the far half, y > 0, seen through the cut
  body->SetInputConnection(near_body->GetOutputPort());
  body->SetClipFunction(plane);
  vtkNew<vtkLookupTable> lut;
  lut->SetHueRange(0.667, 0.0);  // blue (low) to red (high)
  lut->SetTableRange(cp_min, cp_max);
  lut->Build();
  auto colour = [&](vtkPolyDataMapper* m) {
    m->SetScalarModeToUsePointFieldData();
    m->SelectColorArray("cp");
    m->SetLookupTable(lut);
    m->SetScalarRange(cp_min, cp_max);
    m->UseLookupTableScalarRangeOn();
  };
  vtkNew<vtkPolyDataMapper> plane_mapper, body_mapper;
  plane_mapper->SetInputConnection(cut->GetOutputPort());
  body_mapper->SetInputConnection(body->GetOutputPort());
  colour(plane_mapper);
  colour(body_mapper);
  vtkNew<vtkActor> plane_actor, body_actor;
  plane_actor->SetMapper(plane_mapper);
  body_actor->SetMapper(body_mapper);
  plane_actor->GetProperty()->LightingOff();
  body_actor->GetProperty()->SetAmbient(0.45);
  body_actor->GetProperty()->SetDiffuse(0.55);
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(lut);
  bar->SetTitle("Cp");
  bar->SetNumberOfLabels(6);
  bar->SetWidth(0.08);
  bar->SetHeight(0.6);
  bar->SetPosition(0.9, 0.2);
  bar->GetTitleTextProperty()->SetColor(0.1, 0.1, 0.1);
  bar->GetLabelTextProperty()->SetColor(0.1, 0.1, 0.1);
  auto window = make_window(width, height);
  vtkNew<vtkRenderer> ren;
  ren->SetBackground(1, 1, 1);
  ren->AddActor(plane_actor);
  ren->AddActor(body_actor);
  ren->AddActor2D(bar);
  window->AddRenderer(ren);
  side_view(ren, 0.5, 0.0, 1.3);
  add_title(ren, title);
  add_note(ren, "symmetry plane y = 0 and the body's far half; x aft (right), z up; lengths in D", height);
  write_png(window, png);
}

}  // namespace ft::viz

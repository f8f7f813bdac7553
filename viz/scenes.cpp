#include "scenes.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <tuple>

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkCamera.h>
#include <vtkCellData.h>
#include <vtkCellDataToPointData.h>
#include <vtkCleanPolyData.h>
#include <vtkClipPolyData.h>
#include <vtkContourFilter.h>
#include <vtkCoordinate.h>
#include <vtkCutter.h>
#include <vtkDataArray.h>
#include <vtkDataArraySelection.h>
#include <vtkIdList.h>
#include <vtkXMLReader.h>
#include <vtkDataSetSurfaceFilter.h>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPlane.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSphere.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkThreshold.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnstructuredGrid.h>
#include <vtkMergePoints.h>
#include <vtkXMLPUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "offscreen.hpp"

namespace ft::viz {

namespace {
namespace fs = std::filesystem;

// A distributed run's pieces as one grid: the points the pieces share (written once per piece)
// merged, where their coordinates are the same bits, so that faces between pieces are interior.
vtkSmartPointer<vtkUnstructuredGrid> merged(vtkUnstructuredGrid* g) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkMergePoints> locator;
  locator->InitPointInsertion(points, g->GetBounds(), g->GetNumberOfPoints());
  std::vector<vtkIdType> to(size_t(g->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < g->GetNumberOfPoints(); ++i) locator->InsertUniquePoint(g->GetPoint(i), to[size_t(i)]);
  auto out = vtkSmartPointer<vtkUnstructuredGrid>::New();
  out->SetPoints(points);
  out->Allocate(g->GetNumberOfCells());
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < g->GetNumberOfCells(); ++c) {
    g->GetCellPoints(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) ids->SetId(k, to[size_t(ids->GetId(k))]);
    out->InsertNextCell(g->GetCellType(c), ids);
  }
  out->GetCellData()->ShallowCopy(g->GetCellData());
  return out;
}

// Cell fields of a .vtu, or of a .pvtu over a distributed run's pieces; array: only that cell
// array (empty: all).
vtkSmartPointer<vtkUnstructuredGrid> read_cells(const std::string& path, const std::string& array = "") {
  if (!fs::exists(path)) throw std::runtime_error(path + ": no such file");
  const bool pieces = fs::path(path).extension() == ".pvtu";
  vtkSmartPointer<vtkXMLReader> r;
  if (pieces)
    r = vtkSmartPointer<vtkXMLPUnstructuredGridReader>::New();
  else
    r = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  r->SetFileName(path.c_str());
  if (!array.empty()) {
    r->UpdateInformation();
    r->GetCellDataArraySelection()->DisableAllArrays();  // read only the array drawn
    r->GetCellDataArraySelection()->EnableArray(array.c_str());
  }
  r->Update();
  vtkUnstructuredGrid* g = vtkUnstructuredGrid::SafeDownCast(r->GetOutputDataObject(0));
  if (!g || g->GetNumberOfCells() == 0)
    throw std::runtime_error(path + ": no cells (not a " + (pieces ? "PVTU" : "VTU") + " mesh?)");
  if (!array.empty() && !g->GetCellData()->GetArray(array.c_str()))
    throw std::runtime_error(path + ": no " + array + " cell array");
  return pieces ? merged(g) : vtkSmartPointer<vtkUnstructuredGrid>(g);
}

// The title (large, dark) and a line of small print under it, top left of the window.
void add_heading(vtkRenderer* ren, const std::string& title, const std::string& note, int height) {
  vtkNew<vtkTextActor> t;
  t->SetInput(title.c_str());
  t->GetTextProperty()->SetFontSize(30);
  t->GetTextProperty()->BoldOn();
  t->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  t->GetTextProperty()->SetVerticalJustificationToTop();
  t->SetDisplayPosition(18, height - 10);
  ren->AddActor2D(t);
  if (note.empty()) return;
  vtkNew<vtkTextActor> n;
  n->SetInput(note.c_str());
  n->GetTextProperty()->SetFontSize(18);
  n->GetTextProperty()->SetColor(0.25, 0.25, 0.25);
  n->GetTextProperty()->SetVerticalJustificationToTop();
  n->SetDisplayPosition(18, height - 52);
  ren->AddActor2D(n);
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

double nice_step(double span) {
  const double raw = span / 10.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw * 0.999) return m * p;
  return 10 * p;
}

// The pipeline of a field picture, built once and re-run for each file (an animation's frames).
class FieldScene {
 public:
  explicit FieldScene(const FieldView& v) : v_(v) {
    if (v.width % 2 || v.height % 2)
      throw std::invalid_argument("viz: a field picture's width and height must be even");
    plane_->SetOrigin(0, 0, 0);
    plane_->SetNormal(0, 1, 0);
    // The symmetry plane: cut through the cells (each piece keeps its cell's value), the pieces'
    // points merged, then values at the points from the pieces around them, for smooth colours
    // and isolines.
    cut_->SetInputData(grid_);
    cut_->SetCutFunction(plane_);
    merged_->SetInputConnection(cut_->GetOutputPort());  // the cutter gives each piece its own points
    plane_points_->SetInputConnection(merged_->GetOutputPort());
    plane_points_->PassCellDataOff();
    isolines_->SetInputConnection(plane_points_->GetOutputPort());
    isolines_->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, v.array.c_str());
    isolines_->ComputeScalarsOff();
    // The body: the boundary near the centre of gravity (the far field is further out); its
    // outline in the plane, and its far half (y > 0), seen through the plane's hole.
    boundary_->SetInputData(grid_);
    near_->SetCenter(0.3, 0, 0);
    near_->SetRadius(v.body_radius);
    near_body_->SetInputConnection(boundary_->GetOutputPort());
    near_body_->SetClipFunction(near_);
    near_body_->InsideOutOn();
    outline_->SetInputConnection(near_body_->GetOutputPort());
    outline_->SetCutFunction(plane_);
    far_half_->SetInputConnection(near_body_->GetOutputPort());
    far_half_->SetClipFunction(plane_);
    body_points_->SetInputConnection(far_half_->GetOutputPort());
    body_points_->PassCellDataOff();

    window_ = make_window(v.width, v.height);
    frame_->SetBackground(1, 1, 1);
    frame_->SetViewport(0, 0, 1, 1);
    scene_->SetBackground(0.93, 0.93, 0.93);  // where no cell is cut (the body's hole is drawn over)
    scene_->SetViewport(0, 0, 1.0 - double(kBarMargin) / v.width, 1.0 - double(kTitleMargin) / v.height);
    window_->AddRenderer(frame_);
    window_->AddRenderer(scene_);
  }

  // Draws one file; the range is the view's or, unset, this file's (rounded outwards).
  void draw(const std::string& fields_vtu, const std::string& title, double label_alpha_deg, const std::string& png) {
    grid_->ShallowCopy(read_cells(fields_vtu, v_.array));  // the pipeline's input, re-run
    vtkDataArray* a = grid_->GetCellData()->GetArray(v_.array.c_str());
    if (!built_) build(a);
    double r[2];
    a->GetRange(r);
    data_lo_ = r[0];
    data_hi_ = r[1];
    title_ = title;
    set_texts(label_alpha_deg);
    body_points_->Update();
    if (body_points_->GetOutput()->GetNumberOfPoints() == 0)
      throw std::runtime_error(fields_vtu + ": no body surface within " + std::to_string(v_.body_radius) +
                               " D of (0.3, 0, 0)");
    write_png(window_, png);
  }

 private:
  static constexpr int kTitleMargin = 110, kBarMargin = 170;

  void build(vtkDataArray* a) {
    built_ = true;
    double lo = v_.lo, hi = v_.hi;
    if (!(lo < hi)) {
      double r[2];
      a->GetRange(r);
      std::tie(lo, hi) = nice_range(r[0], r[1]);
    }
    lut_ = make_lookup_table(v_.map, lo, hi);
    auto colour = [&](vtkPolyDataMapper* m) {
      m->SetScalarModeToUsePointFieldData();
      m->SelectColorArray(v_.array.c_str());
      m->SetLookupTable(lut_);
      m->SetScalarRange(lo, hi);
      m->UseLookupTableScalarRangeOn();
      m->ScalarVisibilityOn();
    };
    plane_mapper_->SetInputConnection(plane_points_->GetOutputPort());
    body_mapper_->SetInputConnection(body_points_->GetOutputPort());
    colour(plane_mapper_);
    colour(body_mapper_);
    plane_actor_->SetMapper(plane_mapper_);
    plane_actor_->GetProperty()->LightingOff();
    body_actor_->SetMapper(body_mapper_);
    body_actor_->GetProperty()->SetAmbient(0.5);
    body_actor_->GetProperty()->SetDiffuse(0.5);
    // Isolines every step.
    const double step = v_.isoline_step > 0 ? v_.isoline_step : nice_step(hi - lo);
    int n = 0;
    // Halfway between round values: not through the free stream's own value (Cp = 0, Mach =
    // M_inf), where round-off would draw noise over the whole undisturbed region.
    for (double c = lo + 0.5 * step; c < hi && n < 100; c += step) isolines_->SetValue(n++, c);
    isolines_->SetNumberOfContours(n);
    // Isolines: black on a thin white halo, which reads on the dark and on the light end of the map.
    iso_mapper_->SetInputConnection(isolines_->GetOutputPort());
    iso_mapper_->ScalarVisibilityOff();
    halo_actor_->SetMapper(iso_mapper_);
    halo_actor_->GetProperty()->SetColor(1, 1, 1);
    halo_actor_->GetProperty()->SetLineWidth(2.6f);
    halo_actor_->GetProperty()->LightingOff();
    halo_actor_->SetPosition(0, -0.01, 0);  // in front of the plane
    iso_actor_->SetMapper(iso_mapper_);
    iso_actor_->GetProperty()->SetColor(0, 0, 0);
    iso_actor_->GetProperty()->SetLineWidth(1.1f);
    iso_actor_->GetProperty()->LightingOff();
    iso_actor_->SetPosition(0, -0.015, 0);
    outline_mapper_->SetInputConnection(outline_->GetOutputPort());
    outline_mapper_->ScalarVisibilityOff();
    outline_actor_->SetMapper(outline_mapper_);
    outline_actor_->GetProperty()->SetColor(0, 0, 0);
    outline_actor_->GetProperty()->SetLineWidth(3.0f);
    outline_actor_->GetProperty()->LightingOff();
    outline_actor_->SetPosition(0, -0.02, 0);
    isoline_step_ = step;
    scene_->AddActor(plane_actor_);
    scene_->AddActor(body_actor_);
    scene_->AddActor(halo_actor_);
    scene_->AddActor(iso_actor_);
    scene_->AddActor(outline_actor_);
    // The view: the body and its shock layer, the same for every frame.
    const double half_height = 1.3, cx = 0.45, cz = 0.0;
    side_view(scene_, cx, cz, half_height);
    const double aspect = (v_.width - kBarMargin) / double(v_.height - kTitleMargin);
    const double x_left = cx - half_height * aspect, z_top = cz + half_height;
    // The free-stream arrow, upper left (upstream of the bow shock), along V ~ (cos a, 0, sin a).
    if (std::isfinite(v_.stream_alpha_deg)) {
      vtkNew<vtkArrowSource> arrow;
      arrow->SetTipLength(0.28);
      arrow->SetTipRadius(0.09);
      arrow->SetShaftRadius(0.03);
      arrow->SetTipResolution(24);
      arrow->SetShaftResolution(24);
      const double length = 0.55;
      const double x0 = x_left + 0.12, z0 = z_top - 0.62;
      vtkNew<vtkTransform> t;
      t->Translate(x0, -0.05, z0);
      t->RotateY(-v_.stream_alpha_deg);  // +x turned towards +z by alpha
      t->Scale(length, length, length);
      vtkNew<vtkTransformPolyDataFilter> placed;
      placed->SetInputConnection(arrow->GetOutputPort());
      placed->SetTransform(t);
      arrow_mapper_->SetInputConnection(placed->GetOutputPort());
      arrow_mapper_->ScalarVisibilityOff();
      arrow_actor_->SetMapper(arrow_mapper_);
      arrow_actor_->GetProperty()->SetColor(1, 1, 1);
      arrow_actor_->GetProperty()->SetAmbient(1.0);
      arrow_actor_->GetProperty()->SetDiffuse(0.0);
      arrow_actor_->GetProperty()->EdgeVisibilityOff();
      scene_->AddActor(arrow_actor_);
      stream_label_->GetTextProperty()->SetFontSize(21);
      stream_label_->GetTextProperty()->SetColor(0.05, 0.05, 0.05);
      stream_label_->GetTextProperty()->SetBackgroundColor(1, 1, 1);
      stream_label_->GetTextProperty()->SetBackgroundOpacity(0.88);
      stream_label_->GetTextProperty()->SetVerticalJustificationToTop();
      stream_label_->GetPositionCoordinate()->SetCoordinateSystemToWorld();
      stream_label_->GetPositionCoordinate()->SetValue(x0 - 0.05, -0.1, z0 - 0.12);
      scene_->AddActor2D(stream_label_);
    }
    // The scale bar on the right margin: large dark labels at round values, its title on top.
    bar_->SetLookupTable(lut_);
    bar_->SetTitle(v_.bar_title.c_str());
    bar_->UnconstrainedFontSizeOn();
    bar_->GetTitleTextProperty()->SetFontSize(26);
    bar_->GetTitleTextProperty()->SetColor(0.1, 0.1, 0.1);
    bar_->GetTitleTextProperty()->BoldOn();
    bar_->GetTitleTextProperty()->ItalicOff();
    bar_->GetTitleTextProperty()->ShadowOff();
    bar_->GetLabelTextProperty()->SetFontSize(22);
    bar_->GetLabelTextProperty()->SetColor(0.1, 0.1, 0.1);
    bar_->GetLabelTextProperty()->ItalicOff();
    bar_->GetLabelTextProperty()->BoldOff();
    bar_->GetLabelTextProperty()->ShadowOff();
    const double label_step = nice_step(hi - lo) * ((hi - lo) / nice_step(hi - lo) > 6 ? 2 : 1);
    vtkNew<vtkDoubleArray> labels;
    for (long k = long(std::ceil(lo / label_step - 1e-9)); k * label_step <= hi + 1e-9 * label_step; ++k)
      labels->InsertNextValue(k == 0 ? 0.0 : double(k) * label_step);  // (no "-0.0")
    bar_->SetCustomLabels(labels);
    bar_->UseCustomLabelsOn();
    const int digits = std::max(0, int(-std::floor(std::log10(label_step) + 1e-9)));
    label_format_ = "%." + std::to_string(digits) + "f";
    bar_->SetLabelFormat(label_format_.c_str());
    bar_->SetMaximumWidthInPixels(kBarMargin - 20);
    bar_->SetBarRatio(0.3);
    bar_->SetPosition(1.0 - double(kBarMargin - 14) / v_.width, 0.06);
    bar_->SetPosition2(double(kBarMargin - 24) / v_.width, 0.76);
    frame_->AddActor2D(bar_);
  }

  void set_texts(double label_alpha_deg) {
    frame_->RemoveAllViewProps();
    frame_->AddActor2D(bar_);
    std::string note =
        !v_.note.empty() ? v_.note : "symmetry plane y = 0 and the body's far half; x aft, z up; lengths in D";
    char buf[160];
    std::snprintf(buf, sizeof buf, "\nisolines at %g, %g, ... (every %g); values here from %.3g to %.3g",
                  isolines_->GetValue(0), isolines_->GetValue(1), isoline_step_, data_lo_, data_hi_);
    note += buf;
    add_heading(frame_, title_, note, v_.height);
    if (std::isfinite(v_.stream_alpha_deg)) {
      if (std::isfinite(label_alpha_deg))
        std::snprintf(buf, sizeof buf, " free stream: M_inf = %.3g, alpha = %.2f deg ", v_.mach, label_alpha_deg);
      else
        std::snprintf(buf, sizeof buf, " free stream: M_inf = %.3g ", v_.mach);
      stream_label_->SetInput(buf);
    }
  }

  FieldView v_;
  bool built_ = false;
  std::string title_, label_format_;
  double isoline_step_ = 0, data_lo_ = NAN, data_hi_ = NAN;
  vtkNew<vtkUnstructuredGrid> grid_;  // the file drawn
  vtkNew<vtkPlane> plane_;
  vtkNew<vtkCutter> cut_, outline_;
  vtkNew<vtkCleanPolyData> merged_;
  vtkNew<vtkCellDataToPointData> plane_points_, body_points_;
  vtkNew<vtkContourFilter> isolines_;
  vtkNew<vtkDataSetSurfaceFilter> boundary_;
  vtkNew<vtkSphere> near_;
  vtkNew<vtkClipPolyData> near_body_, far_half_;
  vtkSmartPointer<vtkLookupTable> lut_;
  vtkNew<vtkPolyDataMapper> plane_mapper_, body_mapper_, iso_mapper_, outline_mapper_, arrow_mapper_;
  vtkNew<vtkActor> plane_actor_, body_actor_, halo_actor_, iso_actor_, outline_actor_, arrow_actor_;
  vtkNew<vtkTextActor> stream_label_;
  vtkNew<vtkScalarBarActor> bar_;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> window_;
  vtkNew<vtkRenderer> frame_, scene_;
};
}  // namespace

std::pair<double, double> nice_range(double lo, double hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) throw std::runtime_error("viz: a colour range that is not finite");
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) return {lo - 0.5, hi + 0.5};
  const double step = nice_step(hi - lo);
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
}

std::pair<double, double> cell_array_range(const std::vector<std::string>& files, const std::string& array) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& f : files) {
    vtkDataArray* a = read_cells(f, array)->GetCellData()->GetArray(array.c_str());
    double range[2];
    a->GetRange(range);
    lo = std::min(lo, range[0]);
    hi = std::max(hi, range[1]);
  }
  return {lo, hi};
}

void render_surface_grid(const std::string& mesh_vtu, const std::string& title, const std::string& png, int width,
                         int height) {
  auto grid = read_cells(mesh_vtu);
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
  surface->Update();
  add_heading(ren, title,
              std::to_string(surface->GetOutput()->GetNumberOfCells()) +
                  " body triangles; three-quarter view from the heat-shield side, x aft, z up",
              height);
  write_png(window, png);
}

void render_field(const std::string& fields_vtu, const FieldView& view, const std::string& png) {
  FieldScene scene(view);
  scene.draw(fields_vtu, view.title, view.label_alpha_deg, png);
}

size_t render_field_frames(const std::vector<Frame>& frames, const FieldView& view, const std::string& frame_dir) {
  if (frames.empty()) throw std::runtime_error("viz: an animation of no frames");
  fs::create_directories(frame_dir);
  FieldScene scene(view);
  size_t n = 0;
  for (const Frame& f : frames) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%03zu.png", n);
    scene.draw(f.fields_vtu, f.title, f.label_alpha_deg, (fs::path(frame_dir) / name).string());
    ++n;
  }
  return n;
}

}  // namespace ft::viz

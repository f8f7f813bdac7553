// Headless rendering (viz/): each renderer writes a PNG of the requested size that is not blank
// (several distinct colours, a white background with something drawn on it), with no DISPLAY.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include "charts.hpp"
#include "io/mesh_files.hpp"
#include "io/vtu_fields.hpp"
#include "mesh/box_mesh.hpp"
#include "scenes.hpp"

namespace fs = std::filesystem;
using namespace ft;

namespace {
struct Picture {
  int width = 0, height = 0;
  size_t colours = 0;
  double background_fraction = 0;  // of pure white pixels
};

Picture look(const std::string& png) {
  vtkNew<vtkPNGReader> r;
  r->SetFileName(png.c_str());
  r->Update();
  vtkImageData* im = r->GetOutput();
  int dims[3];
  im->GetDimensions(dims);
  Picture p{dims[0], dims[1]};
  const int nc = im->GetNumberOfScalarComponents();
  std::set<unsigned> colours;
  size_t white = 0;
  for (int y = 0; y < dims[1]; ++y)
    for (int x = 0; x < dims[0]; ++x) {
      auto* px = static_cast<unsigned char*>(im->GetScalarPointer(x, y, 0));
      const unsigned c = unsigned(px[0]) << 16 | unsigned(px[1]) << 8 | unsigned(px[2]);
      colours.insert(c);
      white += c == 0xffffff;
      (void)nc;
    }
  p.colours = colours.size();
  p.background_fraction = double(white) / (double(dims[0]) * dims[1]);
  return p;
}

fs::path scratch() {
  const fs::path d = fs::temp_directory_path() / ("freetrim_viz_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// A small box mesh whose x = 0 face is the "body", with fields, written as run outputs.
void write_box_run(const fs::path& d) {
  mesh::BoxMeshSpec s;
  s.nx = s.ny = s.nz = 6;
  s.lo = {-0.5, -0.5, -0.5};
  s.hi = {0.5, 0.5, 0.5};
  s.tag = [](const mesh::Vec3& c) { return c.x() < -0.5 + 1e-12 ? int32_t(mesh::kBody) : int32_t(mesh::kFarField); };
  const mesh::TetMesh m = mesh::TetMesh::build(mesh::box_mesh(s), "box");
  io::write_vtu_mesh((d / "mesh.vtu").string(), m.to_raw());
  flow::FreeStream fs{4.0, 15.0, "freestream", flow::Gas{}};
  std::vector<flow::State> q(size_t(m.n_cells()));
  for (mesh::Index c = 0; c < m.n_cells(); ++c) {
    const double x = m.cell_centroid[c].x();
    q[c] = flow::Gas{}.conserved({1.0 + 2.0 * (0.5 - x), fs.velocity(), fs.pressure() * (1.0 + 20.0 * (0.5 - x))});
  }
  io::write_volume_fields((d / "fields.vtu").string(), m, q, fs);
}
}  // namespace

TEST(Viz, NoDisplayIsUsed) { EXPECT_EQ(std::getenv("DISPLAY"), nullptr) << "run the viz tests without DISPLAY"; }

TEST(Viz, ChartIsDrawnAtTheRequestedSize) {
  const fs::path d = scratch();
  viz::Chart c{"A chart", "t [D/U]", "alpha [deg]", {{"one", {0, 1, 2, 3}, {15, 22, 19, 20.4}, viz::palette(0)}}};
  c.series.push_back(viz::reference_line("reference", 20.4, 0, 3, {0, 0, 0}));
  c.width = 640;
  c.height = 400;
  viz::render_chart(c, (d / "chart.png").string());
  const Picture p = look((d / "chart.png").string());
  EXPECT_EQ(p.width, 640);
  EXPECT_EQ(p.height, 400);
  EXPECT_GT(p.colours, 8u);
  EXPECT_GT(p.background_fraction, 0.5);  // a white page
  EXPECT_LT(p.background_fraction, 0.995);  // with something on it
}

TEST(Viz, SurfaceGridAndPressureAreDrawn) {
  const fs::path d = scratch();
  write_box_run(d);
  viz::render_surface_grid((d / "mesh.vtu").string(), "grid", (d / "grid.png").string(), 500, 400);
  viz::render_pressure((d / "fields.vtu").string(), "Cp", (d / "cp.png").string(), -0.2, 1.9, 500, 400, 5.0);
  for (const char* f : {"grid.png", "cp.png"}) {
    const Picture p = look((d / f).string());
    EXPECT_EQ(p.width, 500) << f;
    EXPECT_EQ(p.height, 400) << f;
    EXPECT_GT(p.colours, 8u) << f;
    EXPECT_LT(p.background_fraction, 0.99) << f;
  }
}

TEST(Viz, MissingInputIsAClearError) {
  EXPECT_THROW(viz::render_pressure("/nowhere/fields.vtu", "x", "/tmp/x.png", 0, 1), std::runtime_error);
}

// Headless rendering (viz/): each renderer writes a PNG of the requested size that is not blank
// (several distinct colours, a white background with something drawn on it), with no DISPLAY;
// the colour maps are the perceptual ones; an animation's frames and its video are written.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>

#include <vtkCellData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPUnstructuredGridReader.h>

#include "animation.hpp"
#include "charts.hpp"
#include "colour_maps.hpp"
#include "io/mesh_files.hpp"
#include "io/vtu_fields.hpp"
#include "mesh/box_mesh.hpp"
#include "parallel/partition.hpp"
#include "parallel/sub_mesh.hpp"
#include "scenes.hpp"
#include "scratch_folder.hpp"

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
  static const ft::test::ScratchFolder scratch("viz");
  return scratch.path();
}

// The pixels of a PNG that differ between two pictures of the same size.
long differing_pixels(const std::string& a, const std::string& b) {
  vtkNew<vtkPNGReader> ra, rb;
  ra->SetFileName(a.c_str());
  rb->SetFileName(b.c_str());
  ra->Update();
  rb->Update();
  vtkImageData *ia = ra->GetOutput(), *ib = rb->GetOutput();
  int da[3], db[3];
  ia->GetDimensions(da);
  ib->GetDimensions(db);
  if (da[0] != db[0] || da[1] != db[1]) return -1;
  long n = 0;
  for (int y = 0; y < da[1]; ++y)
    for (int x = 0; x < da[0]; ++x) {
      auto* pa = static_cast<unsigned char*>(ia->GetScalarPointer(x, y, 0));
      auto* pb = static_cast<unsigned char*>(ib->GetScalarPointer(x, y, 0));
      n += pa[0] != pb[0] || pa[1] != pb[1] || pa[2] != pb[2];
    }
  return n;
}

// A small box mesh whose x = 0 face is the "body".
mesh::TetMesh box() {
  mesh::BoxMeshSpec s;
  s.nx = s.ny = s.nz = 6;
  s.lo = {-0.5, -0.5, -0.5};
  s.hi = {0.5, 0.5, 0.5};
  s.tag = [](const mesh::Vec3& c) { return c.x() < -0.5 + 1e-12 ? int32_t(mesh::kBody) : int32_t(mesh::kFarField); };
  return mesh::TetMesh::build(mesh::box_mesh(s), "box");
}
const flow::FreeStream kBoxStream{4.0, 15.0, ReferenceVelocity::FreeStream, flow::Gas{}};

// Density and pressure growing towards the body, per cell of m.
std::vector<flow::State> box_state(const mesh::TetMesh& m) {
  const flow::FreeStream& fs = kBoxStream;
  std::vector<flow::State> q(size_t(m.n_cells()));
  for (mesh::Index c = 0; c < m.n_cells(); ++c) {
    const double x = m.cell_centroid[c].x();
    q[c] = flow::Gas{}.conserved({1.0 + 2.0 * (0.5 - x), fs.velocity(), fs.pressure() * (1.0 + 20.0 * (0.5 - x))});
  }
  return q;
}

// The box with its fields, written as run outputs.
void write_box_run(const fs::path& d) {
  const mesh::TetMesh m = box();
  io::write_vtu_mesh((d / "mesh.vtu").string(), m.to_raw());
  io::write_volume_fields((d / "fields.vtu").string(), m, box_state(m), kBoxStream);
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
  EXPECT_GT(p.background_fraction, 0.5);    // a white page
  EXPECT_LT(p.background_fraction, 0.995);  // with something on it
}

viz::FieldView box_view(const std::string& array) {
  viz::FieldView v;
  v.array = array;
  v.title = array;
  v.width = 500;
  v.height = 400;
  v.body_radius = 5.0;
  v.mach = 4;
  v.stream_alpha_deg = 15;
  v.label_alpha_deg = 15;
  return v;
}

TEST(Viz, ChartOfOnePointAndLogAxesIsDrawn) {
  const fs::path d = scratch();
  viz::Chart c{"One point", "iteration", "residual", {{"residual", {1}, {15.7}, viz::palette(0)}}};
  c.log_y = true;
  c.series.push_back({"with zeros", {1, 2, 3}, {0.0, 1e-3, 1e-4}, viz::palette(1)});  // the zero is left out
  viz::render_chart(c, (d / "one.png").string());
  const Picture p = look((d / "one.png").string());
  EXPECT_GT(p.colours, 8u);
  EXPECT_LT(p.background_fraction, 0.995);
}

TEST(Viz, SurfaceGridAndFieldsAreDrawn) {
  const fs::path d = scratch();
  write_box_run(d);
  viz::render_surface_grid((d / "mesh.vtu").string(), "grid", (d / "grid.png").string(), 500, 400);
  viz::FieldView cp = box_view("cp");
  cp.lo = -0.2;
  cp.hi = 1.8;
  viz::render_field((d / "fields.vtu").string(), cp, (d / "cp.png").string());
  viz::render_field((d / "fields.vtu").string(), box_view("mach"), (d / "mach.png").string());  // the data's range
  for (const char* f : {"grid.png", "cp.png", "mach.png"}) {
    const Picture p = look((d / f).string());
    EXPECT_EQ(p.width, 500) << f;
    EXPECT_EQ(p.height, 400) << f;
    EXPECT_GT(p.colours, 8u) << f;
    EXPECT_LT(p.background_fraction, 0.99) << f;
  }
  // The field pictures keep white margins for the title and the scale bar (dark text on white).
  EXPECT_GT(look((d / "cp.png").string()).background_fraction, 0.1);
}

// A distributed run's fields: each rank's owned cells in a piece, the .pvtu over them. Read as one
// grid it has every cell once, and its picture is the whole file's (the points the pieces share
// are merged, so no face between pieces shows as a surface).
TEST(Viz, PiecesOfADistributedRunAreDrawnAsTheWholeField) {
  const fs::path d = scratch() / "pieces";
  fs::create_directories(d / "pieces");
  write_box_run(d);
  const mesh::TetMesh m = box();
  const std::vector<int> part = parallel::partition_cells(m, 3);
  std::vector<std::string> files;
  std::vector<io::CellArray> arrays;
  for (int p = 0; p < 3; ++p) {
    const parallel::SubMesh piece = parallel::extract_sub_mesh(m, part, p);
    files.push_back("pieces/fields_" + std::to_string(p) + ".vtu");
    arrays = io::write_volume_fields((d / files.back()).string(), piece.mesh, box_state(piece.mesh), kBoxStream,
                                     nullptr, nullptr, piece.n_owned);
  }
  io::write_pvtu((d / "fields.pvtu").string(), files, arrays);
  vtkNew<vtkXMLPUnstructuredGridReader> r;
  r->SetFileName((d / "fields.pvtu").c_str());
  r->Update();
  ASSERT_NE(r->GetOutput(), nullptr);
  EXPECT_EQ(r->GetOutput()->GetNumberOfCells(), m.n_cells());
  EXPECT_NE(r->GetOutput()->GetCellData()->GetArray("cp"), nullptr);
  viz::FieldView cp = box_view("cp");
  cp.lo = -0.2;
  cp.hi = 1.8;
  viz::render_field((d / "fields.vtu").string(), cp, (d / "whole.png").string());
  viz::render_field((d / "fields.pvtu").string(), cp, (d / "pieces.png").string());
  const long differ = differing_pixels((d / "whole.png").string(), (d / "pieces.png").string());
  EXPECT_GE(differ, 0);
  EXPECT_LT(differ, 500 * 400 / 1000) << differ << " pixels differ";
}

TEST(Viz, MissingInputIsAClearError) {
  EXPECT_THROW(viz::render_field("/nowhere/fields.vtu", box_view("cp"), "/tmp/x.png"), std::runtime_error);
  const fs::path d = scratch();
  write_box_run(d);
  try {
    viz::render_field((d / "fields.vtu").string(), box_view("entropy"), (d / "x.png").string());
    FAIL() << "no error for a missing array";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no entropy cell array"), std::string::npos) << e.what();
  }
  viz::FieldView odd = box_view("cp");
  odd.width = 501;  // video frames need even sizes
  EXPECT_THROW(viz::render_field((d / "fields.vtu").string(), odd, (d / "x.png").string()), std::invalid_argument);
}

TEST(Viz, ColourMapsArePerceptualAndRunDarkToLight) {
  for (auto map : {viz::ColourMap::viridis, viz::ColourMap::cividis}) {
    auto lut = viz::make_lookup_table(map, -1.0, 3.0);
    double lo[3], hi[3], mid[3];
    lut->GetColor(-1.0, lo);
    lut->GetColor(3.0, hi);
    lut->GetColor(1.0, mid);
    auto luma = [](const double* c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; };
    EXPECT_LT(luma(lo), 0.15);  // dark
    EXPECT_GT(luma(hi), 0.8);   // light
    EXPECT_GT(luma(mid), luma(lo));
    EXPECT_LT(luma(mid), luma(hi));
    double prev = -1;  // lightness rises monotonically (no rainbow's bands)
    for (int i = 0; i <= 40; ++i) {
      double c[3];
      lut->GetColor(-1.0 + 4.0 * i / 40, c);
      EXPECT_GE(luma(c), prev - 1e-3) << i;
      prev = luma(c);
    }
  }
  double c[3];  // viridis's ends: #440154 and #FDE725
  auto v = viz::make_lookup_table(viz::ColourMap::viridis, 0, 1);
  v->GetColor(0.0, c);
  EXPECT_NEAR(c[0], 0x44 / 255.0, 0.01);
  EXPECT_NEAR(c[2], 0x54 / 255.0, 0.01);
  v->GetColor(1.0, c);
  EXPECT_NEAR(c[1], 0xE7 / 255.0, 0.01);
}

TEST(Viz, NiceRangesAreRoundAndCoverTheValues) {
  const auto [lo, hi] = viz::nice_range(-0.0892, 1.792);
  EXPECT_DOUBLE_EQ(lo, -0.2);
  EXPECT_DOUBLE_EQ(hi, 1.8);
  const auto [a, b] = viz::nice_range(0.0, 5.0);
  EXPECT_DOUBLE_EQ(a, 0.0);
  EXPECT_DOUBLE_EQ(b, 5.0);
  const auto [c, e] = viz::nice_range(2.0, 2.0);  // a constant field still gets a range
  EXPECT_LT(c, 2.0);
  EXPECT_GT(e, 2.0);
}

TEST(Viz, AnimationFramesAndVideo) {
  const fs::path d = scratch();
  write_box_run(d);
  std::vector<viz::Frame> frames;
  for (int i = 0; i < 3; ++i) frames.push_back({(d / "fields.vtu").string(), "frame " + std::to_string(i), 15.0 + i});
  const fs::path fd = d / "frames";
  fs::remove_all(fd);
  EXPECT_EQ(viz::render_field_frames(frames, box_view("cp"), fd.string()), 3u);
  for (const char* f : {"frame_000.png", "frame_001.png", "frame_002.png"}) {
    const Picture p = look((fd / f).string());
    EXPECT_EQ(p.width, 500) << f;
    EXPECT_GT(p.colours, 8u) << f;
  }
  EXPECT_THROW(viz::render_field_frames({}, box_view("cp"), fd.string()), std::runtime_error);
  if (viz::find_ffmpeg().empty()) {
    EXPECT_THROW(viz::encode_video(fd.string(), 2, (d / "a.mp4").string()), std::runtime_error);
    GTEST_SKIP() << "ffmpeg is not installed: the video is not made";
  }
  viz::encode_video(fd.string(), 2, (d / "a.mp4").string());
  ASSERT_TRUE(fs::exists(d / "a.mp4"));
  EXPECT_GT(fs::file_size(d / "a.mp4"), 1000u);
  // A bad frame folder is an error that names the folder.
  try {
    viz::encode_video((d / "none").string(), 2, (d / "b.mp4").string());
    FAIL() << "no error for a folder without frames";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("none"), std::string::npos) << e.what();
  }
}

// The mesh study's levels, its static trims per level and its Richardson extrapolation
// (app/mesh_study.hpp), on made-up runs' rows.
#include <gtest/gtest.h>

#include "io/case_file.hpp"
#include "mesh_study.hpp"

using json = nlohmann::ordered_json;
using namespace ft::app;

namespace {
std::string error_of(const json& st) {
  try {
    mesh_study_levels("s.json", st);
    mesh_study_trim_from("s.json", st);
    if (mesh_study_trim_from("s.json", st) == "static") mesh_study_static_angles("s.json", st);
  } catch (const ft::io::CaseError& e) {
    return e.what();
  }
  return "";
}

// One steady run's row: Cm = slope (trim - alpha) on a level of n cells.
json steady_row(const std::string& level, double cells, double alpha, double trim,
                const std::string& status = "complete") {
  return {{"run", level + "_" + std::to_string(alpha)},
          {"level", level},
          {"cells", cells},
          {"status", status},
          {"alpha_deg", alpha},
          {"cm", 0.003 * (trim - alpha)},
          {"min_dihedral_deg", 13.0}};
}
}  // namespace

TEST(MeshStudy, LevelsAreNamesOrMeshKeysAndAtLeastThree) {
  const json st = {
      {"levels", {"coarse", {{"name", "r2"}, {"mesh", {{"level", "custom"}, {"size_scale", 0.8}}}}, "fine"}}};
  const auto levels = mesh_study_levels("s.json", st);
  ASSERT_EQ(levels.size(), 3u);
  EXPECT_EQ(levels[0].mesh, json({{"level", "coarse"}}));
  EXPECT_EQ(levels[1].name, "r2");
  EXPECT_EQ(levels[1].mesh["size_scale"], json(0.8));
  EXPECT_EQ(mesh_study_trim_from("s.json", st), "free");

  EXPECT_NE(error_of({{"levels", {"coarse", "medium"}}}).find("at least three"), std::string::npos);
  EXPECT_NE(error_of({{"levels", {"coarse", "medium", "coarse"}}}).find("appears twice"), std::string::npos);
  EXPECT_NE(error_of({{"levels", {"a", "b", {{"name", "c"}, {"mesh", 1}}}}}).find("\"mesh\": an object"),
            std::string::npos);
  EXPECT_NE(error_of({{"levels", {"a", "b", {{"name", "c/d"}, {"mesh", json::object()}}}}}).find("plain file name"),
            std::string::npos);
  EXPECT_NE(error_of({{"levels", {"a", "b", "c"}}, {"trim_from", "steady"}}).find("trim_from"), std::string::npos);
  EXPECT_NE(
      error_of({{"levels", {"a", "b", "c"}}, {"trim_from", "static"}, {"static_angles_deg", {24}}}).find("2 to 20"),
      std::string::npos);
  EXPECT_NE(
      error_of({{"levels", {"a", "b", "c"}}, {"trim_from", "static"}, {"static_angles_deg", {24, 24}}}).find("differ"),
      std::string::npos);
  EXPECT_NE(error_of({{"levels", {"a", "b", "c"}}, {"static_angles_deg", {22, 24}}}).find("only with"),
            std::string::npos);
  EXPECT_EQ(mesh_study_static_angles("s.json", {{"static_angles_deg", {26, 22, 24}}}),
            (std::vector<double>{22, 24, 26}));
}

TEST(MeshStudy, StaticTrimsPerLevelAndTheirExtrapolation) {
  const std::vector<MeshStudyLevel> levels{{"l1", {}}, {"l2", {}}, {"l3", {}}, {"l4", {}}};
  // Trims converging monotonically with h = N^(-1/3): 24.0 + 2 h^2 / h1^2 ... (order 2).
  const double cells[4] = {1e5, 2.2e5, 4.8e5, 1.05e6};
  double trim[4];
  for (int i = 0; i < 4; ++i) trim[i] = 24.0 + 0.5 * std::pow(cells[i] / 1e5, -2.0 / 3.0);
  json runs = json::array();
  for (int i = 0; i < 4; ++i)
    for (double a : {26.0, 22.0, 24.0}) runs.push_back(steady_row(levels[i].name, cells[i], a, trim[i]));
  const json rows = mesh_study_level_rows(levels, runs, "static");
  ASSERT_EQ(rows.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(rows[i]["alpha_deg"], json({22.0, 24.0, 26.0}));             // sorted
    EXPECT_NEAR(rows[i]["alpha_trim_deg"].get<double>(), trim[i], 1e-10);  // Cm linear: the quadratic is exact
    EXPECT_EQ(rows[i]["converged"], json(true));
  }
  const json r = mesh_study_richardson(rows);
  ASSERT_TRUE(r.is_object());
  EXPECT_EQ(r["levels"], json({"l4", "l3", "l2"}));  // the finest three
  EXPECT_NEAR(r["observed_order"].get<double>(), 2.0, 1e-6);
  EXPECT_NEAR(r["alpha_trim_extrapolated_deg"].get<double>(), 24.0, 1e-6);
  EXPECT_EQ(r["oscillatory"], json(false));

  // One unconverged angle: its level shows the Cm but has no trim, and nothing is extrapolated.
  runs[4]["status"] = "incomplete";
  const json rows2 = mesh_study_level_rows(levels, runs, "static");
  EXPECT_FALSE(rows2[1].contains("alpha_trim_deg"));
  EXPECT_TRUE(rows2[1].contains("static_trim_deg"));
  EXPECT_NE(rows2[1]["why_no_trim"].get<std::string>().find("converged"), std::string::npos);
  EXPECT_TRUE(mesh_study_richardson(rows2).is_null());
}

TEST(MeshStudy, ALevelsCostIsItsLargestRunsMemoryAndItsMeanSolveTime) {
  const std::vector<MeshStudyLevel> levels{{"l1", {}}, {"l2", {}}, {"l3", {}}};
  json runs = json::array();
  for (const auto& l : levels)
    for (double a : {22.0, 24.0, 26.0}) runs.push_back(steady_row(l.name, 1e5, a, 24.0));
  runs[0]["peak_memory_mib"] = 180.0, runs[1]["peak_memory_mib"] = 210.5, runs[2]["peak_memory_mib"] = 190.0;
  runs[0]["solve_seconds"] = 60.0, runs[1]["solve_seconds"] = 90.0, runs[2]["solve_seconds"] = 120.0;
  runs[3]["solve_seconds"] = 10.0;  // l2: one run timed, none with its memory (an older summary)
  runs[4]["solve_seconds"] = 1000.0, runs[4]["status"] = "incomplete";  // unconverged: not a converged angle's time
  const json rows = mesh_study_level_rows(levels, runs, "static");
  EXPECT_EQ(rows[0]["peak_memory_mib"], json(210.5));
  EXPECT_DOUBLE_EQ(rows[0]["solve_seconds_per_run"].get<double>(), 90.0);
  EXPECT_FALSE(rows[1].contains("peak_memory_mib"));
  EXPECT_DOUBLE_EQ(rows[1]["solve_seconds_per_run"].get<double>(), 10.0);
  EXPECT_FALSE(rows[2].contains("solve_seconds_per_run"));
}

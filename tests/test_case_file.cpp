// Case files: validated on load, with errors that name the file and the key.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/case_file.hpp"
#include "io/case_schema.hpp"

using ft::io::Case;
using ft::io::CaseError;
using ft::io::parse_case;

namespace {
const std::string kMinimal = R"({"flow": {"reference_velocity": "freestream"}})";

// The message of the CaseError that parsing `text` throws ("" if none).
std::string error_of(const std::string& text) {
  try {
    parse_case(text, "cases/x.json");
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(CaseFile, DefaultsComeFromTheSchemaAndAreEchoed) {
  const Case c = parse_case(kMinimal, "cases/minimal.json");
  EXPECT_EQ(c.name, "minimal");
  EXPECT_EQ(c.geometry.body, ft::Body::Capsule);
  EXPECT_DOUBLE_EQ(c.flow.mach, 4.0);
  EXPECT_DOUBLE_EQ(c.geometry.center_of_gravity.z(), -0.035);
  EXPECT_EQ(c.mesh.level, ft::MeshLevel::Medium);
  EXPECT_DOUBLE_EQ(c.mesh.size_scale, 1.0);
  EXPECT_EQ(c.output.dir, "reports/runs/minimal");
  // Every schema key is in the echo, with the value in use.
  for (const auto& k : ft::io::case_schema()) {
    const nlohmann::ordered_json* node = &c.resolved;
    std::string path = k.path, part;
    size_t pos;
    while ((pos = path.find('.')) != std::string::npos) {
      node = &node->at(path.substr(0, pos));
      path = path.substr(pos + 1);
    }
    EXPECT_TRUE(node->contains(path)) << k.path << " missing from the echo";
  }
  EXPECT_EQ(c.resolved["flow"]["reference_velocity"], "freestream");
  EXPECT_EQ(c.resolved["mesh"]["size_scale"], 1.0);
}

// The key table binds every key to a member both ways: the typed options, written back as JSON,
// are the echo (every key, each value equal). A case with every choice away from its default, so
// that a key bound to the wrong member of the same type shows.
TEST(CaseFile, EveryKeyReadsIntoItsMemberAndBack) {
  const Case defaults = parse_case(kMinimal, "cases/minimal.json");
  const Case varied = parse_case(R"({"name": "varied", "geometry": {"body": "sphere", "capsule": {"aft": "flat"}},
      "mesh": {"level": "custom", "size_scale": 0.7, "outflow_plane_x": 0.5},
      "flow": {"reference_velocity": "sound", "flux": "steger_warming", "limiter": "venkatakrishnan",
               "limiter_scope": "cell", "velocity_limiting": "vector", "limiter_epsilon": "local",
               "limiter_switches": "smooth", "reconstructed_variables": "conserved",
               "nodal_weights": "inverse_distance", "energy_fade": false, "mach": 6.5, "alpha_deg": 21.25},
      "steady": {"solver": "newton", "start_from": "a/steady_start.bin", "max_iterations": 1234},
      "dynamics": {"mode": "prescribed", "damping": "optimal", "time_integration": "explicit",
                   "inner_solver": "lu_sgs", "inner_limiter": "live", "trim_criterion": "fit",
                   "mesh_motion": "rigid", "spring_model": "torsional", "prescribed_shape": "smooth_start",
                   "max_steps": 77},
      "trim": {"start": "case", "slope_per_rad": -0.1}, "output": {"dir": "out/v"}})",
                                 "<string>");
  for (const Case* c : {&defaults, &varied}) {
    const nlohmann::ordered_json back = ft::io::case_json(*c);
    for (const auto& k : ft::io::case_schema()) {
      const nlohmann::ordered_json* want = ft::io::find_key(c->resolved, k.path);
      const nlohmann::ordered_json* got = ft::io::find_key(back, k.path);
      ASSERT_TRUE(want && got) << k.path;
      EXPECT_EQ(*got, *want) << c->name << ": " << k.path;
    }
  }
  EXPECT_EQ(varied.dynamics.damping_rule, ft::DampingRule::Optimal);
  EXPECT_EQ(varied.flow.limiter, ft::LimiterKind::Venkatakrishnan);
  EXPECT_EQ(varied.mesh.outflow_plane_x, 0.5);
  EXPECT_EQ(varied.steady.max_iterations, 1234);
  // A word and its enumerator are declared side by side: each word names its own value.
  for (size_t i = 0; i < ft::OptionWords<ft::BodyMotion>::words.size(); ++i)
    EXPECT_EQ(ft::word(*ft::from_word<ft::BodyMotion>(ft::OptionWords<ft::BodyMotion>::words[i])),
              ft::OptionWords<ft::BodyMotion>::words[i]);
  EXPECT_FALSE(ft::from_word<ft::BodyMotion>("Free"));
}

TEST(CaseFile, NamedLevelsSetTheSizeScale) {
  const Case coarse = parse_case(R"({"mesh": {"level": "coarse"}, "flow": {"reference_velocity": "sound"}})", "a.json");
  const Case fine = parse_case(R"({"mesh": {"level": "fine"}, "flow": {"reference_velocity": "sound"}})", "a.json");
  EXPECT_NEAR(coarse.mesh.size_scale, std::cbrt(2.0), 1e-15);
  EXPECT_NEAR(fine.mesh.size_scale, 1 / std::cbrt(2.0), 1e-15);
  const Case custom = parse_case(
      R"({"mesh": {"level": "custom", "size_scale": 0.5}, "flow": {"reference_velocity": "sound"}})", "a.json");
  EXPECT_DOUBLE_EQ(custom.mesh.size_scale, 0.5);
  EXPECT_NE(error_of(R"({"mesh": {"level": "fine", "size_scale": 0.5}, "flow": {"reference_velocity": "sound"}})")
                .find("only used with mesh.level \"custom\""),
            std::string::npos);
}

TEST(CaseFile, ARunsEchoOfANamedLevelReadsBackAsTheSameCase) {
  // The echo holds the level's scale (a double through text); another scale is still an error.
  const Case coarse = parse_case(R"({"mesh": {"level": "coarse"}, "flow": {"reference_velocity": "sound"}})", "a.json");
  const Case again = parse_case(coarse.resolved.dump(), "case.json");
  EXPECT_EQ(again.resolved, coarse.resolved);
  nlohmann::ordered_json other = coarse.resolved;
  other["mesh"]["size_scale"] = 1.0;
  EXPECT_THROW(parse_case(other.dump(), "case.json"), CaseError);
}

TEST(CaseFile, UnknownKeyIsNamedWithASuggestion) {
  const std::string e = error_of(R"({"flow": {"mahc": 4, "reference_velocity": "freestream"}})");
  EXPECT_NE(e.find("cases/x.json"), std::string::npos) << e;
  EXPECT_NE(e.find("\"flow.mahc\""), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean \"mach\""), std::string::npos) << e;
  const std::string top = error_of(R"({"dynamic": {}, "flow": {"reference_velocity": "freestream"}})");
  EXPECT_NE(top.find("did you mean \"dynamics\""), std::string::npos) << top;
}

TEST(CaseFile, WrongTypeIsNamed) {
  const std::string e = error_of(R"({"flow": {"mach": "four", "reference_velocity": "freestream"}})");
  EXPECT_NE(e.find("\"flow.mach\""), std::string::npos) << e;
  EXPECT_NE(e.find("expected number"), std::string::npos) << e;
  EXPECT_NE(error_of(R"({"flow": {"order": 1.5, "reference_velocity": "freestream"}})").find("expected integer"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"flow": 4})").find("expected an object"), std::string::npos);
  EXPECT_NE(error_of(R"({"geometry": {"center_of_gravity": [1, 2]}, "flow": {"reference_velocity": "sound"}})")
                .find("array of 3 numbers"),
            std::string::npos);
}

TEST(CaseFile, OutOfRangeIsNamed) {
  const std::string e = error_of(R"({"flow": {"mach": -1, "reference_velocity": "freestream"}})");
  EXPECT_NE(e.find("\"flow.mach\""), std::string::npos) << e;
  EXPECT_NE(e.find("> 0"), std::string::npos) << e;
  EXPECT_NE(error_of(R"({"mesh": {"farfield_radius": 0.5}, "flow": {"reference_velocity": "sound"}})")
                .find("\"mesh.farfield_radius\""),
            std::string::npos);
  const std::string c = error_of(R"({"flow": {"flux": "vanleer", "reference_velocity": "freestream"}})");
  EXPECT_NE(c.find("did you mean \"van_leer\""), std::string::npos) << c;
}

TEST(CaseFile, SmoothLimiterSwitchesNeedTheCellScopeVenkatakrishnan) {
  const std::string e = error_of(R"({"flow": {"limiter_switches": "smooth", "reference_velocity": "freestream"}})");
  EXPECT_NE(e.find("\"flow.limiter_switches\""), std::string::npos) << e;
  EXPECT_NE(e.find("\"minmod\" and \"face\""), std::string::npos) << e;
  EXPECT_EQ(error_of(R"({"flow": {"limiter_switches": "smooth", "limiter": "venkatakrishnan",
                               "limiter_scope": "cell", "reference_velocity": "freestream"}})"),
            "");
}

TEST(CaseFile, GmshGeneratorRefusesTheCgalMesherKeys) {
  for (const char* key : {"odt_iterations\": 5", "sliver_bound_deg\": 10", "outflow_plane_x\": 0.5"}) {
    const std::string e = error_of(std::string(R"({"mesh": {"generator": "gmsh", ")") + key +
                                   R"(}, "flow": {"reference_velocity": "freestream"}})");
    EXPECT_NE(e.find("\"mesh." + std::string(key).substr(0, std::string(key).find('"')) + "\""), std::string::npos)
        << e;
    EXPECT_NE(e.find("does not use it"), std::string::npos) << e;
  }
  EXPECT_EQ(error_of(R"({"mesh": {"generator": "gmsh", "odt_iterations": 0, "shoulder_edges": 21},
                        "flow": {"reference_velocity": "freestream"}})"),
            "");
  EXPECT_EQ(error_of(R"({"mesh": {"odt_iterations": 5}, "flow": {"reference_velocity": "freestream"}})"), "");
}

TEST(CaseFile, MissingRequiredKeyAndBadJsonAreErrors) {
  const std::string e = error_of("{}");
  EXPECT_NE(e.find("\"flow.reference_velocity\""), std::string::npos) << e;
  EXPECT_NE(e.find("missing"), std::string::npos) << e;
  const std::string j = error_of("{\"flow\": {\n  \"mach\": 4,,\n}}");
  EXPECT_NE(j.find("cases/x.json: not valid JSON"), std::string::npos) << j;
  EXPECT_NE(j.find("line 2"), std::string::npos) << j;
  EXPECT_NE(error_of("[1, 2]").find("must hold a JSON object"), std::string::npos);
  EXPECT_THROW(ft::io::load_case("/nonexistent/case.json"), CaseError);
}

TEST(CaseFile, OutflowPlaneIsOptionalAndChecked) {
  const std::string base = R"({"flow": {"reference_velocity": "freestream"}, "geometry": {"body": "cone"}, "mesh": )";
  EXPECT_FALSE(ft::io::parse_case(base + R"({}})", "a.json").mesh.outflow_plane_x.has_value());
  EXPECT_FALSE(ft::io::parse_case(base + R"({"outflow_plane_x": null}})", "a.json").mesh.outflow_plane_x.has_value());
  EXPECT_EQ(*ft::io::parse_case(base + R"({"outflow_plane_x": 0.9}})", "a.json").mesh.outflow_plane_x, 0.9);
  try {
    ft::io::parse_case(base + R"({"outflow_plane_x": "far"}})", "a.json");
    FAIL() << "a string was accepted";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("mesh.outflow_plane_x"), std::string::npos) << e.what();
  }
}

TEST(CaseFile, RelativeMeshFileIsRelativeToTheCaseFile) {
  const Case c = parse_case(R"({"mesh": {"file": "../meshes/m.msh"}, "flow": {"reference_velocity": "sound"}})",
                            "cases/studies/a.json");
  EXPECT_EQ(c.mesh.file, "cases/meshes/m.msh");
}

TEST(CaseFile, EveryShippedCaseFileLoads) {
  int n = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(FREETRIM_SOURCE_DIR "/cases")) {
    if (entry.path().extension() != ".json") continue;
    if (entry.path().filename().string().rfind("study_", 0) == 0) continue;  // studies, not cases
    EXPECT_NO_THROW(ft::io::load_case(entry.path().string())) << entry.path();
    ++n;
  }
  EXPECT_GE(n, 5);
}

TEST(CaseFile, SuggestionsNeedAReasonableMatch) {
  EXPECT_EQ(ft::io::closest_name("mahc", {"mach", "gamma"}), "mach");
  EXPECT_EQ(ft::io::closest_name("zzzzzz", {"mach", "gamma"}), "");
}

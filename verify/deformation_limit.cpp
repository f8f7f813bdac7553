// Mesh quality under deformation: the body of the capsule mesh turned about the centre of gravity
// from 0 to 40 deg in small increments (as a run would, 4 Jacobi iterations each, warm-started,
// stiffness recomputed every 20 increments), the interior following by plain linear springs,
// torsional springs, or the note's full model (eqs. 1-2). At every 5 deg: the smallest dihedral
// angle and the smallest ratio of a cell's volume to its initial volume; and the first angle at
// which a cell inverts. The note's model must keep every cell valid to at least 25 deg; so must the
// mesh motion the note cases use (cases/note_case3.json: the note's model with the rigid core of
// dynamics.rigid_core_radius about the centre of gravity, motion/spring_analogy.hpp), the row
// "note_rigid_core".
#include <cmath>
#include <iomanip>
#include <iostream>

#include "case_geometry.hpp"
#include "io/case_file.hpp"
#include "mesh/quality.hpp"
#include "motion/rigid_motion.hpp"
#include "motion/spring_analogy.hpp"
#include "verification.hpp"

namespace ft::verify {

nlohmann::ordered_json deformation_limit(const Options& opt) {
  const std::string level = opt.level.empty() ? "medium" : opt.level;
  const double increment_deg = 0.25, required_deg = 25.0;
  const io::Case c = io::reference_capsule_case(level);
  const mesh::TetMesh m0 = mesh::TetMesh::build(meshgen::generate_mesh(c), "capsule " + level);
  const mesh::Vec3 cg = c.geometry.center_of_gravity;
  std::cout << "deformation-limit: body of the " << level << " capsule mesh (" << m0.n_cells()
            << " cells) turned to 40 deg in " << increment_deg << " deg increments\n";
  nlohmann::ordered_json out{{"name", "deformation-limit"},
                             {"level", level},
                             {"cells", m0.n_cells()},
                             {"required_valid_to_deg", required_deg}};
  const double core = io::load_case(validation_case("note_case3.json")).dynamics.rigid_core_radius;
  bool passed = true;
  const std::pair<std::string, motion::SpringModel> models[] = {{"linear", motion::SpringModel::Linear},
                                                                {"torsional", motion::SpringModel::Torsional},
                                                                {"note", motion::SpringModel::Note},
                                                                {"note_rigid_core", motion::SpringModel::Note}};
  for (const auto& [model, spring_model] : models) {
    const bool cored = model == "note_rigid_core";
    if (cored && !(core > 0)) continue;  // the note cases use no core: the note row is theirs
    motion::SpringAnalogy springs(m0, spring_model, mesh::kBody, 4, 20, {cg, cored ? core : 0.0});
    mesh::TetMesh m = m0;
    std::vector<mesh::Vec3> x;
    double first_invalid = NAN;
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    std::cout << "  " << model << " springs" << (cored ? " (core radius " + std::to_string(core) + " D)" : "") << ":\n";
    const int n = int(std::lround(40.0 / increment_deg));
    for (int i = 1; i <= n; ++i) {
      const double deg = i * increment_deg, th = deg * M_PI / 180.0;
      springs.deform([&](const mesh::Vec3& p) -> mesh::Vec3 { return motion::pitched(p, cg, th) - p; }, x);
      m.x = x;
      m.update_geometry();
      double ratio = 1e300;
      for (mesh::Index k = 0; k < m.n_cells(); ++k) ratio = std::min(ratio, m.volume[k] / m0.volume[k]);
      if (ratio <= 0 && std::isnan(first_invalid)) first_invalid = deg;
      if (i % int(std::lround(5.0 / increment_deg)) == 0) {
        const mesh::QualitySummary q = mesh::mesh_quality(m);
        rows.push_back({{"angle_deg", deg}, {"min_dihedral_deg", q.min_dihedral_deg}, {"min_volume_ratio", ratio}});
        std::cout << "    " << std::setw(4) << deg << " deg: min dihedral " << std::setw(9) << q.min_dihedral_deg
                  << " deg, min volume ratio " << ratio << (ratio <= 0 ? "  (inverted)" : "") << "\n"
                  << std::flush;
      }
    }
    std::cout << "    first inverted cell at: "
              << (std::isnan(first_invalid) ? std::string("none up to 40 deg") : std::to_string(first_invalid) + " deg")
              << "\n";
    out["models"][model] = {
        {"table", rows},
        {"rigid_core_radius", cored ? core : 0.0},
        {"first_invalid_angle_deg",
         std::isnan(first_invalid) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(first_invalid)}};
    if (model == "note" || cored) passed = passed && (std::isnan(first_invalid) || first_invalid > required_deg);
  }
  nlohmann::ordered_json first = nlohmann::ordered_json::object();
  for (const auto& [model, v] : out["models"].items()) first[model] = v["first_invalid_angle_deg"];
  out["criterion"] = "the note's spring model" +
                     std::string(core > 0 ? ", and the note cases' with its rigid core," : "") +
                     " keeps every cell valid beyond " + criterion_number(required_deg) +
                     " deg (measured: the first angle with an inverted cell, per model; null: none)";
  out["measured"] = first;
  out["passed"] = passed;
  std::cout << "  " << (passed ? "PASSED" : "FAILED") << ": the note's model keeps every cell valid to " << required_deg
            << " deg" << (core > 0 ? ", with and without the note cases' rigid core" : "") << "\n";
  return out;
}

}  // namespace ft::verify

#pragma once
// `freetrim adapt`: a mesh adapted to converged steady flows (meshgen/adaptation.hpp).
//
// Takes the folders of one or more steady runs on one mesh (their mesh.ftm, case.json and
// steady_start.bin), computes the Hessian-based size field of the chosen variable (the largest
// Hessian of the flows at each point), and writes into the output folder size_field.bin, the
// adapted case (case.json: the first run's case with mesh.size_field set) and its mesh
// (mesh/, as `freetrim mesh` writes it), study.json (the static trim on the adapted mesh at the
// runs' angles: a one-variant study) and adapt.json: the figures. The adapted case's runs
// adapt again in the same way: a size field's own background is the mesh it was computed on.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ft::app {

struct AdaptArgs {
  std::vector<std::string> runs;
  double cells = 0;                   // target cell count
  std::string variable = "mach";      // mach | density | pressure
  double error_norm = 2;              // p of the L^p interpolation error (0: infinity)
  double min_size = 0, max_size = 0;  // 0: a quarter of the background's smallest bound / its largest
  double gradation = 0;               // 0: the runs' mesh's own, mesh.growth times mesh.size_scale
  bool coarsen = false;               // false: no size above the background's bound
  double body_faces = 0;              // > 0: the body's triangles, sized by the wall pressure (body_sizes)
  std::string out;
};

nlohmann::ordered_json run_adapt(const AdaptArgs& a);

}  // namespace ft::app

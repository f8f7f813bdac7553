#pragma once
// The verification programs, reachable as `freetrim verify NAME`. Each prints what it compares
// and returns a JSON summary with at least "name", "passed" and its figures.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "flow/gas.hpp"
#include "flow/residual.hpp"
#include "io/case_file.hpp"
#include "run/steady.hpp"

namespace ft::verify {

struct Options {
  std::string level;    // mesh level ("" = the verification's default)
  long steps = 0;       // time steps / iterations (0 = the verification's default)
  std::string out_dir;  // uniqueness: where its flows go as .vtu files ("" = none)
  int order = 2;        // uniqueness: flow.order of the solves from the four starts (the starts stay second order)
  std::vector<std::string> studies;  // mesh-families: the mesh-study folders to compare; adaptation: uniform, adapted
  std::string flux;                  // consistency, uniqueness: flow.flux in place of note case 3's ("" = the case's)
};

std::vector<std::string> names();
// The path of cases/NAME in the source tree (the validation cases the programs run).
std::string validation_case(const std::string& name);
// A number as a check's criterion text shows it (printf's %g: 1e-08, 0.01, 25). Each check writes
// its "criterion" (what passing means, with its thresholds) and "measured" into its result; the
// reports show them as they are.
std::string criterion_number(double v);
// Its JSON, for a verification to patch (throws io::CaseError if it cannot be read or parsed).
nlohmann::json validation_case_json(const std::string& name);
// Note case 3's JSON with the options' flux where one is given (the checks that run its keys).
nlohmann::json note_case3_json(const Options& opt);
// Throws std::invalid_argument for an unknown name.
nlohmann::ordered_json run(const std::string& name, const Options& opt);

// Where two flows on one mesh differ most: the largest |p_b - p_a| over the cells, relative to the
// largest |p_a|, and its cell.
struct PressureDifference {
  double relative = 0;
  long cell = 0;
};
PressureDifference largest_pressure_difference(const flow::Gas& gas, const std::vector<flow::State>& a,
                                               const std::vector<flow::State>& b);

// The trim solver (dynamics.mode "trim", run/trim_driver.hpp) on residual's mesh, as `freetrim run`
// takes it: from the free stream at the modified-Newtonian estimate's trim, with its slope, unless
// the case gives them. q is set to that start and ends as the converged flow at the trim.
struct TrimSolution {
  double alpha_deg = NAN;      // the trim: the last angle corrected by its Cm over the slope
  double slope_per_rad = NAN;  // the driver's last slope
  long moves = 0;              // angle updates
  bool converged = false;      // the angle's search ended and the residual met its target
  run::SteadyResult steady;
};
TrimSolution solve_trim(flow::Residual& residual, std::vector<flow::State>& q, const io::Case& c);

// The study.json of a `freetrim study` folder, of the given kind; a missing, malformed or other
// study throws std::runtime_error naming the check (`check`) and the file.
nlohmann::ordered_json read_study(const std::string& check, const std::string& folder, const std::string& kind);

// The verifications.
nlohmann::ordered_json freestream_fixed(const Options& opt);
nlohmann::ordered_json mms(const Options& opt);
nlohmann::ordered_json cone(const Options& opt, double half_angle_deg);
nlohmann::ordered_json sphere(const Options& opt);
// Free stream on moving meshes (three motions, GCL on and off); gcl_only: the GCL residual alone.
nlohmann::ordered_json freestream_moving(const Options& opt, bool gcl_only);
nlohmann::ordered_json deformation_limit(const Options& opt);
// Observed temporal order of the dual-time scheme under prescribed pitching.
nlohmann::ordered_json temporal_order(const Options& opt);
// Free-oscillation trim against the rigid-mesh mode and the force-measuring method.
nlohmann::ordered_json consistency(const Options& opt);
// One steady flow with the stream turned and with the mesh turned rigidly: the same to round-off.
nlohmann::ordered_json frame_invariance(const Options& opt);
// One angle's steady flow from four starts (free stream, 2 deg above and below, a free run): one Cm.
nlohmann::ordered_json uniqueness(const Options& opt);
// The trim solver's angle against the static trim of three steady angles around it, and its cost.
nlohmann::ordered_json trim_solver(const Options& opt);
// The extrapolated trims of two or more mesh studies (opt.studies) agree within their GCIs.
nlohmann::ordered_json mesh_families(const Options& opt);
// Free (c = 0) and forced oscillations at reduced frequencies 0.02-0.2: their pitch-damping sums
// agree within 10 % at each frequency.
nlohmann::ordered_json pitch_damping(const Options& opt);
// An adapted mesh's static trim against the finest uniform level's (--studies UNIFORM ADAPTED).
nlohmann::ordered_json adaptation(const Options& opt);

}  // namespace ft::verify

#pragma once
// The mesh study of `freetrim study` (kind "mesh"): its levels, its runs' cases, and the trim of
// each level with the Richardson extrapolation over the finest three.
//
// A level is a mesh level's name ("coarse") or an object {"name": "r2", "mesh": {...}} whose mesh
// keys are merged into the base case's (a family of its own: size_scale, shoulder_edges, ...).
// The trim of a level comes from
//   "trim_from": "free"    one free oscillation to trim (the run's alpha_trim_deg), or
//   "trim_from": "static"  steady solutions at each of static_angles_deg (dynamics.mode "fixed"),
//                          their Cm interpolated to zero (run/static_trim.hpp: the quadratic
//                          through three angles around the + to - change).
// A level has a trim only when each of its runs met its criterion (a free run its trim criterion,
// a steady one its convergence target: status "complete").
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ft::app {

struct MeshStudyLevel {
  std::string name;
  nlohmann::ordered_json mesh;  // merged into the base case's "mesh" (for a name: {"level": name})
};

// The levels of study file `path` (at least three, names unique and plain); CaseError naming the
// file and the key otherwise.
std::vector<MeshStudyLevel> mesh_study_levels(const std::string& path, const nlohmann::ordered_json& study);

// "free" or "static" (CaseError for another value, or for static_angles_deg with "free").
std::string mesh_study_trim_from(const std::string& path, const nlohmann::ordered_json& study);

// The angles of a static mesh study, ascending (at least two, distinct, within -180 .. 180).
std::vector<double> mesh_study_static_angles(const std::string& path, const nlohmann::ordered_json& study);

// study.json's "levels" (one row per level: cells, mesh quality, its runs' Cm or trim, the
// level's trim and whether it has one, its cost: the largest run's peak memory and the mean
// solve time of a run) from the runs' rows ("level", "cells", "status", "alpha_trim_deg",
// "criterion_met", "peak_memory_mib", "solve_seconds", and for static runs "alpha_deg", "cm",
// "min_dihedral_deg", "shoulder_edges_along"), in the levels' order.
nlohmann::ordered_json mesh_study_level_rows(const std::vector<MeshStudyLevel>& levels,
                                             const nlohmann::ordered_json& runs, const std::string& trim_from);

// The Richardson extrapolation over the finest three levels by cell count, when every level has a
// trim (else null): ratios, observed order, extrapolated trim, GCI, oscillatory.
nlohmann::ordered_json mesh_study_richardson(const nlohmann::ordered_json& level_rows);

}  // namespace ft::app

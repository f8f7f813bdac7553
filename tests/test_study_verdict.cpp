// A study passes on its criterion, not because its runs finished (app/study_verdict.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "study_verdict.hpp"

using ft::app::study_verdict;
using json = nlohmann::ordered_json;

namespace {
json study(const std::string& kind, double spread, const std::string& status = "complete") {
  return {{"kind", kind}, {"status", status}, {"runs", json::array()}, {"runs_failed", 0}, {"trim_spread_deg", spread}};
}
json mesh_study(double gci_deg, bool oscillatory) {
  json s = study("mesh", 0.5);
  s["richardson"] = {{"alpha_trim_extrapolated_deg", 24.1},
                     {"gci_fine_deg", gci_deg},
                     {"oscillatory", oscillatory},
                     {"r21", 1.35},
                     {"r32", 1.33}};
  s["levels"] = {{{"level", "a"}, {"cells", 80000}, {"min_dihedral_deg", 13.1}},
                 {{"level", "b"}, {"cells", 190000}, {"min_dihedral_deg", 12.4}},
                 {{"level", "c"}, {"cells", 420000}, {"min_dihedral_deg", 12.9}},
                 {{"level", "d"}, {"cells", 1000000}, {"min_dihedral_deg", 13.0}}};
  return s;
}
}  // namespace

TEST(StudyVerdict, TheFiveCasesPassOnlyWithinTheirSpread) {
  EXPECT_TRUE(study_verdict(study("cases", 0.0158)).passed);
  EXPECT_FALSE(study_verdict(study("cases", 0.03)).passed);  // finished, but not repeated well enough
  EXPECT_EQ(study_verdict(study("cases", 0.03)).measured, json(0.03));
}

TEST(StudyVerdict, InitialAnglesPassOnlyWithinTheirSpread) {
  EXPECT_TRUE(study_verdict(study("initial_angle", 0.04)).passed);
  EXPECT_FALSE(study_verdict(study("initial_angle", 0.258)).passed);
}

TEST(StudyVerdict, ARunThatDidNotMeetItsCriterionFailsTheStudy) {
  // A limit cycle leaves the study "incomplete" (app/study.cpp counts only met criteria).
  EXPECT_FALSE(study_verdict(study("cases", 0.001, "incomplete")).passed);
  EXPECT_FALSE(study_verdict(study("initial_angle", 0.001, "interrupted")).passed);
}

TEST(StudyVerdict, AMeshStudyPassesOnlyMonotoneWithASmallGci) {
  EXPECT_TRUE(study_verdict(mesh_study(0.2, false)).passed);
  EXPECT_FALSE(study_verdict(mesh_study(0.2, true)).passed);  // oscillatory: no trustworthy extrapolation
  EXPECT_FALSE(study_verdict(mesh_study(1.345, false)).passed);
  json no_richardson = study("mesh", 0.1);  // fewer than three levels met their criterion
  EXPECT_FALSE(study_verdict(no_richardson).passed);
}

TEST(StudyVerdict, AMeshStudyFailsOnLevelsTooCloseOrOnSlivers) {
  json close = mesh_study(0.2, false);
  close["richardson"]["r21"] = 1.26;  // 2^(1/3): the named levels' ratio, below Celik's 1.3
  EXPECT_FALSE(study_verdict(close).passed);
  json slivers = mesh_study(0.2, false);
  slivers["levels"][1]["min_dihedral_deg"] = 9.5;
  EXPECT_FALSE(study_verdict(slivers).passed);
  EXPECT_EQ(study_verdict(slivers).measured[5], json(9.5));
  // A coarsest level beyond the finest three, too close to the next: r21 and r32 are Celik's, the
  // fourth level adds nothing.
  json crowded = mesh_study(0.2, false);
  crowded["levels"][0]["cells"] = 110000;  // (190000 / 110000)^(1/3) = 1.20
  EXPECT_FALSE(study_verdict(crowded).passed);
  EXPECT_NEAR(study_verdict(crowded).measured[6].get<double>(), 1.1998, 1e-4);
  EXPECT_NEAR(study_verdict(mesh_study(0.2, false)).measured[6].get<double>(), std::cbrt(420000.0 / 190000.0),
              1e-12);  // the smallest of 1.334, 1.303, 1.335
}

TEST(StudyVerdict, ShortRunsOnlyHaveToEndWithoutFailing) {
  json s = study("cases", 5.0, "incomplete");
  s["max_steps"] = 6;
  EXPECT_TRUE(study_verdict(s).passed);
  s["runs_failed"] = 1;
  EXPECT_FALSE(study_verdict(s).passed);
}

// Richardson extrapolation and the GCI (app/grid_convergence.hpp): a quantity that converges as
// phi = phi_exact + C h^p on three meshes of unequal refinement ratios gives back p and
// phi_exact; with differences of changing sign it says the convergence is oscillatory.
#include <gtest/gtest.h>

#include <cmath>

#include "grid_convergence.hpp"

using ft::app::grid_convergence;

TEST(GridConvergence, RecoversTheOrderAndTheLimit) {
  const double n1 = 200000, n2 = 100000, n3 = 40000;  // r21 = 1.26, r32 = 1.36
  auto phi = [](double n) { return 20.4 + 35.0 * std::pow(std::cbrt(1.0 / n), 2.0); };
  const auto g = grid_convergence(phi(n1), phi(n2), phi(n3), n1, n2, n3);
  EXPECT_TRUE(g.converged);
  EXPECT_FALSE(g.oscillatory);
  EXPECT_NEAR(g.observed_order, 2.0, 1e-8);
  EXPECT_NEAR(g.extrapolated, 20.4, 1e-9);
  // GCI_fine = 1.25 |phi1 - phi2| / |phi1| / (r21^p - 1)
  EXPECT_NEAR(g.gci_fine, 1.25 * std::abs(phi(n1) - phi(n2)) / phi(n1) / (std::pow(g.r21, 2.0) - 1), 1e-12);
}

TEST(GridConvergence, FlagsOscillatoryConvergence) {
  const auto g = grid_convergence(20.0, 20.1, 19.9, 8, 4, 2);
  EXPECT_TRUE(g.oscillatory);
}

TEST(GridConvergence, NoChangeMeansNoExtrapolation) {
  const auto g = grid_convergence(20.0, 20.0, 20.0, 8, 4, 2);
  EXPECT_TRUE(std::isnan(g.observed_order));
}

#pragma once
// A manufactured solution of the 3-D Euler equations in the style of Roy, Nelson, Smith & Ober
// (Int. J. Numer. Meth. Fluids 44, 2004; 3-D form in Roy, Smith & Ober, AIAA 2002-3110): every
// primitive variable is a constant plus sines and cosines in x, y and z. The constants make the
// flow supersonic in every coordinate direction (|u|, |v|, |w| > c) on the unit cube, like
// Roy's supersonic case, nondimensionalised with rho_0 and u_0.
//
// The source term S = div F(Q_m) is computed exactly by forward-mode automatic differentiation
// (Eigen's AutoDiffScalar) of the flux, not by hand-derived formulas.
#include "flow/gas.hpp"

namespace ft::verify {

struct ManufacturedSolution {
  flow::Gas gas{1.4};
  flow::Primitive primitive(const flow::Vec3& x) const;
  flow::State state(const flow::Vec3& x) const { return gas.conserved(primitive(x)); }
  flow::State source(const flow::Vec3& x) const;
};

}  // namespace ft::verify

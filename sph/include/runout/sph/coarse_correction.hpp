#pragma once
// How the coarse level of the viscous step's coupled preconditioner (aggregation_cg.hpp,
// solve_block) enters M2, with Q = P2 A2_c^-1 P2^T its coarse correction
// (doc/decisions/0037-viscous-multiplicative-coarse-correction.md):
//   additive:        M2^-1 = D2^-1 + Q;
//   multiplicative:  the symmetric two-grid cycle with one Jacobi sweep on the Morris blocks
//                    A_d = blockdiag(A_x, A_z) before and after the coarse correction,
//     z1 = D2^-1 r,   z2 = z1 + Q (r - A_d z1),   z = z2 + D2^-1 (r - A_d z2),
//   i.e. M2^-1 = D2^-1 (2 D2 - A_d) D2^-1 + (I - D2^-1 A_d) Q (I - A_d D2^-1) (the two-grid cycle
//   of Saad 2003 §13.4, with the smoother's operator A_d in place of K = A_d + C: the coupling C is
//   left to the Krylov method and to the coarse space). It is symmetric when A_d is (the planar
//   step with equal particle masses, which its CG assumes anyway), and positive definite when Q is
//   positive semi-definite and 2 D2 - A_d positive definite. That holds for the planar Morris
//   blocks I - dt L_eta, strictly diagonally dominant with a positive diagonal (Gershgorin),
//   whatever C is and however old the kept Q is. The axisymmetric blocks (BiCGSTAB) need not be
//   diagonally dominant next to the axis (an axis ghost's weight can be negative), so there the
//   cycle comes without that argument; it is measured to converge, in half the iterations. It
//   costs two products with A_d per application and none with C.

namespace runout::sph {

enum class CoarseCorrection { additive, multiplicative };

}  // namespace runout::sph

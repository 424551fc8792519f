#pragma once
// Solution of the BEM equations of one section (thesis sec. 3.1) with a deterministic choice
// among several solutions.
//
// A solution with lambda_p > 0 and inflow angle phi satisfies f1 = f2 = 0 exactly when
//   lambda_p A(phi) = lambda_x |sin phi| F,  lambda_p B(phi) = lambda_t |sin phi| F,
//   A = |sin phi| sin phi F - sigma ct / 4,   B = |sin phi| cos phi F + sigma cq / 4,
// (eqs. 2.50-2.51 divided by lambda_p), i.e. when the vectors (A, B) and (lambda_x, lambda_t)
// are parallel and point the same way: R(phi) = lambda_x B - lambda_t A = 0 with
// lambda_x A + lambda_t B > 0. This is the one-unknown form of Ning (2014) for the thesis
// variables; it has no singularity and brackets every solution.
//
// Rule for several solutions (reading notes): the solution taken is the one whose phi lies
// nearest to the undisturbed inflow angle phi0 = atan2(lambda_x, lambda_t), i.e. the least
// induced state, found by stepping outwards from phi0 in 1 deg steps on both sides (the + side
// first at equal distance). By default (RootSearch::scan) two solutions within one step, where R
// keeps its sign at both of the step's ends, are not resolved; RootSearch::resolve_pairs searches
// every step before the root that it cannot show root-free, down to 1/64 of a step.
//
// In each bracket so found, Newton's method on R(phi) (dR/dphi from the polar slopes and dF/dphi
// of appendix A) converges to the root; a step that would leave the bracket is replaced by
// bisection, so the search cannot fail once a bracket exists. The section counts as solved by
// Newton when no bisection was needed, by the fallback otherwise. The root in phi is the exact
// solution of eqs. 2.50-2.51 (lambda_a, lambda_r follow from phi and lambda_p), and replaces the
// thesis's two-unknown Newton iteration (Algorithm 1), which is no longer needed to polish it.
#include "section_equations.hpp"

namespace propload {

enum class SectionStatus {
    newton,   // Newton on R(phi) converged inside the bracket, no bisection step
    fallback, // bisection steps were needed inside the bracket
    no_flow,  // lambda_x^2 + lambda_t^2 <= 1e-12, or the tip (F = 0): zero loading by definition
    failed,   // no valid solution exists on the whole circle of phi
};

struct SectionSolution {
    SectionEquations equations; // at the solution: phi, alpha_b, F, ct, cq, lambda_a, lambda_r
    SectionStatus status;
};

// How the scan treats a step over which R keeps its sign at both ends.
enum class RootSearch {
    scan,          // takes it as root-free (the default)
    resolve_pairs, // searches it for a pair of roots where it cannot show it root-free
};

SectionSolution solve_section(const SectionGeometry& geometry, const AirfoilSet::AtRadius& airfoil,
                              SectionInflow inflow, RootSearch search = RootSearch::scan);

// Number of distinct valid solutions on the whole circle of phi, found by a 1 deg scan (used to
// report how much of the disk admits several solutions; costs 360 airfoil look-ups).
int count_section_solutions(const SectionGeometry& geometry, const AirfoilSet::AtRadius& airfoil,
                            SectionInflow inflow);

} // namespace propload

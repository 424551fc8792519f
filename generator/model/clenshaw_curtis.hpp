#pragma once
// The Clenshaw-Curtis rule on [0, 1] (Trefethen, "Is Gauss quadrature better than
// Clenshaw-Curtis?", SIAM Review 50, 2008): n intervals, nodes t_j = (1 - cos(j pi / n)) / 2,
// j = 0..n. It is as accurate as Gauss-Legendre with the same number of nodes for integrands that
// are not analytic (the blade loading is only piecewise smooth: its splines have knots), and it
// is nested: the nodes of n are the even nodes of 2n, so doubling reuses every evaluation.
#include <vector>

namespace propload {

struct ClenshawCurtisRule {
    std::vector<double> nodes;   // increasing, from 0 to 1
    std::vector<double> weights; // sum to 1
};

inline constexpr int clenshaw_curtis_first_intervals = 8;
inline constexpr int clenshaw_curtis_levels = 6; // 8, 16, ..., 256 intervals

// The rule with clenshaw_curtis_first_intervals * 2^level intervals, level in
// [0, clenshaw_curtis_levels); computed once.
const ClenshawCurtisRule& clenshaw_curtis_rule(int level);

} // namespace propload

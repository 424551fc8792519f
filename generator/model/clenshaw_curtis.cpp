#include "clenshaw_curtis.hpp"

#include <array>
#include <cassert>
#include <cmath>
#include <numbers>
#include <vector>

namespace propload {

namespace {

// Weights on [-1, 1] for even n (Trefethen 2008, eq. 2.2 / Waldvogel 2006):
// w_j = c_j / n (1 - sum_{k=1}^{n/2} b_k cos(2 k j pi / n) / (4 k^2 - 1)), c_0 = c_n = 1, c_j = 2
// otherwise, b_{n/2} = 1, b_k = 2 otherwise; halved for [0, 1]. cos(2 pi k j / n) takes one of
// n values, indexed by k j mod n: n cosines per rule instead of n^2 / 2 (which cost every
// `propload eval` process 5 million instructions, half of an axial evaluation's).
ClenshawCurtisRule make_rule(int n) {
    constexpr double pi = std::numbers::pi;
    std::vector<double> cos_of_turn(static_cast<std::size_t>(n)); // cos(2 pi m / n)
    for (int m = 0; m < n; ++m)
        cos_of_turn[static_cast<std::size_t>(m)] = std::cos(2.0 * pi * m / n);
    std::vector<double> term(static_cast<std::size_t>(n / 2 + 1)); // b_k / (4 k^2 - 1)
    for (int k = 1; k <= n / 2; ++k)
        term[static_cast<std::size_t>(k)] = (2 * k == n ? 1.0 : 2.0) / (4.0 * k * k - 1.0);
    ClenshawCurtisRule rule;
    for (int j = 0; j <= n; ++j) {
        double sum = 0.0;
        const int step = j % n;
        for (int k = 1, turn = step; k <= n / 2; ++k) { // turn = k j mod n
            sum += term[static_cast<std::size_t>(k)] * cos_of_turn[static_cast<std::size_t>(turn)];
            turn += step;
            if (turn >= n) turn -= n;
        }
        const double c = (j == 0 || j == n) ? 1.0 : 2.0;
        rule.nodes.push_back(0.5 * (1.0 - std::cos(j * pi / n)));
        rule.weights.push_back(0.5 * c / n * (1.0 - sum));
    }
    return rule;
}

} // namespace

const ClenshawCurtisRule& clenshaw_curtis_rule(int level) {
    static const auto rules = [] {
        std::array<ClenshawCurtisRule, clenshaw_curtis_levels> all;
        for (int l = 0; l < clenshaw_curtis_levels; ++l)
            all[l] = make_rule(clenshaw_curtis_first_intervals << l);
        return all;
    }();
    assert(level >= 0 && level < clenshaw_curtis_levels);
    return rules[level];
}

} // namespace propload

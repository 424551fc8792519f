#include "clenshaw_curtis.hpp"

#include <array>
#include <cassert>
#include <cmath>
#include <numbers>

namespace propload {

namespace {

// Weights on [-1, 1] for even n (Trefethen 2008, eq. 2.2 / Waldvogel 2006):
// w_j = c_j / n (1 - sum_{k=1}^{n/2} b_k cos(2 k j pi / n) / (4 k^2 - 1)), c_0 = c_n = 1, c_j = 2
// otherwise, b_{n/2} = 1, b_k = 2 otherwise; halved for [0, 1].
ClenshawCurtisRule make_rule(int n) {
    constexpr double pi = std::numbers::pi;
    ClenshawCurtisRule rule;
    for (int j = 0; j <= n; ++j) {
        double sum = 0.0;
        for (int k = 1; k <= n / 2; ++k) {
            const double b = 2 * k == n ? 1.0 : 2.0;
            sum += b * std::cos(2.0 * k * j * pi / n) / (4.0 * k * k - 1.0);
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

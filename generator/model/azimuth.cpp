#include "azimuth.hpp"

#include <array>
#include <numbers>

namespace propload {

namespace {

using RingNodes = std::array<Azimuth, Azimuth::ring_node_divisions + 1>;

// of(pi j / ring_node_divisions), j = 0 .. ring_node_divisions: delta in [0, pi].
RingNodes make_ring_nodes() {
    RingNodes nodes;
    for (int j = 0; j <= Azimuth::ring_node_divisions; ++j)
        nodes[j] = Azimuth::of(std::numbers::pi * j / Azimuth::ring_node_divisions);
    return nodes;
}

} // namespace

Azimuth Azimuth::of_ring_node(double gamma) {
    static const RingNodes nodes = make_ring_nodes();
    constexpr double per_radian = ring_node_divisions / std::numbers::pi;
    if (gamma >= 0.0 && gamma <= std::numbers::pi) {                       // false for NaN
        const auto j = static_cast<std::size_t>(gamma * per_radian + 0.5); // the nearest node
        if (j < nodes.size() && nodes[j].gamma == gamma) return nodes[j];
    }
    return of(gamma);
}

} // namespace propload

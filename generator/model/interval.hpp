#pragma once
// Closed intervals of reals and their arithmetic: the range of an expression over a set of its
// arguments' values, from the ranges of the arguments (each operation's result holds every value
// the operation takes on its operands' intervals). The section solver bounds its residual over a
// scan step with them.
#include <algorithm>

namespace propload {

struct Interval {
    double low, high;
};

inline Interval operator+(Interval a, Interval b) {
    return {a.low + b.low, a.high + b.high};
}
inline Interval operator-(Interval a, Interval b) {
    return {a.low - b.high, a.high - b.low};
}
inline Interval operator*(double w, Interval a) {
    return w >= 0.0 ? Interval{w * a.low, w * a.high} : Interval{w * a.high, w * a.low};
}
inline Interval operator*(Interval a, Interval b) {
    const double p[4] = {a.low * b.low, a.low * b.high, a.high * b.low, a.high * b.high};
    return {std::min({p[0], p[1], p[2], p[3]}), std::max({p[0], p[1], p[2], p[3]})};
}
// The least interval holding a and b.
inline Interval hull(Interval a, Interval b) {
    return {std::min(a.low, b.low), std::max(a.high, b.high)};
}

} // namespace propload

#include "airfoil_set.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace propload {

AirfoilSet::AirfoilSet(std::vector<Section> sections) : sections_(std::move(sections)) {
    assert(!sections_.empty());
    std::vector<double> ndr;
    for (const auto& s : sections_)
        ndr.push_back(s.ndr);
    for (std::size_t i = 0; i < sections_.size(); ++i) {
        std::vector<double> unit(sections_.size(), 0.0);
        unit[i] = 1.0;
        cardinal_.emplace_back(ndr, unit);
    }
}

AirfoilSet::AtRadius AirfoilSet::at_radius(double ndr) const {
    AtRadius blend;
    blend.set_ = this;
    if (sections_.size() == 1) {
        blend.only_ = &sections_[0].polar;
        return blend;
    }
    blend.weights_.reserve(cardinal_.size());
    for (const auto& basis : cardinal_)
        blend.weights_.push_back(basis(ndr));
    return blend;
}

SectionCoefficients AirfoilSet::AtRadius::blended(double alpha_b_rad) const {
    SectionCoefficients sum{0.0, 0.0, 0.0, 0.0};
    for (std::size_t i = 0; i < weights_.size(); ++i) {
        if (weights_[i] == 0.0) continue;
        const auto c = set_->sections_[i].polar.at(alpha_b_rad);
        sum.lift += weights_[i] * c.lift;
        sum.drag += weights_[i] * c.drag;
        sum.lift_slope += weights_[i] * c.lift_slope;
        sum.drag_slope += weights_[i] * c.drag_slope;
    }
    return sum;
}

std::optional<PolarRanges> AirfoilSet::AtRadius::ranges_over(double low_rad,
                                                             double high_rad) const {
    if (only_) return only_->ranges_over(low_rad, high_rad);
    PolarRanges sum{{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}};
    for (std::size_t i = 0; i < weights_.size(); ++i) {
        if (weights_[i] == 0.0) continue;
        const auto r = set_->sections_[i].polar.ranges_over(low_rad, high_rad);
        if (!r) return {};
        const double w = weights_[i];
        sum = {sum.lift + w * r->lift, sum.drag + w * r->drag, sum.lift_slope + w * r->lift_slope,
               sum.drag_slope + w * r->drag_slope};
    }
    return sum;
}

std::optional<double> AirfoilSet::AtRadius::curvature_coefficient_over(double low_rad,
                                                                       double high_rad) const {
    if (only_) return only_->curvature_coefficient_over(low_rad, high_rad);
    double sum = 0.0;
    for (std::size_t i = 0; i < weights_.size(); ++i) {
        if (weights_[i] == 0.0) continue;
        const auto c = set_->sections_[i].polar.curvature_coefficient_over(low_rad, high_rad);
        if (!c) return {};
        sum += std::abs(weights_[i]) * *c;
    }
    return sum;
}

LiftSignRun AirfoilSet::AtRadius::lift_sign_run(double alpha_b_rad) const {
    if (only_) return only_->lift_sign_run(alpha_b_rad);
    LiftSignRun overlap{0.0, -std::numeric_limits<double>::infinity(),
                        std::numeric_limits<double>::infinity()};
    for (std::size_t i = 0; i < weights_.size(); ++i) {
        if (weights_[i] == 0.0) continue;
        const auto run = set_->sections_[i].polar.lift_sign_run(alpha_b_rad);
        if (weights_[i] < 0.0 || run.sign == 0.0 ||
            (overlap.sign != 0.0 && run.sign != overlap.sign))
            return {};
        overlap = {run.sign, std::max(overlap.low_rad, run.low_rad),
                   std::min(overlap.high_rad, run.high_rad)};
    }
    return overlap.sign != 0.0 ? overlap : LiftSignRun{};
}

} // namespace propload

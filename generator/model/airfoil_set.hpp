#pragma once
// The blade's airfoil data: polars at a few non-dimensional radii ndr (thesis Listing 3.1,
// AirfoilSet), blended across ndr by a natural cubic spline (sec. 3.3). A spline is linear in
// its data, so the blend at one radius is a fixed set of weights on the section polars; they are
// computed once per radius and reused for every alpha_b there.
#include "polar.hpp"

#include <vector>

namespace propload {

class AirfoilSet {
  public:
    struct Section {
        double ndr;
        Polar polar;
    };
    // Precondition (checked by the case reader): at least one section, ndr strictly increasing.
    explicit AirfoilSet(std::vector<Section> sections);

    class AtRadius {
      public:
        SectionCoefficients at(double alpha_b_rad) const {
            return only_ ? only_->at(alpha_b_rad) : blended(alpha_b_rad);
        }
        LiftDrag lift_drag_at(double alpha_b_rad) const {
            if (only_) return only_->lift_drag_at(alpha_b_rad);
            const auto c = blended(alpha_b_rad);
            return {c.lift, c.drag};
        }

        // The run of cL's sign holding alpha_b (Polar::lift_sign_run). Of a blend, the overlap of
        // its polars' runs where every weight is >= 0 and all runs have one sign; else no run.
        LiftSignRun lift_sign_run(double alpha_b_rad) const;
        // Polar::ranges_over; of a blend, the weighted sum of its polars' ranges, where each
        // of them has them.
        std::optional<PolarRanges> ranges_over(double low_rad, double high_rad) const;
        // Polar::curvature_coefficient_over; of a blend, the sum of its polars' by |weight|.
        std::optional<double> curvature_coefficient_over(double low_rad, double high_rad) const;
        // Polar::visit_cells_from, for a set of one polar; a blend visits no cell.
        template <class Visit>
        void visit_cells_from(double alpha_b_rad, double direction, Visit&& visit) const {
            if (only_) only_->visit_cells_from(alpha_b_rad, direction, visit);
        }

      private:
        friend class AirfoilSet;
        SectionCoefficients blended(double alpha_b_rad) const;
        const AirfoilSet* set_ = nullptr;
        const Polar* only_ = nullptr; // the polar of a set of one section (its weight is 1)
        std::vector<double> weights_;
    };
    AtRadius at_radius(double ndr) const;

    const std::vector<Section>& sections() const { return sections_; }

  private:
    std::vector<Section> sections_;
    std::vector<CubicSpline> cardinal_; // cardinal_[i] is 1 at section i and 0 at the others
};

} // namespace propload

// cause_platen_friction.cpp: `platen_friction`: Coulomb friction mu_w at the ball-platen
// contacts (the existing scene key [platens] friction), which constrains the specimen's ends
// and strengthens short specimens more than tall ones. A shape cause: simulated at mu_w = 0
// (the baseline), 0.1 and 0.3 for every specimen geometry, interpolated between. The peak
// saturates early (measured, 1500-ball specimens of H/W 0.44-1.76: mu_w = 0.2 lifts it by
// 5-24 %, 0.5 by no more), so 0.3 stands for any larger friction (300-ball cylinders of
// D = 10.37 mm, H/D 0.75-2, two packings each: mu_w = 1 moves the peak by -3.1 to +0.5 % from
// 0.3, mu_w = 10 the seed mean by +3.7 % at H/D 0.75 and -1.6 % at 2; measured 2026-12-18).
// Over H/D 0.75-2 it lifts every height by about the same fraction (600 balls: +16 to +18 % at
// four of five heights), which the strength factor absorbs; a height trend appears only with
// more balls (H/D 0.75 over 2: +6.5 % at 2000, +11.1 % at 5000, about half the lab's +20 %),
// so a W/H trend beyond that is not this cause's (README, status). Identifiable with >= 2
// distinct height/width ratios; signature: the peak discrepancy falls significantly with
// height/width (the data are stronger than the frictionless baseline where the specimen is
// short), the only sign friction can produce.
#include "tools/diagnosis/cause.hpp"

namespace gf::diagnosis {
namespace {

class PlatenFrictionCause final : public Cause {
 public:
  std::string name() const override { return "platen_friction"; }
  std::string extension() const override { return "[platens] friction"; }
  Verdict identifiable(const DatasetConditions& d) const override {
    if (d.shapes >= 2) return {true, std::to_string(d.shapes) + " distinct height/width ratios"};
    return {false, "the data set has one height/width ratio: end friction cannot be told from the strength"};
  }
  Verdict signature(const std::vector<Discrepancy>& found) const override {
    if (const Discrepancy* d = significant(found, "peak_stress", "height_to_width")) {
      if (d->slope < 0.0) return {true, d->text};
      return {false,
              "the peak discrepancy rises with height/width: platen friction strengthens short specimens, "
              "the opposite"};
    }
    return {false, "no significant trend of the peak discrepancy with height/width"};
  }
  std::vector<CauseParameter> parameters(const std::vector<Discrepancy>&,
                                         const References& r) const override {
    return {{"platen_friction", "", 0.0, 0.0, grid(r)[0].back(), 1e-3}};
  }
  bool shape_cause() const override { return true; }
  std::vector<std::vector<double>> grid(const References&) const override { return {{0.0, 0.1, 0.3}}; }
  SceneKeys scene_keys(const std::vector<double>& p, const TestConditions&, const References&,
                       uint64_t) const override {
    return {{"platens", "friction", p[0]}};
  }
};

}  // namespace

std::unique_ptr<Cause> make_platen_friction_cause() { return std::make_unique<PlatenFrictionCause>(); }

}  // namespace gf::diagnosis

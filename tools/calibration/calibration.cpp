// calibration.cpp: scaling step + Levenberg-Marquardt with Broyden updates (see the header).
#include "tools/calibration/calibration.hpp"
#include "tools/calibration/curve_target.hpp"
#include "tools/jobs/jobs.hpp"
#include "tools/lab/curve_similarity.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace gf {
namespace {

using Vec = Eigen::Vector3d;
using Mat = Eigen::Matrix3d;

constexpr int kModulus = 0, kRatio = 1, kStrength = 2;  // unknowns; residual i belongs to unknown i
constexpr const char* kTargetName[3] = {"Young's modulus", "Poisson's ratio", "peak strength"};
constexpr const char* kParamName[3] = {"modulus", "stiffness ratio", "bond strength"};

std::string fmt(const char* f, double a = 0, double b = 0, double c = 0, double d = 0) {
  char buf[512];
  std::snprintf(buf, sizeof buf, f, a, b, c, d);
  return buf;
}

// The unknowns of a parameter set: (ln contact modulus, ln contact stiffness ratio, ln tensile
// strength); and back, keeping the ratios bond/contact modulus, platen/contact modulus,
// bond/contact stiffness ratio and cohesion/tensile strength of `start`.
Vec x_of(const MicroParameters& p) {
  return Vec(std::log(p.contact_modulus), std::log(p.contact_stiffness_ratio), std::log(p.tensile_strength));
}

MicroParameters params_at(const MicroParameters& start, const Vec& x) {
  MicroParameters p = start;
  p.contact_modulus = std::exp(x[kModulus]);
  p.bond_modulus = p.contact_modulus * (start.bond_modulus / start.contact_modulus);
  p.platen_modulus = p.contact_modulus * (start.platen_modulus / start.contact_modulus);
  p.contact_stiffness_ratio = std::exp(x[kRatio]);
  p.bond_stiffness_ratio =
      p.contact_stiffness_ratio * (start.bond_stiffness_ratio / start.contact_stiffness_ratio);
  p.tensile_strength = std::exp(x[kStrength]);
  p.cohesion = p.tensile_strength * (start.cohesion / start.tensile_strength);
  return p;
}

struct Point {
  Vec x = Vec::Zero(), r = Vec::Zero();
  bool valid = false;
  double norm = 0.0;  // |normalised residual|
  CalibrationIteration record;
};

class Search {
 public:
  Search(const MacroModel& model, const MicroParameters& start, const CalibrationTargets& t,
         const CalibrationSettings& s, CalibrationResult& out)
      : model_(model), start_(start), t_(t), s_(s), out_(out) {
    active_ = {true, t.poisson.has_value(), true};
    tol_ = Vec(std::log1p(s.young_tolerance), s.poisson_tolerance, std::log1p(s.peak_tolerance));
    const double k0 = start.contact_stiffness_ratio;
    lo_ = Vec(std::log(1e3), std::log(std::min(s.min_stiffness_ratio, k0)), std::log(1.0));
    hi_ = Vec(std::log(1e13), std::log(std::max(s.max_stiffness_ratio, k0)), std::log(1e12));
    evaluation_ = s.first_evaluation;
  }

  Point evaluate(const Vec& x, const char* step) {
    Point pt;
    pt.x = x;
    CalibrationIteration& it = pt.record;
    it.evaluation = evaluation_++;
    it.stage = s_.stage;
    it.step = step;
    it.seed = s_.seed;
    it.params = params_at(start_, x);
    const auto t0 = std::chrono::steady_clock::now();
    it.simulated = model_(it.params, s_.seed);
    it.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const TargetMisfit misfit = target_misfit(it.simulated, t_);
    pt.valid = misfit.valid && std::isfinite(misfit.young) && std::isfinite(misfit.poisson) &&
               std::isfinite(misfit.peak);
    if (pt.valid) {
      pt.r = Vec(misfit.young, misfit.poisson, misfit.peak);
      it.young_error = misfit.young_error();
      it.poisson_error = misfit.poisson;
      it.peak_error = misfit.peak_error();
      it.curve_rmse = misfit.curve.rmse;
      for (int i = 0; i < 3; ++i)
        if (active_[i]) it.worst = std::max(it.worst, std::abs(pt.r[i]) / tol_[i]);
      pt.norm = pt.r.cwiseQuotient(tol_).norm();
    } else {
      it.worst = std::numeric_limits<double>::infinity();
    }
    out_.iterations.push_back(it);
    if (s_.on_iteration) s_.on_iteration(it);
    return pt;
  }

  Vec clamp(Vec x) const {
    for (int i = 0; i < 3; ++i) x[i] = std::clamp(x[i], lo_[i], hi_[i]);
    return x;
  }

  // Broyden's rank-one secant update with the step just taken.
  void broyden(const Point& from, const Point& to) {
    const Vec dx = to.x - from.x;
    const double dd = dx.squaredNorm();
    if (dd > 0.0 && to.valid && from.valid) J_ += ((to.r - from.r) - J_ * dx) * dx.transpose() / dd;
  }

  // Levenberg-Marquardt step on the normalised residuals over the active unknowns.
  Vec lm_step(const Point& at) const {
    std::vector<int> idx;
    for (int i = 0; i < 3; ++i)
      if (active_[i]) idx.push_back(i);
    const int n = static_cast<int>(idx.size());
    Eigen::MatrixXd Jn(n, n);
    Eigen::VectorXd rn(n);
    for (int a = 0; a < n; ++a) {
      rn[a] = at.r[idx[a]] / tol_[idx[a]];
      for (int b = 0; b < n; ++b) Jn(a, b) = J_(idx[a], idx[b]) / tol_[idx[a]];
    }
    Eigen::MatrixXd A = Jn.transpose() * Jn;
    for (int a = 0; a < n; ++a) A(a, a) += lambda_ * std::max(A(a, a), 1e-12);
    const Eigen::VectorXd d = A.ldlt().solve(-Jn.transpose() * rn);
    Vec step = Vec::Zero();
    for (int a = 0; a < n; ++a) step[idx[a]] = d[a];
    const double largest = step.cwiseAbs().maxCoeff();
    const double limit = std::log(2.0);  // at most a factor 2 per parameter and run
    if (largest > limit) step *= limit / largest;
    return step;
  }

  // The unknown that sits on a bound while its residual asks to go beyond it, or -1.
  int blocked_unknown(const Point& at) const {
    for (int i = 0; i < 3; ++i) {
      if (!active_[i] || std::abs(at.r[i]) <= tol_[i]) continue;
      const double slope = J_(i, i);
      if (slope == 0.0) continue;
      const double wanted = -at.r[i] / slope;  // change of x_i that would zero residual i
      if ((wanted > 0.0 && at.x[i] >= hi_[i]) || (wanted < 0.0 && at.x[i] <= lo_[i])) return i;
    }
    return -1;
  }

  void finish(const Point& best, CalibrationStatus status, std::string why) {
    out_.status = status;
    out_.explanation = std::move(why);
    out_.params = best.record.params;
    out_.simulated = best.record.simulated;
    out_.best = best.record;
    out_.jacobian.resize(9);  // row-major (Eigen stores column-major)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) out_.jacobian[3 * r + c] = J_(r, c);
  }

  std::string unreachable_text(int i, const Point& at, const Point* other) {
    if (i == kRatio) {
      const double k_at = std::exp(at.x[kRatio]);
      const double nu_at = at.record.simulated.poisson;
      std::string range;
      if (other && other->valid) {
        const double k_o = std::exp(other->x[kRatio]), nu_o = other->record.simulated.poisson;
        (k_o < k_at ? out_.poisson_at_min_ratio : out_.poisson_at_max_ratio) = nu_o;
        range = fmt("nu = %.3f at kappa = %.2f and %.3f at kappa = %.2f", nu_o, k_o, nu_at, k_at);
      } else {
        range = fmt("nu = %.3f at the bound kappa = %.2f", nu_at, k_at);
      }
      (at.r[kRatio] < 0.0 ? out_.poisson_at_max_ratio : out_.poisson_at_min_ratio) = nu_at;
      return "Poisson's ratio " + fmt("%.3f", *t_.poisson) +
             " is outside the range this packing reaches with the linear parallel-bond model: " + range +
             fmt(" (stiffness ratio searched in [%.2f, %.2f]). E and peak strength can always be matched by "
                 "scaling moduli and strengths, but nu depends only on the stiffness ratio and the packing "
                 "(a "
                 "linear bonded-sphere packing reaches about 0 to 0.3, the top only with a very soft shear "
                 "spring). "
                 "Drop nu from the targets or change the model.",
                 std::exp(lo_[kRatio]), std::exp(hi_[kRatio]));
    }
    return std::string(kTargetName[i]) + " cannot be reached: the " + kParamName[i] +
           fmt(" is at its search bound (%.3g) with the residual still %.3g.", std::exp(at.x[i]), at.r[i]);
  }

  void run() {
    Point cur = evaluate(x_of(start_), "start");
    if (!cur.valid)
      return finish(cur, CalibrationStatus::NotConverged,
                    "the model failed at the start point (no E or peak)");
    Point best = cur;
    if (cur.record.worst <= 1.0)
      return finish(cur, CalibrationStatus::Converged, "the start point is within tolerance");
    if (s_.jacobian.size() == 9) {
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) J_(r, c) = s_.jacobian[3 * r + c];
    } else {
      // scaling step (E ~ modulus, peak ~ strength) with a stiffness-ratio probe
      J_ = Mat::Identity();
      J_(kRatio, kRatio) = 0.0;
      Vec step = Vec::Zero();
      step[kModulus] = -cur.r[kModulus];
      step[kStrength] = -cur.r[kStrength];
      if (active_[kRatio]) {
        double probe = std::log(1.25) * (cur.r[kRatio] < 0.0 ? 1.0 : -1.0);
        if (cur.x[kRatio] + probe > hi_[kRatio] || cur.x[kRatio] + probe < lo_[kRatio]) probe = -probe;
        step[kRatio] = probe;
      }
      const Point next =
          evaluate(clamp(cur.x + step), active_[kRatio] ? "scaling + stiffness-ratio probe" : "scaling");
      if (!next.valid)
        return finish(best, CalibrationStatus::NotConverged, "the model failed after the scaling step");
      const Vec dx = next.x - cur.x;
      if (active_[kRatio] && dx[kRatio] != 0.0) {
        Vec dr = next.r - cur.r;
        dr -= J_.col(kModulus) * dx[kModulus] + J_.col(kStrength) * dx[kStrength];
        J_.col(kRatio) = dr / dx[kRatio];
      } else {
        broyden(cur, next);
      }
      if (next.norm < cur.norm) cur = next;
      if (next.norm < best.norm) best = next;
      if (best.record.worst <= 1.0)
        return finish(best, CalibrationStatus::Converged,
                      fmt("within tolerance after %.0f runs", out_.iterations.size()));
    }
    while (static_cast<int>(out_.iterations.size()) < s_.max_evaluations) {
      if (const int i = blocked_unknown(cur); i >= 0) {
        Point other;
        if (i == kRatio) {  // one more run at the other bound, to report the reachable range
          Vec x = cur.x;
          x[kRatio] = cur.x[kRatio] >= hi_[kRatio] ? lo_[kRatio] : hi_[kRatio];
          other = evaluate(x, "other stiffness-ratio bound (reachable range)");
        }
        return finish(best, CalibrationStatus::Unreachable,
                      unreachable_text(i, cur, other.valid ? &other : nullptr));
      }
      const Point next = evaluate(clamp(cur.x + lm_step(cur)), "Levenberg-Marquardt (Broyden Jacobian)");
      broyden(cur, next);
      if (next.valid && next.norm < cur.norm) {
        cur = next;
        lambda_ = std::max(lambda_ / 3.0, 1e-6);
      } else {
        lambda_ *= 4.0;
      }
      if (cur.norm < best.norm) best = cur;
      if (best.record.worst <= 1.0)
        return finish(best, CalibrationStatus::Converged,
                      fmt("within tolerance after %.0f runs", out_.iterations.size()));
    }
    finish(best, CalibrationStatus::NotConverged,
           fmt("not within tolerance after %.0f runs (best: worst residual %.2f x its tolerance)",
               out_.iterations.size(), best.record.worst));
  }

 private:
  const MacroModel& model_;
  MicroParameters start_;
  const CalibrationTargets& t_;
  const CalibrationSettings& s_;
  CalibrationResult& out_;
  std::array<bool, 3> active_{};
  Vec tol_, lo_, hi_;
  Mat J_ = Mat::Identity();
  double lambda_ = 1e-3;
  int evaluation_ = 1;
};

// A result as bytes for the job results of seed_spread, and back: E, nu, peak, the curve's row
// count, its strains and stresses.
std::string encoded(const MacroProperties& m) {
  std::vector<double> v = {m.young, m.poisson, m.peak, static_cast<double>(m.curve.strain.size())};
  v.insert(v.end(), m.curve.strain.begin(), m.curve.strain.end());
  v.insert(v.end(), m.curve.stress.begin(), m.curve.stress.end());
  return std::string(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
}

MacroProperties decoded(const std::string& bytes) {
  std::vector<double> v(bytes.size() / sizeof(double));
  std::memcpy(v.data(), bytes.data(), v.size() * sizeof(double));
  if (bytes.size() % sizeof(double) != 0 || v.size() < 4 || !(v[3] >= 0.0) || v[3] != std::floor(v[3]) ||
      4.0 + 2.0 * v[3] != static_cast<double>(v.size()))
    throw std::runtime_error("calibration: a seed-spread run's result is not E, nu, peak and a curve");
  MacroProperties m{v[0], v[1], v[2], {}};
  const auto rows = static_cast<std::ptrdiff_t>(v[3]);
  m.curve.strain.assign(v.begin() + 4, v.begin() + 4 + rows);
  m.curve.stress.assign(v.begin() + 4 + rows, v.begin() + 4 + 2 * rows);
  return m;
}

// Targets that no material has, or "" if physically admissible.
std::string impossible_target(const CalibrationTargets& t) {
  if (!(t.young > 0.0) || !std::isfinite(t.young))
    return fmt(
        "Young's modulus must be positive and finite (got %.6g MPa): a negative or zero stiffness "
        "is not a material. The model reaches any E > 0 by scaling the moduli.",
        t.young * 1e-6);
  if (!(t.peak > 0.0) || !std::isfinite(t.peak))
    return fmt(
        "peak strength must be positive and finite (got %.6g MPa). The model reaches any peak > 0 "
        "by scaling the bond strengths.",
        t.peak * 1e-6);
  if (t.poisson && !(*t.poisson > -1.0 && *t.poisson < 0.5))
    return fmt(
        "Poisson's ratio must lie in (-1, 0.5) for an isotropic elastic solid (got %.4g); a linear "
        "bonded-sphere packing reaches about 0 to 0.3.",
        *t.poisson);
  return {};
}

}  // namespace

MicroParameters micro_parameters_of(const Materials& m) {
  return {m.contact.modulus,       m.bond.modulus,  m.contact.stiffness_ratio, m.bond.stiffness_ratio,
          m.bond.tensile_strength, m.bond.cohesion, m.contact.friction,        m.wall.modulus};
}

void apply_micro_parameters(const MicroParameters& p, Materials& m) {
  m.contact.modulus = p.contact_modulus;
  m.bond.modulus = p.bond_modulus;
  m.contact.stiffness_ratio = p.contact_stiffness_ratio;
  m.bond.stiffness_ratio = p.bond_stiffness_ratio;
  m.bond.tensile_strength = p.tensile_strength;
  m.bond.cohesion = p.cohesion;
  m.contact.friction = p.friction;
  m.wall.modulus = p.platen_modulus;
}

const char* to_string(CalibrationFit f) {
  switch (f) {
    case CalibrationFit::Automatic:
      return "auto";
    case CalibrationFit::Features:
      return "features";
    case CalibrationFit::WholeCurve:
      return "whole_curve";
  }
  return "unknown";
}

std::optional<CalibrationFit> calibration_fit_named(const std::string& name) {
  for (const CalibrationFit f :
       {CalibrationFit::Automatic, CalibrationFit::Features, CalibrationFit::WholeCurve})
    if (name == to_string(f)) return f;
  return std::nullopt;
}

const char* to_string(CalibrationStatus s) {
  switch (s) {
    case CalibrationStatus::Converged:
      return "converged";
    case CalibrationStatus::Unreachable:
      return "unreachable";
    case CalibrationStatus::NotConverged:
      return "not_converged";
  }
  return "unknown";
}

CalibrationResult calibrate(const MacroModel& model, const MicroParameters& start,
                            const CalibrationTargets& targets, const CalibrationSettings& settings) {
  CalibrationResult out;
  out.params = start;
  if (const std::string why = impossible_target(targets); !why.empty()) {
    out.status = CalibrationStatus::Unreachable;
    out.explanation = why;
    return out;
  }
  CalibrationTargets chosen = targets;
  if (chosen.fit == CalibrationFit::Automatic)
    choose_fit(chosen, settings.young_tolerance, settings.peak_tolerance);
  Search(model, start, chosen, settings, out).run();
  return out;
}

MicroParameters secant_correction(const MicroParameters& p, const MacroProperties& at,
                                  const CalibrationTargets& t, const std::vector<double>& jacobian) {
  const TargetMisfit misfit = target_misfit(at, t);
  if (jacobian.size() != 9 || !misfit.valid) return p;
  const Vec r(misfit.young, misfit.poisson, misfit.peak);
  Mat J;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) J(a, b) = jacobian[3 * a + b];
  if (!t.poisson) {  // kappa not searched: the nu row and kappa column drop out
    J.row(kRatio).setZero();
    J.col(kRatio).setZero();
    J(kRatio, kRatio) = 1.0;
  }
  const Vec dx = J.colPivHouseholderQr().solve(-r);
  return params_at(p, x_of(p) + dx);
}

// Independent runs, side by side (tools/jobs: threads here, or the ranks of an MPI launch, every
// rank getting every result bit for bit, so that all ranks go on with the same search).
SeedSpread seed_spread(const MacroModel& model, const MicroParameters& p,
                       const std::vector<uint64_t>& seeds) {
  const std::vector<std::string> results = gather_job_results(
      seeds.size(), [&](size_t k) { return encoded(model(p, seeds[k])); }, 0);
  std::vector<MacroProperties> runs;
  for (const std::string& r : results) runs.push_back(decoded(r));
  return spread_of(seeds, std::move(runs));
}

SeedSpread spread_of(std::vector<uint64_t> seeds, std::vector<MacroProperties> runs) {
  SeedSpread s;
  s.seeds = std::move(seeds);
  s.runs = std::move(runs);
  const double n = static_cast<double>(s.runs.size());
  if (n == 0) return s;
  for (const auto& r : s.runs) {
    s.mean.young += r.young / n;
    s.mean.poisson += r.poisson / n;
    s.mean.peak += r.peak / n;
  }
  std::vector<LabCurve> curves;
  for (const auto& r : s.runs)
    if (!r.curve.strain.empty()) curves.push_back(r.curve);
  if (curves.size() == s.runs.size()) s.mean.curve = seed_mean(curves);
  if (n < 2) return s;
  for (const auto& r : s.runs) {
    s.sd.young += (r.young - s.mean.young) * (r.young - s.mean.young) / (n - 1);
    s.sd.poisson += (r.poisson - s.mean.poisson) * (r.poisson - s.mean.poisson) / (n - 1);
    s.sd.peak += (r.peak - s.mean.peak) * (r.peak - s.mean.peak) / (n - 1);
  }
  s.sd = {std::sqrt(s.sd.young), std::sqrt(s.sd.poisson), std::sqrt(s.sd.peak), {}};
  return s;
}

}  // namespace gf

// curve_similarity.hpp: the similarity surrogate and the curve algebra of lab curves (the
// diagnosis' response library, the whole-curve target of calibration).
//
// Similarity of the quasi-static bonded-particle response: every force of the linear contact
// and parallel-bond laws is homogeneous of degree 1 in displacement, and every failure and slip
// criterion compares a force (stress) with a strength. Scaling all moduli (contact, bond,
// platen) by a and all bond strengths by s therefore maps a quasi-static curve sigma_1(eps) to
//     sigma(eps) = s sigma_1(a eps / s)
// (peak x s, strain at peak x s/a, modulus x a, shape unchanged; lateral strain at a given
// point of the curve x s/a, so Poisson's ratio is unchanged). It is exact up to geometric
// nonlinearity, contacts that close during loading (initial gaps do not scale) and inertia; the
// Catch2 test of tests/test_diagnosis.cpp measures the error against direct runs and every
// diagnosis measures it again at its own fitted factors (report and diagnosis.json).
//
// Between two simulated points of a shape-changing parameter (platen friction, ...) curves are
// interpolated linearly in stress at equal normalised strain eps / eps_peak, with the strain at
// peak interpolated linearly too. Seed means are taken the same way (equal normalised strain,
// the mean strain at peak), so that averaging does not round the peak of curves that peak at
// different strains.
#pragma once
#include <vector>

#include "tools/lab/curve_features.hpp"

namespace gf {

// y at `at` by linear interpolation in ascending x (equal x allowed); NaN outside [x0, xn].
double value_at(const std::vector<double>& x, const std::vector<double>& y, double at);

// The curve of the same specimen with moduli x a and strengths x s.
LabCurve similar_curve(const LabCurve& curve, double modulus_factor, double strength_factor);

// Mean over packing seeds at equal normalised strain (header), up to the shortest curve.
LabCurve seed_mean(const std::vector<LabCurve>& seeds);

// RMS difference of the seeds' stress from their mean at equal strain (sample-corrected:
// x sqrt(K / (K - 1))), Pa; 0 for one seed.
double seed_stress_spread(const std::vector<LabCurve>& seeds);

// The curve a fraction w of the way from a to b (0: a, 1: b) at equal normalised strain.
LabCurve between(const LabCurve& a, const LabCurve& b, double w);

// Stress RMSE (Pa) of `model` at the measured strains, over the measured rows up to the end of
// the shorter of the two curves; `rows` receives the number of rows compared (0: none).
double curve_rmse(const LabCurve& model, const LabCurve& measured, size_t* rows = nullptr);

}  // namespace gf

// test_strength_scatter.cpp: per-bond strength scatter ([extensions.heterogeneity],
// scenes/strength_scatter.hpp, drawn by scenes/bonding.cpp). Over the 78,300 bonds of a lattice
// of 27,000 balls the factors w of the tensile strength and of the cohesion each have the
// distribution's mean, variance and distribution function (Weibull scaled to mean 1, one factor
// for both strengths; gaussian truncated to w > 0.05, the two strengths' factors uncorrelated);
// a bond's factors depend on the seed and its balls' ids only (the same at any thread count and
// row order); m -> infinity and sd -> 0 give the unscattered strengths bit for bit.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <tbb/task_arena.h>

#include "lane_targets.hpp"
#include "scenes/bonding.hpp"
#include "scenes/scene_file.hpp"
#include "scenes/specimen_builder.hpp"

using namespace gf;

namespace {

const std::string kLattice = R"(
[grain]
shape = "lattice"
lattice_nx = 30
lattice_ny = 30
lattice_nz = 30
[packing]
radius_min_mm = 0.25
)";

World lattice(const std::string& heterogeneity) {
  World w;
  build_specimen(w, parse_scene_text(kLattice + heterogeneity, "scatter.toml"));
  return w;
}

// Every bond's sigma_c and c_bar as the laws read them (bond_strength: its own or the material's).
std::vector<double> strengths_read(const World& w) {
  std::vector<double> s;
  for (size_t b = 0; b < w.bonds.size(); ++b) {
    const BondStrength<double> k = bond_strength(w.bonds, w.materials.bond, b);
    s.push_back(k.tensile);
    s.push_back(k.cohesion);
  }
  return s;
}

// The factors of one strength: each bond's strength over the material's.
std::vector<double> factors(const std::vector<double>& strength, double material) {
  std::vector<double> w;
  for (double s : strength) w.push_back(s / material);
  return w;
}

struct Moments {
  double mean = 0, var = 0, m4 = 0;  // mean, central second and fourth moments
};

Moments moments_of(const std::vector<double>& w) {
  Moments m;
  for (double x : w) m.mean += x;
  m.mean /= w.size();
  for (double x : w) {
    const double d = (x - m.mean) * (x - m.mean);
    m.var += d;
    m.m4 += d * d;
  }
  m.var /= w.size();
  m.m4 /= w.size();
  return m;
}

// Kolmogorov-Smirnov distance of the sample from the distribution function F.
template <class F>
double ks_distance(std::vector<double> w, F cdf) {
  std::sort(w.begin(), w.end());
  const double n = static_cast<double>(w.size());
  double d = 0.0;
  for (size_t k = 0; k < w.size(); ++k) {
    const double f = cdf(w[k]);
    d = std::max({d, (k + 1) / n - f, f - k / n});
  }
  return d;
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const Moments ma = moments_of(a), mb = moments_of(b);
  double c = 0.0;
  for (size_t k = 0; k < a.size(); ++k) c += (a[k] - ma.mean) * (b[k] - mb.mean);
  return c / a.size() / std::sqrt(ma.var * mb.var);
}

// Sample against the distribution with mean mu and variance var: the sample mean within 5
// standard errors sqrt(var / n), the sample variance within 5 of its standard errors
// sqrt((m4 - var^2) / n) (from the sample's fourth moment), the KS distance below 1.95 / sqrt(n)
// (the 0.1 % point of Kolmogorov's distribution). A correct generator fails one of these with
// probability below 1e-3 for a fresh seed; the seed here is fixed, so the test is
// deterministic. A factor scaled wrongly (e.g. a Weibull without 1 / Gamma(1 + 1/m): mean
// 1.103 for m = 4, 100 standard errors off) fails all three.
template <class F>
void check_distribution(const std::vector<double>& w, double mu, double var, F cdf) {
  const double n = static_cast<double>(w.size());
  const Moments m = moments_of(w);
  CHECK(std::fabs(m.mean - mu) < 5.0 * std::sqrt(var / n));
  CHECK(std::fabs(m.var - var) < 5.0 * std::sqrt((m.m4 - m.var * m.var) / n));
  CHECK(ks_distance(w, cdf) < 1.95 / std::sqrt(n));
}

double normal_cdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

}  // namespace

TEST_CASE(
    "Weibull strength factors have mean 1, the Weibull variance and distribution, one for both strengths",
    "[analytic][scatter]") {
  const double m = 4.0;
  const World w = lattice("[extensions.heterogeneity]\nweibull_modulus = 4\nseed = 11\n");
  const BondMaterial& M = w.materials.bond;
  REQUIRE(w.bonds.size() == size_t{3} * 30 * 30 * 29);
  const std::vector<double> wt = factors(w.bonds.tensile_strength, M.tensile_strength);
  const std::vector<double> wc = factors(w.bonds.cohesion, M.cohesion);
  // E[w^k] = Gamma(1 + k/m) / Gamma(1 + 1/m)^k
  const double g1 = std::tgamma(1.0 + 1.0 / m);
  const double var = std::tgamma(1.0 + 2.0 / m) / (g1 * g1) - 1.0;
  const auto cdf = [&](double x) { return 1.0 - std::exp(-std::pow(x * g1, m)); };
  check_distribution(wt, 1.0, var, cdf);
  // One factor for both strengths (Yade JCFpm's FnMax = w sigma_t A, FsMax = w c A): the same
  // multiplier, so the two quotients agree to the rounding of a product and a quotient each
  // (2 ulps, 4.4e-16 relative): 1e-15.
  size_t differing = 0;
  for (size_t b = 0; b < wt.size(); ++b) differing += !(std::fabs(wc[b] - wt[b]) <= 1e-15 * wt[b]);
  CHECK(differing == 0);
}

TEST_CASE("gaussian strength factors follow N(1, s) truncated to w > 0.05", "[analytic][scatter]") {
  // s = 0.4 puts the truncation at alpha = (0.05 - 1) / 0.4 = -2.375 sd, where it shifts the
  // mean by s phi(alpha) / (1 - Phi(alpha)) = +0.0096, 14 standard errors: the test sees it.
  const double s = 0.4, a = 0.05;
  const World w =
      lattice("[extensions.heterogeneity]\ndistribution = \"gaussian\"\nsd_ratio = 0.4\nseed = 5\n");
  const BondMaterial& M = w.materials.bond;
  const std::vector<double> wt = factors(w.bonds.tensile_strength, M.tensile_strength);
  const std::vector<double> wc = factors(w.bonds.cohesion, M.cohesion);
  const double alpha = (a - 1.0) / s;
  const double z = 1.0 - normal_cdf(alpha);
  const double lambda = std::exp(-0.5 * alpha * alpha) / std::sqrt(2.0 * std::numbers::pi) / z;
  const double mean = 1.0 + s * lambda, var = s * s * (1.0 + alpha * lambda - lambda * lambda);
  const auto cdf = [&](double x) { return (normal_cdf((x - 1.0) / s) - normal_cdf(alpha)) / z; };
  check_distribution(wt, mean, var, cdf);
  check_distribution(wc, mean, var, cdf);
  CHECK(*std::min_element(wt.begin(), wt.end()) > a);
  CHECK(std::fabs(correlation(wt, wc)) < 5.0 / std::sqrt(static_cast<double>(wt.size())));
}

TEST_CASE(
    "a bond's strength factors depend on the seed and its balls only, at any thread count and row order",
    "[determinism][threads][scatter]") {
  // Balls of a small lattice, bonded once as placed (1 thread) and once with their rows
  // reversed (2 threads): each pair of ids gets the same strengths, bit for bit.
  World one;
  one.materials.bond.scatter = {StrengthScatter::Weibull, 3.0, 0.0, 21};
  const double R = 0.25e-3;
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 6; ++i) one.add_particle({2 * R * i, 2 * R * j, 2 * R * k}, R);
  World reversed = one;
  std::vector<uint32_t> order(one.particles.size());
  for (size_t p = 0; p < order.size(); ++p) order[p] = static_cast<uint32_t>(order.size() - 1 - p);
  reversed.permute(order);
  tbb::task_arena(1).execute([&] { install_bonds(one, one.materials.bond, 1e-9); });
  tbb::task_arena(2).execute([&] { install_bonds(reversed, reversed.materials.bond, 1e-9); });
  auto by_ids = [](const World& w) {
    std::map<std::pair<uint64_t, uint64_t>, std::pair<double, double>> s;
    for (size_t b = 0; b < w.bonds.size(); ++b) {
      const uint64_t a = w.particles.id[w.bonds.i[b]], c = w.particles.id[w.bonds.j[b]];
      s[{std::min(a, c), std::max(a, c)}] = {w.bonds.tensile_strength[b], w.bonds.cohesion[b]};
    }
    return s;
  };
  const auto s1 = by_ids(one), s2 = by_ids(reversed);
  CHECK(s1.size() == 3 * 6 * 5 * 4 - 6 * 5 - 6 * 4 - 5 * 4);
  CHECK(s1 == s2);
  // another seed, other draws
  World other = one;
  other.bonds = BondTable{};
  other.materials.bond.scatter.seed = 22;
  install_bonds(other, other.materials.bond, 1e-9);
  size_t same = 0;
  for (size_t b = 0; b < other.bonds.size(); ++b)
    same += other.bonds.tensile_strength[b] == one.bonds.tensile_strength[b];
  CHECK(same == 0);
}

TEST_CASE("m -> infinity and sd -> 0 give the unscattered strengths bit for bit", "[determinism][scatter]") {
  // m = 1e18: (-ln(1 - U))^(1/m) = exp(1e-18 ln(.)) rounds to 1 for |ln(.)| < 37 (every U of 53
  // bits), and Gamma(1 + 1e-18) = Gamma(1) = 1. s = 0: w = 1 + 0 z = 1.
  const World plain = lattice("");
  CHECK_FALSE(own_strengths(plain.bonds));  // no scatter: the material's strengths, no columns
  for (const char* table : {"[extensions.heterogeneity]\nweibull_modulus = 1e18\n",
                            "[extensions.heterogeneity]\ndistribution = \"gaussian\"\nsd_ratio = 0\n"}) {
    CAPTURE(table);
    const World w = lattice(table);
    CHECK(w.materials.bond.scatter.distribution != StrengthScatter::None);
    CHECK(own_strengths(w.bonds));
    CHECK(test::same_bits(strengths_read(w), strengths_read(plain)));
  }
}

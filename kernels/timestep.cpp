// timestep.cpp: critical timestep (bpm-physics.md section 5.2). Per body, the translational and
// rotational stiffness sums over its contacts and bonds give dt_crit = min(sqrt(m/k_t),
// sqrt(I/k_r)); the step is f * min over bodies. Each candidate contact counts, touching or not
// (it may close before the next rebuild), so the estimate is conservative between rebuilds.
// Per contact the larger of the normal and shear stiffness enters every translational DOF; the
// shear spring's lever arm adds ks R^2 to the rotational sum. A frictionless contact's shear
// spring carries no force (|Fs| <= mu Fn = 0), so it adds nothing (genesis packs frictionless,
// where this lifts dt by 1/sqrt(0.4 kappa), 1.46 at kappa = 1.175). Serial: at rebuilds only.
// A stiffness sum that is not finite (a modulus that overflowed) gives dt_crit = 0 and is named
// as the limiting ball, so that the stability monitor refuses the step instead of running at
// dt = 0 (or at a dt that ignored it, as a NaN would be in a plain minimum).
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "kernels/parallel_bond.hpp"
#include "kernels/systems.hpp"

namespace gf {

CriticalTimestep critical_timestep(const World& world) {
  const auto& P = world.particles;
  const size_t n = P.size();
  std::vector<double> kt(n, 0.0), kr(n, 0.0);
  const auto& C = world.contacts;
  for (size_t c = 0; c < C.size(); ++c) {
    const double ks = contact_friction(C, world.materials.contact, world.joints, c) > 0.0 ? C.ks[c] : 0.0;
    const double k = std::max(C.kn[c], ks);
    for (uint32_t p : {C.i[c], C.j[c]}) {
      kt[p] += k;
      kr[p] += ks * P.radius[p] * P.radius[p];
    }
  }
  const auto& B = world.bonds;
  for (size_t b = 0; b < B.size(); ++b) {
    if (B.state[b] != BondState::Intact) continue;
    const BondGeometry g = bond_section(B.radius[b]);
    const BondStiffness s = bond_stiffness(world.materials.bond, P.radius[B.i[b]] + P.radius[B.j[b]]);
    const double k = std::max(s.kn, s.ks) * g.area;
    const double krot = std::max(s.kn * g.inertia, s.ks * g.polar);
    for (uint32_t p : {B.i[b], B.j[b]}) {
      kt[p] += k;
      kr[p] += krot + s.ks * g.area * P.radius[p] * P.radius[p];
    }
  }
  const auto& W = world.wall_contacts;
  for (size_t c = 0; c < W.size(); ++c) {
    const uint32_t p = W.ball[c];
    const double ks = W.friction[c] > 0.0 ? W.ks[c] : 0.0;
    kt[p] += std::max(W.kn[c], ks);
    kr[p] += ks * P.radius[p] * P.radius[p];
  }
  CriticalTimestep limit;
  limit.dt = std::numeric_limits<double>::infinity();
  // The smallest sqrt(inertia / stiffness); the first stiffness that is not finite wins with 0.
  const auto consider = [&](double inertial, double stiffness, size_t p, bool rotational) {
    const bool overflowed = !std::isfinite(stiffness);
    if (overflowed ? !std::isfinite(limit.stiffness) : !(stiffness > 0.0)) return;
    const double dt = overflowed ? 0.0 : std::sqrt(inertial / stiffness);
    if (!overflowed && !(dt < limit.dt)) return;
    limit = {.dt = dt, .ball = static_cast<uint32_t>(p), .stiffness = stiffness, .rotational = rotational};
  };
  for (size_t p = 0; p < n; ++p) {
    consider(P.mass[p], kt[p], p, false);
    consider(P.inertia[p], kr[p], p, true);
  }
  if (std::isinf(limit.dt)) {  // no interaction at all: limit a ball's travel to a tenth of its radius
    limit.dt = 1e-6;
  }
  return limit;
}

double estimate_timestep(const World& world) {
  return world.integration.safety_factor * critical_timestep(world).dt;
}

}  // namespace gf

// test_joint_planes.cpp: joint-plane geometry and the activation of pre-existing flaws
// (bpm-physics.md section 3.3): the crossing test per extent, the activated count and spatial
// uniformity of the choice, that only crossing bonds are chosen, that activated bonds leave no
// crack, that the smooth joint takes over the pair's compressive force, the rule for new
// contacts, and that a 0 % plane leaves the run bitwise unchanged.
#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "kernels/joint_planes.hpp"
#include "scenes/bonding.hpp"
#include "scenes/box_specimen.hpp"
#include "scenes/joint_activation.hpp"
#include "scenes/joint_builder.hpp"
#include "worlds.hpp"

using namespace gf;

namespace {

JointSpec plane(const Vec3& point, const Vec3& normal, double ratio, uint64_t seed) {
  JointSpec s;
  s.name = "p";
  s.point = point;
  s.normal = normal;
  s.activated_ratio = ratio;
  s.seed = seed;
  return s;
}

World lattice(uint32_t nx, uint32_t ny, uint32_t nz) {
  BoxSpecimenSettings b;
  b.nx = nx;
  b.ny = ny;
  b.nz = nz;
  World w;
  build_box_specimen(w, b);
  return w;
}

// Independent crossing check: the centres lie strictly on opposite sides of the plane.
bool straddles(const World& w, size_t b, const Vec3& p, const Vec3& n) {
  const double s1 = dot(w.particles.position[w.bonds.i[b]] - p, n);
  const double s2 = dot(w.particles.position[w.bonds.j[b]] - p, n);
  return (s1 < 0 && s2 > 0) || (s1 > 0 && s2 < 0);
}

// Balls 0 and 1 of radius R at a and b, kinematic (their velocities are prescribed), touching
// and bonded; undamped, at a fixed dt, with the given Verlet skin (0: chosen from the radii).
World bonded_kinematic_pair(const Vec3& a, const Vec3& b, double R, double dt, double skin) {
  World w;
  w.integration.local_damping = 0.0;
  w.integration.fixed_dt = dt;
  w.neighbours.skin = skin;
  w.add_particle(a, R);
  w.add_particle(b, R);
  for (auto& f : w.particles.flags) f |= kParticleFixed;
  REQUIRE(install_bonds(w, w.materials.bond, 1e-9) == 1);
  return w;
}

std::set<size_t> defect_bonds(const World& w) {
  std::set<size_t> out;
  for (size_t b = 0; b < w.bonds.size(); ++b)
    if (w.bonds.state[b] == BondState::None) out.insert(b);
  return out;
}

}  // namespace

TEST_CASE("joint crossing test: infinite, disc and rectangle extents", "[unit][joint]") {
  World w;
  JointSpec inf = plane({0, 0, 0}, {0, 0, 2}, 0, 1);
  JointSpec disc = inf;
  disc.extent = "disc";
  disc.radius = 1.0;
  JointSpec rect = inf;
  rect.extent = "rectangle";
  rect.axis_u = {1, 0, 0.5};  // projected into the plane: x
  rect.half_u = 2.0;
  rect.half_v = 0.5;
  add_joint_planes(w, {inf, disc, rect});
  const auto& J = w.joints;
  CHECK(J.normal[0].z == 1.0);                 // normalised
  const Vec3 a{0.5, 0.0, -1}, b{0.5, 0.0, 1};  // crosses at (0.5, 0, 0)
  const Vec3 c{1.5, 0.0, -1}, d{1.5, 0.0, 1};  // crosses at (1.5, 0, 0)
  const Vec3 e{0.0, 0.8, -1}, f{0.0, 0.8, 1};  // crosses at (0, 0.8, 0)
  CHECK(segment_crosses_joint(J, 0, a, b));
  CHECK(segment_crosses_joint(J, 0, c, d));
  CHECK_FALSE(segment_crosses_joint(J, 0, a, a + Vec3{0, 0, 0.5}));  // same side
  CHECK(segment_crosses_joint(J, 1, a, b));
  CHECK_FALSE(segment_crosses_joint(J, 1, c, d));                               // outside the disc
  CHECK(segment_crosses_joint(J, 2, c, d));                                     // |u| = 1.5 <= 2
  CHECK_FALSE(segment_crosses_joint(J, 2, e, f));                               // |v| = 0.8 > 0.5
  CHECK(segment_crosses_joint(J, 2, Vec3{0.3, 0.4, 1}, Vec3{-0.3, -0.4, -1}));  // oblique segment
}

TEST_CASE("joint builder rejects impossible planes, naming the joint", "[unit][joint]") {
  World w = lattice(3, 3, 4);
  JointSpec bad = plane({0, 0, 0}, {0, 0, 0}, 0.1, 1);
  bad.name = "flat";
  CHECK_THROWS_WITH(add_joint_planes(w, {bad}), Catch::Contains("joint 'flat'") && Catch::Contains("normal"));
  bad = plane({0, 0, 0}, {0, 0, 1}, 1.5, 1);
  CHECK_THROWS_WITH(add_joint_planes(w, {bad}), Catch::Contains("activated ratio"));
  bad.activated_ratio = 0.2;
  bad.extent = "ellipse";
  CHECK_THROWS_WITH(add_joint_planes(w, {bad}), Catch::Contains("extent 'ellipse'"));
  bad.extent = "infinite";
  bad.point = {0, 0, 1.0};  // 1 m above a 2 mm specimen
  CHECK_THROWS_WITH(install_joint_planes(w, {bad}), Catch::Contains("misses the grain"));
}

TEST_CASE("activation picks exactly round(ratio N) crossing bonds, uniformly", "[joint][statistics]") {
  // A 20 x 20 x 4 lattice; the plane between layers 1 and 2 crosses N = 400 vertical bonds.
  const double R = 0.25e-3;
  const Vec3 p{0, 0, 4 * R}, n{0, 0, 1};
  for (double ratio : {0.0, 0.05, 0.175, 0.25, 1.0}) {
    World w = lattice(20, 20, 4);
    const size_t total = w.bonds.size();
    const JointActivation a = install_joint_planes(w, {plane(p, n, ratio, 7)})[0];
    CAPTURE(ratio);
    CHECK(a.crossing == 400);
    CHECK(a.activated == activated_count(400, ratio));
    const auto chosen = defect_bonds(w);
    CHECK(chosen.size() == a.activated);
    for (size_t b : chosen) CHECK(straddles(w, b, p, n));  // only crossing bonds
    size_t intact = 0;
    for (size_t b = 0; b < w.bonds.size(); ++b) intact += w.bonds.state[b] == BondState::Intact;
    CHECK(intact == total - a.activated);  // the rest stay bonded
  }
  // Spatial uniformity: of k = 100 flaws among 400, the number in the half x < 10 R is
  // hypergeometric (mean 50, sd 4.3), below the binomial sd sqrt(100 0.5 0.5) = 5. A 4-sd
  // binomial bound (|count - 50| <= 20) fails by chance with probability < 1e-4 per seed.
  std::set<std::set<size_t>> distinct;
  for (uint64_t seed = 1; seed <= 10; ++seed) {
    World w = lattice(20, 20, 4);
    install_joint_planes(w, {plane(p, n, 0.25, seed)});
    const auto chosen = defect_bonds(w);
    size_t left = 0;
    for (size_t b : chosen) left += w.particles.position[w.bonds.i[b]].x < 20 * R;
    CAPTURE(seed);
    CHECK(std::fabs(static_cast<double>(left) - 50.0) <= 20.0);
    distinct.insert(chosen);
  }
  CHECK(distinct.size() == 10);  // the seed decides which bonds become flaws
  World again = lattice(20, 20, 4);
  install_joint_planes(again, {plane(p, n, 0.25, 3)});
  World other = lattice(20, 20, 4);
  install_joint_planes(other, {plane(p, n, 0.25, 3)});
  CHECK(defect_bonds(again) == defect_bonds(other));  // same seed, same flaws
}

TEST_CASE("activation on an oblique disc chooses only bonds crossing inside the disc", "[joint]") {
  const double R = 0.25e-3;
  World w = lattice(8, 8, 8);
  JointSpec s = plane({8 * R, 8 * R, 8 * R}, {1, 0, 1}, 1.0, 5);
  s.extent = "disc";
  s.radius = 4 * R;
  const JointActivation a = install_joint_planes(w, {s})[0];
  REQUIRE(a.crossing > 10);
  CHECK(a.activated == a.crossing);
  const Vec3 n = (1.0 / std::sqrt(2.0)) * Vec3{1, 0, 1};
  size_t expected = 0;
  for (size_t b = 0; b < w.bonds.size(); ++b) {
    const Vec3 x1 = w.particles.position[w.bonds.i[b]], x2 = w.particles.position[w.bonds.j[b]];
    const double s1 = dot(x1 - s.point, n), s2 = dot(x2 - s.point, n);
    const bool inside =
        s1 * s2 < 0 && norm2(x1 + (s1 / (s1 - s2)) * (x2 - x1) - s.point) <= s.radius * s.radius;
    expected += inside;
    CHECK((w.bonds.state[b] == BondState::None) == inside);
  }
  CHECK(expected == a.crossing);
  // every activated bond's contact row is now a smooth joint of plane 0
  size_t sj = 0;
  for (size_t c = 0; c < w.contacts.size(); ++c) sj += w.contacts.law[c] == ContactLaw::SmoothJoint;
  CHECK(sj >= a.activated);
}

TEST_CASE("activated flaws record no crack and take over the compressive force", "[joint]") {
  // Compress a 4 x 4 x 6 lattice, freeze it, then activate the mid-height plane fully. The
  // next step computes forces at the same positions: each smooth joint must carry exactly the
  // normal force its pair carried before (linear + bond), and no crack is catalogued.
  const double R = 0.25e-3;
  World w = lattice(4, 4, 6);
  w.walls.velocity[0] = {0, 0, 0.05};
  w.walls.velocity[1] = {0, 0, -0.05};
  test::run_steps(w, 300);
  for (auto& v : w.particles.velocity) v = Vec3{};
  for (auto& s : w.particles.spin) s = Vec3{};
  for (auto& v : w.walls.velocity) v = Vec3{};
  for (auto& f : w.particles.flags) f |= kParticleFixed;  // frozen: positions stay put
  step(w);                                                // forces at rest
  std::vector<double> before;
  const Vec3 p{0, 0, 6 * R};
  for (size_t b = 0; b < w.bonds.size(); ++b) {
    if (!straddles(w, b, p, {0, 0, 1})) continue;
    double fn = w.bonds.normal_force[b];
    for (size_t c = 0; c < w.contacts.size(); ++c)
      if (w.contacts.i[c] == w.bonds.i[b] && w.contacts.j[c] == w.bonds.j[b])
        fn += w.contacts.normal_force[c];
    before.push_back(fn);
  }
  REQUIRE(before.size() == 16);
  REQUIRE(before[0] > 0.0);  // compressed
  const JointActivation a = install_joint_planes(w, {plane(p, {0, 0, 1}, 1.0, 1)})[0];
  REQUIRE(a.activated == 16);
  step(w);
  size_t k = 0;
  for (size_t b = 0; b < w.bonds.size(); ++b) {
    if (w.bonds.state[b] != BondState::None) continue;
    for (size_t c = 0; c < w.contacts.size(); ++c) {
      if (w.contacts.i[c] != w.bonds.i[b] || w.contacts.j[c] != w.bonds.j[b]) continue;
      CHECK(w.contacts.law[c] == ContactLaw::SmoothJoint);
      CHECK(w.contacts.normal_force[c] == Approx(before[k]).epsilon(1e-9));  // round-off only
    }
    ++k;
  }
  CHECK(k == 16);
  test::run_steps(w, 50);
  CHECK(w.cracks.empty());  // pre-existing defects are not micro-cracks
}

TEST_CASE("new contacts across an activated plane: smooth only next to a pre-crack", "[joint]") {
  // A and B touch across z = 0 and are bonded; D touches nothing, 0.1 R from A across the plane
  // (an unbonded candidate row A-D). With the A-B bond activated, A lies on a pre-crack face, so
  // A-D becomes a smooth joint that starts force-free and touches when its 0.1 R gap closes.
  // With ratio 0 nothing is activated and A-D stays a rough linear contact.
  const double R = 0.25e-3;
  for (double ratio : {1.0, 0.0}) {
    World w;
    w.integration.local_damping = 0.0;
    const uint32_t A = w.add_particle({0, 0, -R}, R);
    w.add_particle({0, 0, R}, R);
    const double th = 1.0472;  // 60 deg from the joint normal
    const uint32_t D = w.add_particle({2.1 * R * std::sin(th), 0, -R + 2.1 * R * std::cos(th)}, R);
    REQUIRE(install_bonds(w, w.materials.bond, 0.0) == 1);
    const JointActivation a = install_joint_planes(w, {plane({0, 0, 0}, {0, 0, 1}, ratio, 1)})[0];
    CAPTURE(ratio);
    CHECK(a.crossing == 1);
    size_t row = w.contacts.size();
    for (size_t c = 0; c < w.contacts.size(); ++c)
      if (w.contacts.i[c] == A && w.contacts.j[c] == D) row = c;
    REQUIRE(row < w.contacts.size());
    if (ratio == 1.0) {
      CHECK(a.unbonded_rows == 1);
      REQUIRE(w.contacts.law[row] == ContactLaw::SmoothJoint);
      const Vec3 branch = w.particles.position[D] - w.particles.position[A];
      const double u = std::fabs(branch.z);
      CHECK(w.contacts.ref_gap[row] == Approx(u * 2 * R / norm(branch)).epsilon(1e-12));  // touch at g = 0
      CHECK(w.contacts.ref_gap[row] < u);                                                 // force-free now
    } else {
      CHECK(a.unbonded_rows == 0);
      CHECK(w.contacts.law[row] == ContactLaw::Linear);
    }
  }
}

TEST_CASE("a contact formed during loading next to a pre-crack is a smooth joint", "[joint][analytic]") {
  // A and B are bonded across z = 0 (the bond is activated, so A is on a pre-crack). Ball D,
  // kinematic, starts 0.6 R from A across the plane (beyond the skin) and approaches along the
  // centre line e at 40 deg from the joint normal. The neighbour list creates the A-D row on the
  // way; it must be a smooth joint whose faces touch when the balls do: after closing by delta
  // past touching, Fn = kn_sj delta (e . n_j), whatever step created the row.
  const double R = 0.25e-3, th = 40.0 * 3.14159265358979323846 / 180.0;
  const Vec3 e{std::sin(th), 0, std::cos(th)};
  World w;
  w.integration.local_damping = 0.0;
  w.integration.fixed_dt = 1e-7;
  const uint32_t A = w.add_particle({0, 0, -R}, R);
  w.add_particle(Vec3{0, 0, -R} + 2 * R * Vec3{-std::sin(th), 0, std::cos(th)}, R);
  const uint32_t D = w.add_particle(Vec3{0, 0, -R} + 2.6 * R * e, R);
  for (auto& f : w.particles.flags) f |= kParticleFixed;
  REQUIRE(install_bonds(w, w.materials.bond, 0.0) == 1);
  JointSpec s = plane({0, 0, 0}, {0, 0, 1}, 1.0, 1);
  s.normal_stiffness = 1e12;
  REQUIRE(install_joint_planes(w, {s})[0].activated == 1);
  const double v = 1.0;  // m/s: 0.65 R in 1625 steps of 0.1 um
  w.particles.velocity[D] = -v * e;
  const int steps = 1625;
  for (int k = 0; k < steps; ++k) step(w);
  size_t row = w.contacts.size();
  for (size_t c = 0; c < w.contacts.size(); ++c)
    if (w.contacts.i[c] == A && w.contacts.j[c] == D) row = c;
  REQUIRE(row < w.contacts.size());
  CHECK(w.contacts.law[row] == ContactLaw::SmoothJoint);
  const double delta = 2.6 * R - v * 1e-7 * steps - 2 * R;  // negative distance past touching
  const double kn = 1e12 * 3.14159265358979323846 * R * R;
  CHECK(w.contacts.normal_force[row] == Approx(kn * (-delta) * std::cos(th)).epsilon(1e-6));
}

TEST_CASE("a crossing bond left intact never becomes a smooth joint", "[joint]") {
  // A is bonded across z = 0 to B and to D: two crossing bonds.
  // Ratio 0.5 activates exactly one; A is then on a pre-crack, but the other pair is in
  // kept_bonds, so re-creating its contact row (as the neighbour list does) keeps it linear.
  const double R = 0.25e-3;
  World w;
  const double th = 0.7;  // both partners 40 deg off the normal, on either side: 2.6 R apart
  w.add_particle({0, 0, -R}, R);
  w.add_particle({-2.0 * R * std::sin(th), 0, -R + 2.0 * R * std::cos(th)}, R);
  w.add_particle({2.0 * R * std::sin(th), 0, -R + 2.0 * R * std::cos(th)}, R);
  REQUIRE(install_bonds(w, w.materials.bond, 1e-9) == 2);
  const JointActivation a = install_joint_planes(w, {plane({0, 0, 0}, {0, 0, 1}, 0.5, 2)})[0];
  REQUIRE(a.crossing == 2);
  REQUIRE(a.activated == 1);
  size_t kept = w.bonds.state[0] == BondState::Intact ? 0 : 1;
  for (size_t c = 0; c < w.contacts.size(); ++c) {
    if (w.contacts.i[c] != w.bonds.i[kept] || w.contacts.j[c] != w.bonds.j[kept]) continue;
    CHECK(w.contacts.law[c] == ContactLaw::Linear);
    assign_joint_law(w, c);
    CHECK(w.contacts.law[c] == ContactLaw::Linear);
  }
}

TEST_CASE("a 0 % joint plane leaves a compression run bitwise unchanged", "[joint][determinism]") {
  auto run = [](bool with_plane) {
    World w = lattice(5, 5, 8);
    if (with_plane) install_joint_planes(w, {plane({0, 0, 8.5 * 0.25e-3}, {0, 1, 1}, 0.0, 9)});
    w.walls.velocity[0] = {0, 0, 0.05};
    w.walls.velocity[1] = {0, 0, -0.05};
    test::run_steps(w, 400);
    return w.particles.position;
  };
  const auto a = run(false), b = run(true);
  REQUIRE(a.size() == b.size());
  bool same = true;
  for (size_t p = 0; p < a.size(); ++p)
    same = same && a[p].x == b[p].x && a[p].y == b[p].y && a[p].z == b[p].z;
  CHECK(same);
}

TEST_CASE("a defect zone draws its flaws among all bonds whose midpoint lies in the slab", "[joint]") {
  // 10 x 10 x 10 lattice of spacing 2R: vertical bonds have their midpoints at even multiples of R
  // in z, horizontal ones at odd multiples. A slab of thickness 3R about z = 10 R holds the
  // midpoints at z = 9R, 10R and 11R: the horizontal bonds of two layers and the vertical bonds
  // of one, counted independently below; every bond of the slab is a candidate.
  const double R = 0.25e-3;
  World w = lattice(10, 10, 10);
  JointSpec s = plane({0, 0, 10 * R}, {0, 0, 1}, 0.25, 9);
  s.thickness = 3 * R;
  s.open = true;
  size_t expected = 0;
  for (size_t b = 0; b < w.bonds.size(); ++b) {
    const double zm = 0.5 * (w.particles.position[w.bonds.i[b]].z + w.particles.position[w.bonds.j[b]].z);
    expected += std::fabs(zm - 10 * R) <= 1.5 * R;
  }
  REQUIRE(expected > 300);
  const JointActivation a = install_joint_planes(w, {s})[0];
  CHECK(a.crossing == expected);
  CHECK(a.activated == activated_count(expected, 0.25));
  for (size_t b : defect_bonds(w)) {
    const double zm = 0.5 * (w.particles.position[w.bonds.i[b]].z + w.particles.position[w.bonds.j[b]].z);
    CHECK(std::fabs(zm - 10 * R) <= 1.5 * R);  // only bonds of the zone
  }
}

TEST_CASE("an open flaw carries no force where a closed one carries the replaced bond's",
          "[joint][analytic]") {
  // Two balls bonded across the plane x = R, pressed together by d at rest (kinematic): a
  // closed flaw (the bond's stiffness: sj_kn A = E_bar* / (2R) pi R^2) pushes back with
  // sj_kn A d plus the linear contact it replaced no longer acting; an open flaw with nothing.
  const double R = 0.25e-3, d = 1e-7;
  for (const bool open : {false, true}) {
    World w = test::bonded_pair(R, BondMaterial{});
    install_bonds(w, w.materials.bond, 1e-9);
    JointSpec s = plane({R, 0, 0}, {1, 0, 0}, 1.0, 1);
    s.open = open;
    REQUIRE(install_joint_planes(w, {s})[0].activated == 1);
    w.particles.position[1].x -= d;  // pressed together by d, both balls held
    step(w);
    REQUIRE(w.contacts.size() == 1);
    REQUIRE(w.contacts.law[0] == ContactLaw::SmoothJoint);
    const double kA = w.materials.bond.modulus / (2 * R) * std::acos(-1.0) * R * R;  // written out
    CAPTURE(open);
    if (open)
      CHECK(w.contacts.normal_force[0] == 0.0);
    else
      CHECK(w.contacts.normal_force[0] == Approx(kA * d).epsilon(1e-6));  // d / R = 4e-4: linear
  }
}

TEST_CASE("a lone bond activated on a plane is released and its pair meets on the plane's normal",
          "[joint][analytic]") {
  // A and B are bonded touching along e, 40 deg from the joint normal z, and pulled 0.01 R
  // apart: with a Verlet skin of 1e-15 m the pair has no contact row, the bond is a lone bond,
  // in tension. Activated, it becomes a defect without a row: nothing takes its force over (an
  // unbonded smooth joint across an open gap carries none, section 3.2), no crack is recorded.
  // When B is pushed back past touching by delta, the neighbour list creates the pair's row:
  // a smooth joint on the plane the scene gave, n_j = z (section 3.1), not on the pair's e, whose
  // faces touch when the balls do: Fn = kn_sj delta (e . n_j), as for any new contact across
  // the plane.
  const double R = 0.25e-3, th = 40.0 * 3.14159265358979323846 / 180.0;
  const Vec3 e{std::sin(th), 0, std::cos(th)};
  World w = bonded_kinematic_pair(-R * e, R * e, R, 1e-7, 1e-15);
  const uint32_t A = 0, B = 1;
  const double v = 1.0;  // m/s: 0.01 R in 25 steps of 0.1 us
  w.particles.velocity[B] = v * e;
  test::run_steps(w, 25);
  REQUIRE(w.neighbours.lone_bonds.size() == 1);
  REQUIRE(w.bonds.normal_force[0] < 0.0);  // in tension
  JointSpec s = plane({0, 0, 0}, {0, 0, 1}, 1.0, 1);
  s.normal_stiffness = 1e12;
  const JointActivation a = install_joint_planes(w, {s})[0];
  REQUIRE(a.activated == 1);
  CHECK(w.bonds.state[0] == BondState::None);
  CHECK(w.bonds.normal_force[0] == 0.0);
  CHECK(norm(w.bonds.shear_force[0]) == 0.0);
  w.particles.velocity[B] = Vec3{};
  step(w);
  CHECK(w.contacts.size() == 0);
  CHECK(norm(w.particles.force[B]) == 0.0);  // released, nothing across the gap
  w.particles.velocity[B] = -v * e;          // back 0.01 R, then 0.05 R past touching
  const int steps = 150;
  test::run_steps(w, steps);
  REQUIRE(w.contacts.size() == 1);
  CHECK(w.contacts.i[0] == A);
  CHECK(w.contacts.law[0] == ContactLaw::SmoothJoint);
  CHECK(w.contacts.normal[0].z == 1.0);  // the plane's normal, oriented along B - A (x = y = 0)
  CHECK(w.contacts.normal[0].x == 0.0);
  const double delta = v * 1e-7 * (steps - 25);  // past touching
  const double kn = 1e12 * 3.14159265358979323846 * R * R;
  // delta / R = 0.05 and the row's u_ref is set from the positions of the step that created it:
  // linear in delta up to the 1e-6 of the existing analytic new-contact test.
  CHECK(w.contacts.normal_force[0] == Approx(kn * delta * std::cos(th)).epsilon(1e-6));
  CHECK(w.cracks.empty());
}

TEST_CASE("a bond activated after its pair turned takes the plane's normal and its pair's force",
          "[joint][analytic]") {
  // A and B are bonded touching along z, then B is pushed in along e, 30 deg off z, and held:
  // the pair's normal (the row's and the bond's history, shared) has turned away from the joint
  // normal z. Activated, the smooth joint must lie on the plane the scene gave (n_j = z, section
  // 3.1), not on the pair's current normal, and carry the compressive part along n_j of the
  // force the pair transmitted (linear contact + bond) (section 3.3 step 3): at the same
  // positions the next step gives Fn = F_before . n_j, F_before read off ball B's resultant.
  const double R = 0.25e-3, th = 30.0 * 3.14159265358979323846 / 180.0;
  const Vec3 e{std::sin(th), 0, std::cos(th)};
  World w = bonded_kinematic_pair({0, 0, 0}, {0, 0, 2 * R}, R, 1e-8, 0.0);
  const uint32_t A = 0, B = 1;
  const double v = 1.0;  // m/s: 2e-3 R in 50 steps of 0.01 us, sheared and pressed
  w.particles.velocity[B] = -v * e + Vec3{2 * v, 0, 0};
  test::run_steps(w, 50);
  w.particles.velocity[B] = Vec3{};
  step(w);  // forces at rest
  REQUIRE(w.contacts.size() == 1);
  const Vec3 f_before = w.particles.force[B];
  const Vec3 branch = w.particles.position[B] - w.particles.position[A];
  REQUIRE(dot(f_before, branch) > 0.0);               // compressed
  REQUIRE(std::fabs(w.contacts.normal[0].x) > 1e-4);  // the pair's normal has turned off z
  const JointActivation a = install_joint_planes(w, {plane({0, 0, R}, {0, 0, 1}, 1.0, 1)})[0];
  REQUIRE(a.activated == 1);
  step(w);
  CHECK(w.contacts.law[0] == ContactLaw::SmoothJoint);
  CHECK(w.contacts.normal[0].z == 1.0);  // x = y = 0: not the pair's turned normal
  CHECK(w.contacts.normal[0].x == 0.0);
  // the force taken over: round-off only (the existing take-over test's bound)
  CHECK(w.contacts.normal_force[0] == Approx(f_before.z).epsilon(1e-9));
}

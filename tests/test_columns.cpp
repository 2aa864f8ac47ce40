// test_columns.cpp: the row operations derived from each table's column list (ecs/columns.hpp):
// append, set, copy and gather move whole rows; an optional column stays absent or holds one
// value per row; a sparse column's values move with their rows; every table keeps one value per
// row in every column through building, stepping, breaking, permuting, removing and flaw
// activation; the byte count follows the capacity of every column.
#include <catch2/catch.hpp>
#include <optional>

#include "ecs/columns.hpp"
#include "scenes/box_specimen.hpp"
#include "scenes/joint_builder.hpp"
#include "worlds.hpp"

using namespace gf;

namespace {

bool all_lengths_agree(const World& w) {
  return lengths_agree(w.particles) && lengths_agree(w.contacts) && lengths_agree(w.wall_contacts) &&
         lengths_agree(w.bonds) && lengths_agree(w.walls) && lengths_agree(w.joints) &&
         lengths_agree(w.store);
}

// Whether, of the intact bonds, exactly those without a linear contact row keep their own normal
// (kernels/bond_normal.hpp; a bond broken since the last build may keep the one it broke with).
bool own_normals_where_no_linear_row(const World& w) {
  const auto& B = w.bonds;
  std::vector<uint8_t> on_linear_row(B.size(), 0);
  for (size_t c = 0; c < w.contacts.size(); ++c) {
    const uint32_t b = w.neighbours.contact_bond[c];
    if (b != kNoBond && w.contacts.law[c] == ContactLaw::Linear) on_linear_row[b] = 1;
  }
  bool right = true;
  for (size_t b = 0; b < B.size(); ++b)
    if (B.state[b] == BondState::Intact)
      right = right && (on_linear_row[b] == 0) == (B.normal.find(b) != nullptr);
  return right;
}

// Whether exactly the smooth-joint rows have a joint plane (ContactTable::joint, a sparse column).
bool joints_follow_laws(const ContactTable& C) {
  bool follow = true;
  for (size_t c = 0; c < C.size(); ++c)
    follow = follow && (C.law[c] == ContactLaw::SmoothJoint) == (C.joint.find(c) != nullptr);
  return follow;
}

}  // namespace

TEST_CASE("append, set, copy and gather move whole rows", "[unit][ecs]") {
  WallContactTable t;
  for (uint32_t k = 0; k < 3; ++k)
    append_row(t, k, 10 * k, 1.0 * k, 2.0 * k, 0.5, 0.0, Vec3{0, 0, 1.0 * k}, Vec3{1, 0, 0}, 3.0 * k);
  REQUIRE(t.size() == 3);
  REQUIRE(lengths_agree(t));
  set_row(t, 0, uint32_t{7}, uint32_t{8}, 9.0, 9.0, 9.0, 9.0, Vec3{9, 9, 9}, Vec3{9, 9, 9}, 9.0);
  CHECK(t.ball[0] == 7);
  CHECK(t.normal_force[0] == 9.0);
  WallContactTable other = t;
  copy_row(other, 1, t, 2);  // every column of row 2, nothing else
  CHECK(other.ball[1] == 2);
  CHECK(other.wall[1] == 20);
  CHECK(other.shear_force[1].z == 2.0);
  CHECK(other.normal_force[1] == 6.0);
  CHECK(other.ball[2] == 2);
  const std::vector<uint32_t> rows = {2, 0};  // drop row 1, swap the others
  gather_rows(t, rows);
  REQUIRE(t.size() == 2);
  REQUIRE(lengths_agree(t));
  CHECK(t.ball[0] == 2);
  CHECK(t.kn[0] == 2.0);
  CHECK(t.ball[1] == 7);
  CHECK(t.normal_force[1] == 9.0);
  resize_rows(t, 5);
  CHECK(lengths_agree(t));
  CHECK(t.size() == 5);
  CHECK(t.kn[4] == 0.0);
}

TEST_CASE("an optional column is absent or holds one value per row", "[unit][ecs]") {
  // The bond strengths are optional columns (ecs/bonds.hpp): absent in one table, own in the other.
  BondTable absent, own;
  for (uint32_t k = 0; k < 3; ++k) {
    const double d = 1.0 * k;
    // i, j, state, radius, the strengths, rest length, F_n, F_s, M_t, M_b, normal (none of its own)
    append_row(absent, k, k + 1, BondState::Intact, d, std::optional<double>{}, std::optional<double>{}, d, d,
               Vec3{}, d, Vec3{}, std::optional<Vec3>{});
    append_row(own, k, k + 1, BondState::Intact, d, std::optional(10.0 * k), std::optional(20.0 * k), d, d,
               Vec3{}, d, Vec3{}, std::optional<Vec3>{});
  }
  REQUIRE(lengths_agree(absent));
  REQUIRE(lengths_agree(own));
  CHECK_FALSE(own_strengths(absent));
  CHECK(own_strengths(own));
  BondMaterial M;
  M.tensile_strength = 5.0;
  M.cohesion = 6.0;
  CHECK(bond_strength(absent, M, 2).tensile == 5.0);
  CHECK(bond_strength(absent, M, 2).cohesion == 6.0);
  CHECK(bond_strength(own, M, 2).tensile == 20.0);
  CHECK(bond_strength(own, M, 2).cohesion == 40.0);
  const std::vector<uint32_t> rows = {2, 0};
  gather_rows(absent, rows);
  gather_rows(own, rows);
  CHECK(absent.tensile_strength.empty());
  CHECK(own.tensile_strength == std::vector<double>{20.0, 0.0});
  resize_rows(absent, 5);
  resize_rows(own, 5);
  CHECK(lengths_agree(absent));
  CHECK(absent.cohesion.empty());
  CHECK(own.cohesion.size() == 5);
  give_own_strengths(absent, M);  // per-bond values from here on, starting at the material's
  CHECK(own_strengths(absent));
  CHECK(absent.tensile_strength == std::vector<double>(5, 5.0));
  shrink_rows_to_fit(absent);  // row_bytes counts a row without its optional columns
  CHECK(column_bytes(absent) == 5 * (row_bytes<BondTable>() + 2 * sizeof(double)));
  own.cohesion.pop_back();  // a present optional column of another length
  CHECK_FALSE(lengths_agree(own));
}

TEST_CASE("a sparse column's values move with their rows", "[unit][ecs]") {
  // The bonds' own normals are a sparse column (ecs/bonds.hpp): rows 1 and 3 of 4 have one.
  BondTable t;
  for (uint32_t k = 0; k < 4; ++k) {
    const double d = 1.0 * k;
    const std::optional<Vec3> normal = k % 2 ? std::optional(Vec3{d, 0, 0}) : std::nullopt;
    append_row(t, k, k + 1, BondState::Intact, d, std::optional<double>{}, std::optional<double>{}, d, d,
               Vec3{}, d, Vec3{}, normal);
  }
  REQUIRE(lengths_agree(t));
  REQUIRE(t.normal.entries() == 2);
  CHECK(t.normal.find(0) == nullptr);
  CHECK(t.normal.find(3)->x == 3.0);
  const std::vector<uint32_t> rows = {3, 2, 1};  // drop row 0, reverse the others
  gather_rows(t, rows);
  REQUIRE(lengths_agree(t));
  CHECK(t.normal.rows == std::vector<uint32_t>{0, 2});
  CHECK(t.normal.find(0)->x == 3.0);
  CHECK(t.normal.find(2)->x == 1.0);
  CHECK(t.normal.find(1) == nullptr);
  BondTable other = t;
  copy_row(other, 1, t, 0);  // the other columns only: the caller carries a sparse column's entries
  CHECK(other.radius[1] == 3.0);
  CHECK(other.normal.rows == std::vector<uint32_t>{0, 2});
  set_row(other, 1, uint32_t{0}, uint32_t{1}, BondState::Intact, 0.0, std::optional<double>{},
          std::optional<double>{}, 0.0, 0.0, Vec3{}, 0.0, Vec3{}, std::optional(Vec3{0, 1, 0}));
  set_row(other, 2, uint32_t{0}, uint32_t{1}, BondState::Intact, 0.0, std::optional<double>{},
          std::optional<double>{}, 0.0, 0.0, Vec3{}, 0.0, Vec3{}, std::optional<Vec3>{});
  CHECK(other.normal.rows == std::vector<uint32_t>{0, 1});
  CHECK(other.normal.find(1)->y == 1.0);
  resize_rows(other, 1);  // the value of the row cut goes with it
  CHECK(lengths_agree(other));
  CHECK(other.normal.rows == std::vector<uint32_t>{0});
  shrink_rows_to_fit(other);
  CHECK(column_bytes(other) == row_bytes<BondTable>() + sizeof(uint32_t) + sizeof(Vec3));
  other.normal.rows[0] = 5;  // an entry beyond the rows
  CHECK_FALSE(lengths_agree(other));
}

TEST_CASE("lengths_agree finds a column of another length", "[unit][ecs]") {
  ParticleTable p;
  resize_rows(p, 4);
  REQUIRE(lengths_agree(p));
  p.mass.pop_back();  // what a missed column in a hand-written row operation would leave
  CHECK_FALSE(lengths_agree(p));
}

TEST_CASE("every table keeps one value per row in every column", "[unit][ecs]") {
  World w = test::crushed_block();
  REQUIRE(all_lengths_agree(w));
  test::run_steps(w, 300);  // contacts form and bonds break: rebuilds merge both tables
  CHECK(all_lengths_agree(w));
  CHECK(own_normals_where_no_linear_row(w));
  std::vector<uint32_t> order(w.particles.size());
  for (uint32_t r = 0; r < order.size(); ++r) order[r] = static_cast<uint32_t>(order.size() - 1 - r);
  w.permute(order);
  CHECK(all_lengths_agree(w));
  std::vector<uint8_t> gone(w.particles.size(), 0);
  for (size_t p = 0; p < gone.size(); p += 7) gone[p] = 1;
  w.remove(gone);
  CHECK(all_lengths_agree(w));
  test::run_steps(w, 10);
  CHECK(all_lengths_agree(w));

  const BoxSpecimenSettings b{.nx = 4, .ny = 4, .nz = 6};
  World box;
  build_box_specimen(box, b);
  JointSpec s;
  s.name = "mid";
  s.point = {0, 0, 6 * b.radius};
  s.normal = {0, 0, 1};
  s.activated_ratio = 0.5;
  install_joint_planes(box, {s, s});  // two planes: the face and kept-bond lists grow with them
  CHECK(box.joints.size() == 2);
  CHECK(all_lengths_agree(box));
  CHECK(own_normals_where_no_linear_row(box));
  REQUIRE(box.contacts.joint.entries() > 0);
  CHECK(joints_follow_laws(box.contacts));
  std::vector<uint32_t> reversed(box.particles.size());
  for (uint32_t r = 0; r < reversed.size(); ++r) reversed[r] = static_cast<uint32_t>(reversed.size() - 1 - r);
  box.permute(reversed);  // the rows move: the next step's rebuild carries the joint planes
  test::run_steps(box, 2);
  CHECK(all_lengths_agree(box));
  CHECK(joints_follow_laws(box.contacts));
  CHECK(own_normals_where_no_linear_row(box));
}

TEST_CASE("column_bytes counts the capacity of every column", "[unit][ecs]") {
  BondTable t;
  CHECK(column_bytes(t) == 0);
  resize_rows(t, 1);
  shrink_rows_to_fit(t);
  const size_t row = column_bytes(t);  // one row of every column
  CHECK(row > 0);
  reserve_rows(t, 100);
  CHECK(column_bytes(t) >= 100 * row);
  shrink_rows_to_fit(t);
  CHECK(column_bytes(t) == row);
}

// test_pair_lanes.cpp: the 8-lane pair kernel (kernels/pair_lanes.hpp) against the scalar one
// (kernels/pair_row.hpp). Through a crushed bonded block (contacts open, close and slide, bonds
// break in both modes), every step's pair forces are computed from the same state both ways
// and every column they write must agree bit for bit.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cstring>

#include "kernels/pair_lanes.hpp"
#include "kernels/pair_row.hpp"
#include "worlds.hpp"

using namespace gf;

namespace {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

bool same_outputs(const World& a, const World& b) {
  const auto &C = a.contacts, &D = b.contacts;
  const auto &B = a.bonds, &E = b.bonds;
  return same_bits(C.shear_force, D.shear_force) && same_bits(C.normal, D.normal) &&
         same_bits(C.normal_force, D.normal_force) && same_bits(B.normal_force, E.normal_force) &&
         same_bits(B.shear_force, E.shear_force) && same_bits(B.twist_moment, E.twist_moment) &&
         same_bits(B.bend_moment, E.bend_moment) && same_bits(B.normal, E.normal) &&
         same_bits(B.state, E.state) && same_bits(B.broke_step, E.broke_step) &&
         same_bits(a.store.force, b.store.force) && same_bits(a.store.torque1, b.store.torque1) &&
         same_bits(a.store.torque2, b.store.torque2);
}

}  // namespace

TEST_CASE("8-lane pair kernel writes the scalar kernel's bits", "[determinism][unit]") {
  World w = test::crushed_block();
  test::run_steps(w, 1);  // first neighbour build
  size_t lane_blocks = 0, broken = 0, sliding = 0, steps_differing = 0;
  for (int k = 0; k < 3000; ++k) {
    World scalar = w, lanes = w;
    uint32_t broken_scalar = 0, broken_lanes = 0;
    const size_t rows = w.contacts.size();
    for (size_t c = 0; c < rows; ++c) broken_scalar += pair_row(scalar, c);
    for (size_t c0 = 0; c0 < rows; c0 += lanes::kWidth) {
      if (c0 + lanes::kWidth <= rows && lanes::pair_block(lanes, c0, broken_lanes)) {
        ++lane_blocks;
        continue;
      }
      for (size_t c = c0; c < std::min(rows, c0 + lanes::kWidth); ++c)
        broken_lanes += pair_row(lanes, c);
    }
    steps_differing += broken_scalar != broken_lanes || !same_outputs(scalar, lanes);
    broken += broken_scalar;
    const auto& C = scalar.contacts;
    for (size_t c = 0; c < rows; ++c)
      sliding += C.normal_force[c] > 0.0 && norm(C.shear_force[c]) >= C.friction[c] * C.normal_force[c];
    test::run_steps(w, 1);
  }
  CHECK(steps_differing == 0);
  CHECK(lane_blocks > 1000);  // the lanes did run, and on
  CHECK(broken > 10);         // blocks with breaking bonds
  CHECK(sliding > 100);       // and sliding contacts
}

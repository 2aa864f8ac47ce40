// gather.cpp: phase 2 of force accumulation. Each particle sums its incident interaction slots
// through the CSR list in ascending slot order (fixed by the data, so bitwise identical at any
// thread count). Wall resultants are summed serially in wall-contact order.
#include "kernels/row_loops.hpp"
#include "kernels/systems.hpp"

namespace gf {

void gather_forces(World& world) {
  auto& P = world.particles;
  const auto& S = world.store;
  for_row_chunks(0, P.size(), 2048, [&](const auto& range) {
    for (size_t p = range.begin(); p != range.end(); ++p) {
      Vec3 f, t;
      for (uint32_t e = S.offset[p]; e != S.offset[p + 1]; ++e) {
        const uint32_t slot = S.entry[e] >> 1;
        if (S.entry[e] & 1u) {  // body 2
          f += S.force[slot];
          t += S.torque2[slot];
        } else {  // body 1
          f -= S.force[slot];
          t += S.torque1[slot];
        }
      }
      P.force[p] = f;
      P.torque[p] = t;
    }
  });
  auto& W = world.walls;
  for (size_t w = 0; w < W.size(); ++w) W.force[w] = Vec3{};
  const auto& C = world.wall_contacts;
  for (size_t c = 0; c < C.size(); ++c) W.force[C.wall[c]] += S.force[S.wall_begin + c];
}

}  // namespace gf

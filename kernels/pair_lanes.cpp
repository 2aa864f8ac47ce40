// pair_lanes.cpp: the ball-ball pair kernel for a block of W consecutive contact rows in the
// lanes of one SIMD vector. Highway compiles this file once per target (foreach_target.h: AVX3
// with W = 8, AVX2 with 4, SSE4 with 2) and HWY_DYNAMIC_DISPATCH runs the widest that the CPU
// supports; on a CPU with none of them the fallback target (SCALAR, or EMU128 with compilers
// that Highway trusts with it) has blocks of one row, the scalar row. A block takes the common
// case only: every row has the linear law, bonded rows only where the bond material has zero
// friction angle, and every spin angle is within the polynomial bound of spin_turn(); any
// other block, and a short last block, runs row by row (kernels/pair_row.hpp).
//
// The lanes evaluate the law text of the scalar row (pair_geometry, pair_motion,
// spin_turn_polynomial, plane_turn, rotate_into_plane, linear_contact_law, update_bond,
// torque_on_1, torque_on_2) instantiated with Lanes<W> (kernels/lanes.hpp), the row's branches
// as selects, so a row gives the same bits in either path and at every width
// (tests/test_pair_lanes.cpp).
// Blocks start at multiples of W, so which rows take which path does not depend on the thread
// count. Each task runs the bond law with or without its rate law (a template flag chosen once
// per task, kernels/bond_update.hpp), so the rate-independent kernel has no test of it.
// The stages below: admit the rows, build their frame, the contact law, the bonds, the slots;
// moving columns in and out of the lanes is kernels/lane_io-inl.hpp.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "kernels/pair_lanes.cpp"
#define HWY_DISABLED_TARGETS HWY_SSSE3  // SSSE3-only CPUs (before 2008) take the fallback
#include <hwy/foreach_target.h>         // before highway.h
#include <hwy/highway.h>

#include <algorithm>

#include "kernels/pair_lanes.hpp"
#include "kernels/pair_row.hpp"

// The law templates are compiled for the baseline and inlined into each target's kernel (they
// are all always_inline); GCC warns that their wider vector arguments would change the ABI of
// an out-of-line copy, which never exists.
#pragma GCC diagnostic ignored "-Wpsabi"

#include "kernels/lane_io-inl.hpp"

HWY_BEFORE_NAMESPACE();
namespace gf::lanes::HWY_NAMESPACE {

#if HWY_TARGET == HWY_SCALAR || HWY_TARGET == HWY_EMU128
inline constexpr size_t kWidth = 1;
template <bool Rated>
HWY_INLINE bool block(World&, size_t) {
  return false;
}
#else
// The rows of a block as its lanes read them.
struct Block {
  Rows a, b;      // particle rows of body 1 and body 2
  Rows bond;      // bond rows, 0 where the row has no intact bond (never written there)
  RMask bonded;   // the row has an intact bond
  bool bond_run;  // every row bonded, to bond rows bond.r[0] ..: plain loads and stores
};

// Whether the lanes take rows c0 .. c0+W-1: all linear contacts, and bonded ones only if the
// bond material has zero friction angle (tan(phi) = phi = +-0 needs no libm call).
HWY_INLINE bool admit(const World& world, size_t c0, Block& k) {
  const auto& C = world.contacts;
  const auto& B = world.bonds;
  const uint32_t* bond = &world.neighbours.contact_bond[c0];
  const ContactLaw* law = &C.law[c0];
  bool fits = true, run = true;
  uint8_t bonded_bits = 0;
  for (size_t l = 0; l < kWidth; ++l) {
    const bool bonded = bond[l] != kNoBond && B.state[bond[l]] == BondState::Intact;
    bonded_bits |= uint8_t(bonded) << l;
    fits &= law[l] == ContactLaw::Linear;
    run &= bonded && bond[l] == bond[0] + l;
  }
  if (!fits || (bonded_bits != 0 && world.materials.bond.friction_angle != 0.0)) return false;
  set_rows(k.a, &C.i[c0]);
  set_rows(k.b, &C.j[c0]);
  k.bonded = mask_of_bits(bonded_bits);
  set_rows(k.bond, bond, hn::LoadMaskBits(IndexTag(), &bonded_bits));
  k.bond_run = run;
  return true;
}

// The pair frame of the lanes and the balls' spins; false if a spin angle is beyond the
// polynomial bound.
HWY_INLINE bool frame(const World& world, const Block& k, PairFrame<R>& f, RV3& w1, RV3& w2) {
  const auto& P = world.particles;
  f = pair_geometry(gather(P.position, k.a), gather(P.position, k.b), gather(P.radius, k.a),
                    gather(P.radius, k.b));
  w1 = gather(P.spin, k.a);
  w2 = gather(P.spin, k.b);
  const R angle = pair_motion(f, gather(P.velocity, k.a), w1, gather(P.velocity, k.b), w2, world.clock.dt);
  if (!all(spin_polynomial_holds(angle))) return false;
  f.spin = spin_turn_polynomial(angle);
  return true;
}

// The linear law in every lane (overlap g_r - g); writes the rows' history and returns the
// contact force on body 2 (zero where not touching). Every row is linear (admit), so its friction
// (contact_friction, ecs/contacts.hpp) is the contact material M's.
HWY_INLINE RV3 contact(ContactTable& C, const ContactMaterial& M, size_t c0, const PairFrame<R>& f,
                       const PlaneTurn<R>& turn, const R& overlap) {
  const LinearContactForce<R> r =
      linear_contact_law(load_rows(C.kn, c0), load_rows(C.ks, c0), R(M.friction), overlap,
                         rotate_into_plane(load_rows(C.shear_force, c0), turn, f.normal, f.spin), f.d_shear);
  store_rows(C.shear_force, c0, r.fs);
  store_rows(C.normal, c0, f.normal);
  store_rows(C.normal_force, c0, r.fn);
  return r.fn * f.normal + r.fs;
}

// The bond columns of a block's lanes: rows bond.r[0] .. of a run, else gathered and scattered
// (only where a lane is bonded).
struct BondLanes {
  const Block& k;
  HWY_INLINE R get(const std::vector<double>& col) const {
    return k.bond_run ? load_rows(col, k.bond.r[0]) : gather(col, k.bond);
  }
  HWY_INLINE RV3 get(const std::vector<Vec3>& col) const {
    return k.bond_run ? load_rows(col, k.bond.r[0]) : gather(col, k.bond);
  }
  // The lanes' bond_strength() (ecs/bonds.hpp): the bonds' own strengths, or the material's.
  HWY_INLINE BondStrength<R> strength(const BondTable& B, const BondMaterial& M) const {
    if (own_strengths(B)) return {get(B.tensile_strength), get(B.cohesion)};
    return {R(M.tensile_strength), R(M.cohesion)};
  }
  template <class Col, class Value>
  HWY_INLINE void put(Col& col, const Value& v) const {
    if (k.bond_run)
      store_rows(col, k.bond.r[0], v);
    else
      scatter(col, k.bond, v, k.bonded);
  }
};

// The intact bonds of the lanes: their step (history, failure); adds the load of those that
// hold to F and Mb and returns the lanes whose bond broke, as bits.
template <bool Rated>
HWY_INLINE uint32_t bonds(World& world, const Block& k, const PairFrame<R>& f, const PlaneTurn<R>& turn,
                          const RV3& w1, const RV3& w2, RV3& F, RV3& Mb) {
  auto& B = world.bonds;
  const BondLanes io{k};
  const BondMaterial& M = world.materials.bond;
  const BondInput<R> in{io.get(B.radius), io.get(B.rest_length), io.get(B.shear_force),
                        io.get(B.twist_moment), io.get(B.bend_moment)};
  const BondStep<R> s =  // the material's friction angle is +-0 here (admit)
      update_bond<Rated>(in, f, turn, w1, w2, world.clock.dt, M, [&] { return io.strength(B, M); });
  io.put(B.normal_force, s.normal_force);
  io.put(B.shear_force, s.shear_force);
  io.put(B.twist_moment, s.twist_moment);
  io.put(B.bend_moment, s.bend_moment);
  const RMask broke = k.bonded && (s.failure.tensile || s.failure.shear);
  uint32_t broke_lanes = 0;
  if (any(broke)) {
    for (size_t l = 0; l < kWidth; ++l) {
      if (!broke.v[l]) continue;
      const size_t b = k.bond.r[l];
      // it broke with its row's normal of this step (kernels/bond_normal.hpp)
      B.state[b] = s.failure.tensile.v[l] ? BondState::Tensile : BondState::Shear;
      broke_lanes |= 1u << l;
    }
  }
  const RMask holds = k.bonded && !broke;
  F = select(holds, F + s.force, F);
  Mb = select(holds, Mb + s.moment, Mb);
  return broke_lanes;
}

// Lists the bonds of the lanes set in broke_lanes (note_broken_bond). Called once the block's
// slots are written, so that no lane value lives across the call.
HWY_INLINE void list_breaks(World& world, const Block& k, uint32_t broke_lanes) {
  for (size_t l = 0; l < kWidth; ++l)
    if (broke_lanes >> l & 1u) note_broken_bond(world, k.bond.r[l]);
}

// The slots of the lanes; a row neither touching nor bonded clears its slot.
HWY_INLINE void write_slots(ForceStore& S, size_t s0, const PairFrame<R>& f, const RV3& F, const RV3& Mb,
                            const RMask& loaded) {
  const RV3 none{};
  store_rows(S.force, s0, select(loaded, F, none));
  store_rows(S.torque1, s0, select(loaded, torque_on_1(f, F, Mb), none));
  store_rows(S.torque2, s0, select(loaded, torque_on_2(f, F, Mb), none));
}

template <bool Rated>
HWY_INLINE bool block(World& world, size_t c0) {
  Block k;
  if (!admit(world, c0, k)) return false;
  PairFrame<R> f;
  RV3 w1, w2;
  if (!frame(world, k, f, w1, w2)) return false;
  auto& C = world.contacts;
  // One plane turn from the rows' normal of the last step, which is also their bonds'
  // (kernels/bond_normal.hpp), rotates the contact's shear force and the bond's shear force
  // and moment; it is read before the contact law writes this step's.
  const PlaneTurn<R> turn = plane_turn(load_rows(C.normal, c0), f.normal);
  const R overlap = load_rows(C.ref_gap, c0) - f.gap;
  RV3 F = contact(C, world.materials.contact, c0, f, turn, overlap), Mb{};
  const uint32_t broke_lanes = any(k.bonded) ? bonds<Rated>(world, k, f, turn, w1, w2, F, Mb) : 0;
  write_slots(world.store, world.store.pair_begin + c0, f, F, Mb, !(overlap <= 0.0) || k.bonded);
  if (broke_lanes) list_breaks(world, k, broke_lanes);
  return true;
}
#endif  // a target with lanes

// Blocks k0 .. k1 with the rate-independent bond law or the rated one (kernels/bond_update.hpp).
template <bool Rated>
void blocks(World& world, size_t k0, size_t k1) {
  const size_t rows = world.contacts.size();
  if constexpr (kWidth == 1) {  // the fallback: blocks are rows
    for (size_t c = k0; c != k1; ++c) pair_row<Rated>(world, c);
    return;
  }
  for (size_t k = k0; k != k1; ++k) {
    const size_t c0 = k * kWidth, c1 = std::min(c0 + kWidth, rows);
    if (c1 - c0 == kWidth && block<Rated>(world, c0)) continue;
    for (size_t c = c0; c != c1; ++c) pair_row<Rated>(world, c);
  }
}

bool run_block(World& world, size_t c0) {
  return rate_law_on(world.materials.bond.rate) ? block<true>(world, c0) : block<false>(world, c0);
}

void run_blocks(World& world, size_t k0, size_t k1) {
  if (rate_law_on(world.materials.bond.rate))
    blocks<true>(world, k0, k1);
  else
    blocks<false>(world, k0, k1);
}

size_t lane_width() { return kWidth; }
int64_t lane_target() { return HWY_TARGET; }

}  // namespace gf::lanes::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace gf::lanes {

HWY_EXPORT(run_blocks);
HWY_EXPORT(run_block);
HWY_EXPORT(lane_width);
HWY_EXPORT(lane_target);

void pair_blocks(World& world, size_t k0, size_t k1) { HWY_DYNAMIC_DISPATCH(run_blocks)(world, k0, k1); }
bool pair_block(World& world, size_t c0) { return HWY_DYNAMIC_DISPATCH(run_block)(world, c0); }
size_t width() { return HWY_DYNAMIC_DISPATCH(lane_width)(); }
const char* target_name() { return hwy::TargetName(HWY_DYNAMIC_DISPATCH(lane_target)()); }
int64_t compiled_targets() { return HWY_TARGETS; }

}  // namespace gf::lanes
#endif

// pair_lanes.hpp: the ball-ball pair kernel for a block of 8 consecutive contact rows in the
// lanes of one vector (AVX-512: 8 doubles), for the common case only: every row has the linear
// law and, if bonded, an intact bond with zero friction angle. The other rows and any block
// whose spin angle leaves the polynomial range of spin_turn() go through the scalar kernel.
//
// Each lane performs the scalar kernel's operations (pair_geometry, pair_motion,
// apply_contact_law, update_bond, write_slot) in the same order, with the branches as selects,
// so a row gives the same bits in either kernel (tests/test_pair_lanes.cpp); blocks start at
// multiples of 8 rows, so which rows take which kernel does not depend on the thread count.
#pragma once
#include <cstddef>
#include <cstdint>
#if defined(__AVX512F__)
#include <immintrin.h>
#endif

#include "ecs/world.hpp"

namespace gf::lanes {

inline constexpr size_t kWidth = 8;
// The pair system uses the lanes only where the vectors are AVX-512 registers: lowered to SSE2
// (a build without -march=native), a block costs more instructions than 8 scalar rows (948
// against 783 per row, callgrind on yade-sorted). The lanes stay callable (and tested) there.
#if defined(__AVX512F__)
inline constexpr bool kUsed = true;
#else
inline constexpr bool kUsed = false;
#endif
using Dv = double __attribute__((vector_size(64)));
using Mv = int64_t __attribute__((vector_size(64)));  // comparison result: -1 true, 0 false

struct V3 {
  Dv x, y, z;
};

inline V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator-(const V3& a) { return {-a.x, -a.y, -a.z}; }
inline V3 operator*(Dv s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline V3 operator*(double s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline Dv dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline V3 select(Mv m, const V3& a, const V3& b) {
  return {m ? a.x : b.x, m ? a.y : b.y, m ? a.z : b.z};
}
inline Dv sqrt(Dv v) {
  Dv r;
  for (size_t l = 0; l < kWidth; ++l) r[l] = __builtin_sqrt(v[l]);
  return r;
}

// Row indices of the 8 lanes, as given and times 3 (the doubles of a Vec3 column; the scatters
// take them as signed 32-bit offsets, so a column may hold up to 2^31 / 3 rows).
struct Rows {
  alignas(32) uint32_t r[kWidth];
  alignas(32) uint32_t r3[kWidth];
  void finish() {
    for (size_t l = 0; l < kWidth; ++l) r3[l] = 3 * r[l];
  }
};

// Lanes of a column at the rows of a Rows (gather) and masked stores to them (scatter): AVX-512
// instructions, or lane loops where the vectors are not AVX-512 registers.
#if defined(__AVX512F__)
inline __m256i ix(const uint32_t* v) {
  return _mm256_load_si256(reinterpret_cast<const __m256i*>(v));
}
inline Dv load(__m256i k, const double* p) {  // (the unmasked gather warns in GCC 12)
  return Dv(_mm512_mask_i32gather_pd(_mm512_setzero_pd(), 0xff, k, p, 8));
}
inline __mmask8 lanes_of(Mv m) { return _mm512_test_epi64_mask(__m512i(m), __m512i(m)); }
inline Dv gather(const std::vector<double>& col, const Rows& i) {
  return load(ix(i.r), col.data());
}
// A Vec3 column's lanes: one masked 256-bit load of (x, y, z) per lane (the fourth double is
// masked off, so the last row may be read) and a transpose to (x0..7), (y0..7), (z0..7) by four
// 512-bit inserts, four two-source permutations and three 128-bit-lane shuffles. Measured here:
// 5.2 ns per Vec3 column against 8.7 ns for three 8-element gathers; the pair kernel takes 14-17 %
// less time in cache and 8-11 % less at 11k balls (bench/RESULTS.md section 11).
inline V3 gather(const std::vector<Vec3>& col, const Rows& i) {
  const double* p = &col.data()->x;
  auto two = [&](size_t l) {  // lanes l and l+1: [x y z 0 | x y z 0]
    return _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_maskz_loadu_pd(0x7, p + i.r3[l])),
                              _mm256_maskz_loadu_pd(0x7, p + i.r3[l + 1]), 1);
  };
  const __m512d q01 = two(0), q23 = two(2), q45 = two(4), q67 = two(6);
  const __m512i xy = _mm512_setr_epi64(0, 4, 8, 12, 1, 5, 9, 13);
  const __m512i zz = _mm512_setr_epi64(2, 6, 10, 14, 2, 6, 10, 14);
  const __m512d xy03 = _mm512_permutex2var_pd(q01, xy, q23);
  const __m512d xy47 = _mm512_permutex2var_pd(q45, xy, q67);
  const __m512d z03 = _mm512_permutex2var_pd(q01, zz, q23);
  const __m512d z47 = _mm512_permutex2var_pd(q45, zz, q67);
  return {Dv(_mm512_shuffle_f64x2(xy03, xy47, 0x44)), Dv(_mm512_shuffle_f64x2(xy03, xy47, 0xee)),
          Dv(_mm512_shuffle_f64x2(z03, z47, 0x44))};
}
inline void scatter(std::vector<double>& col, const Rows& i, Dv v, Mv use) {
  _mm512_mask_i32scatter_pd(col.data(), lanes_of(use), ix(i.r), __m512d(v), 8);
}
inline void scatter(std::vector<Vec3>& col, const Rows& i, const V3& v, Mv use) {
  double* p = &col.data()->x;
  const __m256i k = ix(i.r3);
  const __mmask8 m = lanes_of(use);
  _mm512_mask_i32scatter_pd(p, m, k, __m512d(v.x), 8);
  _mm512_mask_i32scatter_pd(p + 1, m, k, __m512d(v.y), 8);
  _mm512_mask_i32scatter_pd(p + 2, m, k, __m512d(v.z), 8);
}
// Rows c0 .. c0+7 of a column (contiguous): plain loads and stores; a Vec3 column's 24 doubles
// are moved between memory order (x0 y0 z0 x1 ...) and lane order (x0 .. x7, y0 .., z0 ..) by
// two two-source permutations per vector.
inline Dv load_rows(const std::vector<double>& col, size_t c0) {
  return Dv(_mm512_loadu_pd(&col[c0]));
}
inline void store_rows(std::vector<double>& col, size_t c0, Dv v) {
  _mm512_storeu_pd(&col[c0], __m512d(v));
}
inline V3 load_rows(const std::vector<Vec3>& col, size_t c0) {
  const double* p = &col[c0].x;
  const __m512d m0 = _mm512_loadu_pd(p), m1 = _mm512_loadu_pd(p + 8), m2 = _mm512_loadu_pd(p + 16);
  auto component = [&](const __m512i first, const __m512i second) {
    return Dv(_mm512_permutex2var_pd(_mm512_permutex2var_pd(m0, first, m1), second, m2));
  };
  return {component(_mm512_setr_epi64(0, 3, 6, 9, 12, 15, 0, 0),
                    _mm512_setr_epi64(0, 1, 2, 3, 4, 5, 10, 13)),
          component(_mm512_setr_epi64(1, 4, 7, 10, 13, 0, 0, 0),
                    _mm512_setr_epi64(0, 1, 2, 3, 4, 8, 11, 14)),
          component(_mm512_setr_epi64(2, 5, 8, 11, 14, 0, 0, 0),
                    _mm512_setr_epi64(0, 1, 2, 3, 4, 9, 12, 15))};
}
inline void store_rows(std::vector<Vec3>& col, size_t c0, const V3& v) {
  double* p = &col[c0].x;
  const __m512d x = __m512d(v.x), y = __m512d(v.y), z = __m512d(v.z);
  auto part = [&](const __m512i first, const __m512i second) {
    return _mm512_permutex2var_pd(_mm512_permutex2var_pd(x, first, y), second, z);
  };
  _mm512_storeu_pd(p, part(_mm512_setr_epi64(0, 8, 0, 1, 9, 0, 2, 10),
                           _mm512_setr_epi64(0, 1, 8, 3, 4, 9, 6, 7)));
  _mm512_storeu_pd(p + 8, part(_mm512_setr_epi64(0, 3, 11, 0, 4, 12, 0, 5),
                               _mm512_setr_epi64(10, 1, 2, 11, 4, 5, 12, 7)));
  _mm512_storeu_pd(p + 16, part(_mm512_setr_epi64(13, 0, 6, 14, 0, 7, 15, 0),
                                _mm512_setr_epi64(0, 13, 2, 3, 14, 5, 6, 15)));
}
#else
inline Dv gather(const std::vector<double>& col, const Rows& i) {
  Dv r;
  for (size_t l = 0; l < kWidth; ++l) r[l] = col[i.r[l]];
  return r;
}
inline V3 gather(const std::vector<Vec3>& col, const Rows& i) {
  V3 r;
  for (size_t l = 0; l < kWidth; ++l) {
    r.x[l] = col[i.r[l]].x;
    r.y[l] = col[i.r[l]].y;
    r.z[l] = col[i.r[l]].z;
  }
  return r;
}
inline void scatter(std::vector<double>& col, const Rows& i, Dv v, Mv use) {
  for (size_t l = 0; l < kWidth; ++l)
    if (use[l]) col[i.r[l]] = v[l];
}
inline void scatter(std::vector<Vec3>& col, const Rows& i, const V3& v, Mv use) {
  for (size_t l = 0; l < kWidth; ++l)
    if (use[l]) col[i.r[l]] = Vec3{v.x[l], v.y[l], v.z[l]};
}
inline Dv load_rows(const std::vector<double>& col, size_t c0) {
  Dv r;
  for (size_t l = 0; l < kWidth; ++l) r[l] = col[c0 + l];
  return r;
}
inline void store_rows(std::vector<double>& col, size_t c0, Dv v) {
  for (size_t l = 0; l < kWidth; ++l) col[c0 + l] = v[l];
}
inline V3 load_rows(const std::vector<Vec3>& col, size_t c0) {
  V3 r;
  for (size_t l = 0; l < kWidth; ++l) {
    r.x[l] = col[c0 + l].x;
    r.y[l] = col[c0 + l].y;
    r.z[l] = col[c0 + l].z;
  }
  return r;
}
inline void store_rows(std::vector<Vec3>& col, size_t c0, const V3& v) {
  for (size_t l = 0; l < kWidth; ++l) col[c0 + l] = Vec3{v.x[l], v.y[l], v.z[l]};
}
#endif

// Rows c0 .. c0+7. Returns false, having written nothing, unless they are all linear contacts
// whose bond, if intact, has zero friction angle (tan(phi) = +-0 needs no libm call) and whose
// spin angles are at most 2^-8 rad; otherwise writes the rows as the scalar kernel does and adds
// the bonds that broke to broken.
inline bool pair_block(World& world, size_t c0, uint32_t& broken) {
  const auto& P = world.particles;
  auto& C = world.contacts;
  auto& B = world.bonds;
  auto& S = world.store;
  const double dt = world.clock.dt;
  Rows a, b, bond;
  const size_t s0 = S.pair_begin + c0;
  Mv bonded;
  bool fits = true;
  for (size_t l = 0; l < kWidth; ++l) {
    const size_t c = c0 + l;
    a.r[l] = C.i[c];
    b.r[l] = C.j[c];
    const uint32_t k = world.neighbours.contact_bond[c];
    bonded[l] = k != kNoBond && B.state[k] == BondState::Intact ? -1 : 0;
    bond.r[l] = bonded[l] ? k : 0;
    fits &= C.law[c] == ContactLaw::Linear && (!bonded[l] || B.friction_angle[k] == 0.0);
  }
  if (!fits) return false;
  a.finish(), b.finish(), bond.finish();
  // pair_geometry
  const V3 x1 = gather(P.position, a), x2 = gather(P.position, b);
  const Dv R1 = gather(P.radius, a), R2 = gather(P.radius, b);
  const V3 branch = x2 - x1;
  const Dv dist = sqrt(dot(branch, branch));
  const V3 n = (1.0 / dist) * branch;
  const Dv gap = dist - (R1 + R2);
  const V3 point = x1 + (R1 + 0.5 * gap) * n;
  // pair_motion
  const V3 w1 = gather(P.spin, a), w2 = gather(P.spin, b);
  const V3 V = (gather(P.velocity, b) + cross(w2, point - x2)) -
               (gather(P.velocity, a) + cross(w1, point - x1));
  const V3 d_delta = dt * V;
  const V3 d_shear = d_delta - dot(d_delta, n) * n;
  const Dv angle = 0.5 * dt * dot(w1 + w2, n);
  const Mv small = (angle <= 0x1p-8) & (angle >= -0x1p-8);
  for (size_t l = 0; l < kWidth; ++l)
    if (!small[l]) return false;
  const Dv a2 = angle * angle;
  const Dv cs = 1.0 + a2 * (-0.5 + a2 * (1.0 / 24.0));
  const Dv sn = angle + angle * (a2 * (-1.0 / 6.0 + a2 * (1.0 / 120.0)));
  // plane_turn from the row's normal of the last step, which is also its bond's
  // (kernels/bond_normal.hpp), so one turn serves the contact's shear force and the bond's shear
  // force and moment; rotate_into_plane applies it
  const Dv zero = Dv{} + 0.0, one = zero + 1.0;
  const V3 n_old = load_rows(C.normal, c0);
  const Dv turn_c = dot(n_old, n);
  const Mv turn_ok = turn_c > -0.5;
  const V3 turn_k = select(turn_ok, cross(n_old, n), V3{zero, zero, zero});
  const Dv turn_cc = turn_ok ? turn_c : one, turn_inv = turn_ok ? 1.0 / (1.0 + turn_c) : zero + 0.5;
  auto rotate = [&](const V3& v) {
    const V3 r = turn_cc * v + cross(turn_k, v) + (dot(turn_k, v) * turn_inv) * turn_k;
    const V3 r_t = r - dot(r, n) * n;
    return cs * r_t + sn * cross(n, r_t);
  };
  // linear contact law (apply_contact_law, linear_contact_law)
  const Dv overlap = load_rows(C.ref_gap, c0) - gap;
  const Mv touching = ~(overlap <= 0.0);
  const Dv fn_c = load_rows(C.kn, c0) * overlap;
  const V3 fs_trial = rotate(load_rows(C.shear_force, c0)) -
                      load_rows(C.ks, c0) * d_shear;
  const Dv limit = load_rows(C.friction, c0) * fn_c;
  const Dv fs2 = dot(fs_trial, fs_trial);
  const V3 fs_c = select(fs2 > limit * limit, (limit / sqrt(fs2)) * fs_trial, fs_trial);
  store_rows(C.shear_force, c0, select(touching, fs_c, V3{zero, zero, zero}));
  store_rows(C.normal, c0, n);
  store_rows(C.normal_force, c0, touching ? fn_c : zero);
  V3 F = select(touching, fn_c * n + fs_c, V3{zero, zero, zero});
  V3 M{zero, zero, zero};
  // parallel bond (update_bond, bond_stresses, bond_shear_strength, bond_failure)
  bool any_bond = false;
  for (size_t l = 0; l < kWidth; ++l) any_bond |= bonded[l] != 0;
  if (any_bond) {
    // Bonds are paired with their rows in row order, so a block's bonds are usually the rows
    // b0 .. b0+7 of the bond table: then plain loads and stores instead of gathers and scatters.
    bool run = true;
    for (size_t l = 0; l < kWidth; ++l) run &= bonded[l] && bond.r[l] == bond.r[0] + l;
    const size_t b0 = bond.r[0];
    auto get = [&](const auto& col) { return run ? load_rows(col, b0) : gather(col, bond); };
    auto put = [&](auto& col, const auto& v) {
      if (run) store_rows(col, b0, v);
      else scatter(col, bond, v, bonded);
    };
    const V3 dtheta = dt * (w2 - w1);
    const Dv dtheta_t = dot(dtheta, n);
    const V3 dtheta_b = dtheta - dtheta_t * n;
    const double pi = 3.14159265358979323846;
    const Dv R = get(B.radius);
    const Dv I = pi * R * R * R * R / 4.0, A = pi * R * R, J = 2.0 * I;
    const Dv kn = get(B.kn), ks = get(B.ks);
    const Dv fn = kn * A * (get(B.rest_length) - dist);
    const V3 fs = rotate(get(B.shear_force)) - (ks * A) * d_shear;
    const Dv mt = get(B.twist_moment) - ks * J * dtheta_t;
    const V3 mb = rotate(get(B.bend_moment)) - (kn * I) * dtheta_b;
    put(B.normal_force, fn);
    put(B.shear_force, fs);
    put(B.twist_moment, mt);
    put(B.bend_moment, mb);
    const Dv q = 1.0 / (A * R);
    const Dv inv_area = q * R;
    const Dv axial = -fn * inv_area;
    const Dv beta = get(B.moment_factor);
    const Dv sigma = axial + beta * sqrt(dot(mb, mb)) * (4.0 * q);
    const Dv abs_mt = mt < 0.0 ? -mt : mt;
    const Dv tau = sqrt(dot(fs, fs)) * inv_area + beta * abs_mt * (2.0 * q);
    const Dv sigma_c = get(B.tensile_strength);
    const Dv tan_phi = get(B.friction_angle);  // +-0 (checked above)
    const Dv tau_c = get(B.cohesion) - (sigma_c < axial ? sigma_c : axial) * tan_phi;
    const Mv tensile = sigma >= sigma_c, shear = tau >= tau_c;
    const Mv intact = bonded & ~tensile & ~shear;
    for (size_t l = 0; l < kWidth; ++l) {
      if (!bonded[l] || intact[l]) continue;
      B.state[bond.r[l]] = tensile[l] ? BondState::Tensile : BondState::Shear;
      B.normal[bond.r[l]] = Vec3{n.x[l], n.y[l], n.z[l]};  // the normal it broke with
      B.broke_step[bond.r[l]] = world.clock.step;
      ++broken;
    }
    F = select(intact, F + (fn * n + fs), F);
    M = select(intact, M + (mt * n + mb), M);
  }
  // write_slot; a row neither touching nor bonded clears its slot
  const Mv loaded = touching | bonded;
  const V3 none{zero, zero, zero};
  store_rows(S.force, s0, select(loaded, F, none));
  store_rows(S.torque1, s0, select(loaded, cross(point - x1, -F) - M, none));
  store_rows(S.torque2, s0, select(loaded, cross(point - x2, F) + M, none));
  return true;
}

}  // namespace gf::lanes

// pair_lanes.hpp: the pair system's block kernel (kernels/pair_lanes.cpp) as the rest of the
// program calls it: Highway compiles it for several SIMD targets and picks, at the first call,
// the widest that this CPU supports (AVX-512: 8 lanes, AVX2: 4, SSE4 and the EMU128 fallback:
// 2). Block k holds contact rows k W .. k W + W - 1 of the lane width W of that target.
#pragma once
#include <cstddef>
#include <cstdint>

#include "ecs/world.hpp"

namespace gf::lanes {

// Blocks k0 .. k1-1: each in the lanes if it can be (see pair_block), else row by row
// (kernels/pair_row.hpp); the last block may be short. The bonds that break are listed
// (note_broken_bond, kernels/pair_row.hpp).
void pair_blocks(World& world, size_t k0, size_t k1);

// Rows c0 .. c0+W-1 in the lanes. Returns false, having written nothing, unless they are all
// linear contacts whose bond, if intact, has zero friction angle and whose spin angles are
// within the polynomial bound of spin_turn(); otherwise writes the rows as the scalar row
// does and lists the bonds that broke.
bool pair_block(World& world, size_t c0);

// The chosen target: its lane width W and Highway's name for it ("AVX3", "AVX2", "SSE4",
// "EMU128").
size_t width();
const char* target_name();

// The targets compiled into this binary (Highway target bits).
int64_t compiled_targets();

}  // namespace gf::lanes

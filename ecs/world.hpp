// world.hpp: the simulation world, a set of structure-of-arrays component tables.
// Systems (kernels/) read and write these tables; nothing here computes physics. The world
// owns the mapping between stable particle ids and dense rows: permute() and remove() rewrite
// every index that refers to a particle (contacts, bonds, wall contacts) so references stay
// valid, and invalidate the neighbour list.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

#include "ecs/bonds.hpp"
#include "ecs/contacts.hpp"
#include "ecs/cracks.hpp"
#include "ecs/force_store.hpp"
#include "ecs/joints.hpp"
#include "ecs/materials.hpp"
#include "ecs/particles.hpp"
#include "ecs/walls.hpp"

namespace gf {

struct Clock {
  uint64_t step = 0;  // steps taken
  double time = 0.0;  // s
  double dt = 0.0;    // current timestep, s
};

struct IntegrationSettings {
  double local_damping = 0.7;   // PFC local damping alpha (eq. 5.1)
  double safety_factor = 0.8;   // dt = f dt_crit (section 5.2)
  Vec3 gravity{0.0, 0.0, 0.0};  // m/s^2
  double fixed_dt = 0.0;        // > 0: use this dt instead of the estimate
};

struct NeighbourState {
  double skin = 0.0;                      // Verlet skin, m (0: chosen from the radii)
  std::vector<Vec3> position_at_build;    // (particles)
  std::vector<Vec3> wall_point_at_build;  // (walls)
  std::vector<uint32_t> contact_bond;     // (contacts) bond row on the contact's pair, or kNoBond
  std::vector<uint32_t> lone_bonds;       // bond rows whose pair is no candidate contact (or a
                                          // second bond on one pair), ascending
  bool valid = false;                     // false forces a rebuild on the next step
  uint64_t builds = 0;                    // number of rebuilds so far (diagnostic)
  double max_displacement = 0.0;          // largest ball displacement since the build, at the last
                                          // check, m (not finite: a position is not finite)
};

// The stability monitor's memory (kernels/stability_monitor.hpp).
struct MonitorState {
  double travel_limit = 0.0;         // largest travel allowed per step, m (set at rebuilds)
  double displacement_before = 0.0;  // NeighbourState::max_displacement one step before, m
};

struct World {
  ParticleTable particles;
  ContactTable contacts;
  WallContactTable wall_contacts;
  BondTable bonds;
  WallTable walls;
  JointPlaneTable joints;
  // The materials new contacts take during stepping: contact for new ball-ball rows, wall for
  // new ball-wall rows, bond and joint for the stiffness of smooth-joint rows that form across an
  // activated flaw (kernels/joint_planes.hpp); density gives added balls their mass. Set once
  // by the specimen builder; the rows already in the tables carry their own values (the bonds'
  // stiffnesses, friction angle and moment factor are the material's, and so are their strengths
  // unless they have their own columns: ecs/bonds.hpp).
  Materials materials;
  IntegrationSettings integration;
  Clock clock;
  NeighbourState neighbours;
  MonitorState monitor;
  ForceStore store;
  std::vector<CrackRecord> cracks;
  // The bonds that broke in this step's pair system, ascending (compute_pair_forces sets it,
  // record_cracks reads it).
  std::vector<uint32_t> bonds_broken_this_step;
  uint64_t next_id = 0;

  // Appends a ball; returns its dense row. Mass and inertia follow from the density.
  uint32_t add_particle(const Vec3& position, double radius, uint32_t group = 0);
  // Appends a planar wall; returns its row.
  uint32_t add_wall(const char* name, WallKind kind, const Vec3& point, const Vec3& normal, double friction);
  // Reorders particle rows so that new row r holds old row order[r]; remaps all references.
  void permute(std::span<const uint32_t> order);
  // Removes the particles whose flag in `remove` is set, with their contacts and bonds.
  void remove(std::span<const uint8_t> remove);
  // Dense row of a stable id, or -1 if absent (linear search; not for hot loops).
  int64_t row_of(uint64_t id) const;
  // Sets every particle's mass and inertia from its radius and the material density.
  void update_mass_from_density();
};

}  // namespace gf

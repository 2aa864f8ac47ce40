// calibration_model.hpp: the simulator as a calibration model (MacroModel: micro-parameters and
// packing seed -> E, nu, peak and the stress-strain curve), and the smaller specimen of the first
// calibration stage.
//
// The model:
//  * packed_simulator_model: packs once per seed (build_specimen with the scene as given) and,
//    for every evaluation, assigns the micro-parameters to a copy of that specimen before the
//    compression test (PFC calibration practice). Genesis itself depends on the contact
//    stiffnesses (the settling path and the timestep), so re-packing at every evaluation makes
//    E and the peak jump by several per cent for a 1e-7 change of a modulus (measured: 1199 vs
//    1225 bonds, peak 42.1 vs 37.9 MPa, 300 balls): a packing lottery no least-squares method
//    can converge through. With the packing fixed the model is a smooth function of the
//    parameters, apart from the discreteness of bond breaks.
//    Seeds pack concurrently, each once. With pinned packing contacts (genesis.hpp) these are
//    the specimens `grainfrac run` builds for the same scene and seed.
#pragma once
#include "ecs/world.hpp"
#include "scenes/scene.hpp"
#include "tools/calibration/calibration.hpp"

namespace gf {

// The scene with its grain geometry (height, side, radius, box edges, holes) scaled by
// `factor` and the ball radii kept: a specimen with factor^3 as many balls, same packing
// statistics. Lattice specimens scale their ball counts instead. Joints are not scaled (the
// calibrator refuses scenes with joints).
SceneDescription scaled_specimen(SceneDescription scene, double factor);

// Re-assigns the micro-parameters of a built specimen: every ball-ball contact, ball-platen
// contact and bond row is rescaled from `from` to `to` (stiffness by the modulus ratio, shear
// stiffness also by the stiffness-ratio ratio, strengths by their ratio, stored forces and
// moments with their stiffness), friction set, world materials replaced, timestep re-estimated.
void assign_micro_parameters(World& world, const MicroParameters& from, const MicroParameters& to);

MacroModel packed_simulator_model(const SceneDescription& scene);

}  // namespace gf

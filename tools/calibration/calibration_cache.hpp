// calibration_cache.hpp: a calibration's finished runs on disk, so that a calibration rerun into
// the same folder, or resumed after it was killed, reads them instead of simulating them again.
// Each model run (micro-parameters and packing seed on one specimen scene) is one entry of the
// result cache of tools/io/result_cache.hpp (OUT/cache for `grainfrac calibrate`), keyed by the
// text of everything the run is a function of: the program version, the version of the run
// procedure (calibration_cache.cpp), the resolved specimen scene with the run's packing seed
// (its packing contacts pinned, its materials those it is packed with, its loading) and the
// micro-parameters (micro_parameters_json: shortest round-trip decimals, exact). Its result is
// what the calibrator reads of a run: E, nu, the peak and the curve (strain and stress, for the
// whole-curve target), bit for bit, so a resumed calibration
// takes the same steps to the same parameters. An entry of another version, scene, seed or
// parameters is another key: not used.
// Threads and MPI ranks: lookups and stores are independent file operations (an entry is written
// atomically under a temporary name of its own host and process), so every rank reads and
// writes the folder directly; ranks that all run one search each store its entries, the last
// rename winning (they differ only in the wall time recorded).
#pragma once
#include <atomic>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>

#include "scenes/scene.hpp"
#include "tools/calibration/calibration.hpp"

namespace gf {

// How many runs this process simulated and read from the cache (all models sharing it).
struct CalibrationRunCounts {
  std::atomic<size_t> simulated{0}, from_cache{0};
};

// The key text of the run of `model_scene`'s model at parameters p and packing seed `seed`.
std::string calibration_run_key(const SceneDescription& model_scene, const MicroParameters& p, uint64_t seed);

// `model` (the model of `model_scene`, a function of the scene, parameters and seed alone) with
// its runs read from and stored in the cache folder.
MacroModel cached_model(MacroModel model, const SceneDescription& model_scene,
                        const std::filesystem::path& folder, std::shared_ptr<CalibrationRunCounts> counts);

}  // namespace gf

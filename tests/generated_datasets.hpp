// generated_datasets.hpp: measured data sets (../shared/specs/measured-data.md layout:
// dataset.toml and one CSV curve per test) generated for the diagnosis tests, each hiding one
// effect (hidden_effects.hpp) in DEM curves of small specimens (dem_base_curves.hpp).
//
// A data set: a list of test conditions; the base curve family: one DEM specimen per distinct
// geometry (packing seeds 101, 102, ... in the order the geometries first appear), one ball size
// for the whole set (the median specimen gets `balls` balls), so that tests at one geometry
// differ only by the effect and the noise (the specimen-to-specimen scatter of a few hundred
// balls, about 8 % in peak, is an artefact of the resolution, several times a lab's); for
// strength_heterogeneity each test draws its own bond strengths on that packing. Then the effect,
// its size drawn from `seed` uniformly in [size_lo, size_hi]; then measurement noise: Gaussian
// on every stress row (standard deviation noise_fraction x the curve's peak) and on the lateral
// strain (the same fraction of its largest value). The axial strain (the platen closure, the
// best measured quantity) stays exact, so the rows stay in increasing strain as the contract
// requires. Nothing in the files names the effect.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dem_base_curves.hpp"
#include "hidden_effects.hpp"
#include "scenes/scene.hpp"

namespace gf::test {

struct CurveColumns {  // optional CSV columns written
  bool lateral_strain = true, cracks = true;
};

struct DatasetRecipe {
  std::string name;  // [dataset] name (neutral: never the cause)
  HiddenCause cause = HiddenCause::none;
  std::vector<TestCondition> tests;
  double size_lo = 0.0, size_hi = 0.0;  // range of the drawn effect size (make_effect)
  size_t balls = 300;                   // balls in the median specimen
  uint64_t seed = 1;                    // effect size, noise and bond scatter
  double noise_fraction = 0.01;         // stress noise standard deviation / the curve's peak
  CurveColumns columns;
};

struct GeneratedDataset {
  std::filesystem::path folder;
  HiddenEffect effect;
  std::vector<TestCondition> tests;
  std::vector<CurveRows> clean;    // with the effect, before the noise
  std::vector<CurveRows> written;  // as in the CSV files
  double radius_min = 0.0;         // m, every specimen
};

// "t1", "t2", ...: the id of test k (from 0) and the stem of its curve file.
std::string test_id(size_t k);

// The paper's intact grain, the base scene of the DEM curves and of the diagnosis.
std::filesystem::path base_scene_file();

// The test recipes: 5 tests (small = true, the CI versions) or 9 (the full ones).
//   none:                   every condition varied (3 rates over 3 decades, 3 temperatures,
//                           2 heights), so that every cause is identifiable and none is there;
//   rate_dependence:        platen speeds 5.7e-5 to 5.7e-2 m/s, log-spaced (3 decades);
//   temperature_dependence: -60 to +20 C, evenly spaced, roles given (calibrate at the ends and
//                           the middle, validate between);
//   strength_heterogeneity, seating_nonlinearity: repeats at the reference condition;
//   platen_friction:        cylinders of 10.37 mm, H/D from 0.75 to 2, log-spaced, each at
//                           the platen speed of the reference's nominal strain rate 2 v / H =
//                           1 /s (as a lab keeps the strain rate of a height series), so that
//                           the rate does not vary with the height.
// The reference condition: hexagonal prism 5.7 x 11.4 mm, 5.7e-3 m/s, -40 C.
DatasetRecipe recipe_for(HiddenCause cause, bool small, size_t balls, uint64_t seed);

// Runs the DEM specimens (cached), applies the effect and the noise, writes the folder.
GeneratedDataset generate_dataset(const DatasetRecipe& recipe, const std::filesystem::path& folder);

// Writes dataset.toml and t<k>.csv files for the tests and their curves (replacing the folder).
void write_dataset_folder(const std::filesystem::path& folder, const std::string& name,
                          const std::vector<TestCondition>& tests, const std::vector<CurveRows>& curves,
                          const CurveColumns& columns);

}  // namespace gf::test

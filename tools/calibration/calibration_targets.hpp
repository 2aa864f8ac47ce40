// calibration_targets.hpp: the measured macro-properties a calibration aims at, read from
//  * a targets file, TOML   [targets] modulus_mpa = 585.09, poisson = 0.181, peak_mpa = 15.10
//    or JSON                {"modulus_mpa": 585.09, "poisson": 0.181, "peak_mpa": 15.10}
//    (poisson optional; no other keys), or
//  * a measured data set (its folder, its dataset.toml, or any TOML with a [dataset] table;
//    measured_data.hpp): each test's [test.summary], or for a test with a curve alone the
//    values read off its curve (curve_features.hpp: E by the runs' own 20-50 % least squares,
//    nu from lateral_strain, the peak); the tests with role = "calibrate", or all tests if
//    none has that role; several tests are averaged (nu only if every test gives it). The fitted
//    tests' curves are kept too (with their noise, curve_target.hpp), and the fit is left
//    Automatic: the whole curves are the target where the noise makes them the better one.
// Malformed files throw DataError (exit code 2), and so do values that are not finite in SI
// units. Other values are passed through so that the calibrator explains why a target is
// impossible (calibration.hpp); a value far beyond any propellant (modulus_mpa > 1e5, i.e.
// 100 GPa, or peak_mpa > 1e4) adds a warning naming the key and the likely mistake (a value
// in Pa under a key in MPa).
#pragma once
#include <filesystem>

#include <string>

#include "scenes/scene.hpp"
#include "tools/calibration/calibration.hpp"

namespace gf {

CalibrationTargets read_calibration_targets(const std::filesystem::path& file_or_dataset);

// A warning naming the first fitted test whose specimen is not the scene's grain (shape, height
// and side or diameter within 1 %, the holes), and how many others differ; empty if none does
// (or the targets come from a file of numbers).
std::string specimen_mismatch_warning(const CalibrationTargets& targets, const GrainSpec& grain);

}  // namespace gf

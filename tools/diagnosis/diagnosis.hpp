// diagnosis.hpp: `grainfrac diagnose DATASET_DIR --out OUT_DIR`, the pipeline end to end.
//
// 1. Input: the data set (measured_data.hpp; malformed input throws DataError before anything
//    is written), the base scene (SceneError), each test's conditions (conditions.hpp).
// 2. Specimens: one ball size for all tests, the median specimen getting `balls` balls; one
//    packing per (geometry, seed), reused by every run (specimen_scenes.hpp, simulations.hpp).
//    Every test is simulated at the base scene's platen speed and density scaling (the
//    quasi-static rate mapping: the baseline is rate-independent, so tests that differ only in
//    speed or temperature share one simulated curve; its error is measured by one run at half
//    the speed).
// 3. Stiffness ratio: when curves carry lateral strain, kappa (contact and bond together) is
//    set to the mean measured Poisson's ratio of the calibration tests from three probe runs
//    (kappa x 1/1.6, 1, 1.6) on the median specimen, interpolated in ln kappa.
// 4. Baseline: the response library's baseline curves (every geometry and seed); the modulus
//    and strength factors fitted through the similarity surrogate (candidate_fit.hpp). The
//    surrogate is exact for equal factors a = s and drifts as s/a departs from 1 (contacts
//    that were open close at other strains), so when the first fit moves s/a by more than
//    5 % the library is simulated again at the fitted factors and the fit repeated.
// 5. Discrepancies: features of data and baseline per test, trends with the conditions
//    (discrepancies.hpp).
// 6. Candidates: every cause of cause.hpp. A cause whose defining condition does not vary is
//    not identifiable and costs nothing. A scaling cause is fitted through the surrogate. A
//    shape cause is simulated on its grid (every geometry and seed) only when it is
//    identifiable, the scene takes its keys at every test and its signature is in the data (a
//    cause without its signature can never be named, so its grid would be spent for nothing).
//    Each is fitted on the calibration folds and scored on the held-out tests.
// 7. Naming: the best-scoring cause that is identifiable and whose signature is significant,
//    if its score beats the baseline's, its held-out gain 1 - after/before exceeds `min_gain`
//    and the error it explains, sqrt(before^2 - after^2), exceeds the noise floor
//    sqrt(noise^2 + seed^2 / K), the scatter of a mean over K packings; otherwise `none`.
// 8. Direct runs: every held-out test is simulated with its fold's baseline parameters, and
//    with the named cause's when the scene takes its keys (K seeds each); the gain is taken
//    from these direct runs and must confirm the naming; where the scene refuses them (a
//    scaling cause, e.g. a WLF shift beyond the parser's bound at some test) the extended
//    curves and the gain are the surrogate's, and the outputs say so with the parser's reason.
// Simulations are cached under OUT_DIR/cache (run_cache.hpp): a second run, or one after an
// interruption, reruns nothing that finished.
#pragma once
#include <filesystem>
#include <string>

#include "tools/diagnosis/diagnosis_result.hpp"

namespace gf::diagnosis {

struct DiagnosisOptions {
  std::filesystem::path dataset, out;
  std::string scene;       // base scene file ("": the paper's intact grain)
  size_t balls = 1500;     // balls of the median specimen
  int seeds = 2;           // packing seeds per geometry
  int jobs = 1;            // concurrent simulations
  double min_gain = 0.15;  // held-out gain a named cause must exceed
};

DiagnosisResult diagnose(const DiagnosisOptions& options);

}  // namespace gf::diagnosis

#pragma once
// The OA training study of paper 4.2 (Tables 6-8; conventions 9.2): N independent OA
// trainings (seeds 0..N-1, fresh samples and, for random maps, a fresh map each), each
// evaluated on the test course (course.h) together with ONE fixed SA policy.
//
// The fixed SA policy: trained once per study with default settings and saSeed (0) on a
// random map - the same command as the bundled samples/policies/sa.json - unless the
// caller passes one. It is also run alone on the course (the SA-only baseline, which must
// fail: the dropped boxes stand on its way).
//
// Ratios are over all N trainings: success = crossed the finish line without collision
// in time; low switching = successful AND action-switching frequency below 0.30 (a
// policy that crashes has no meaningful switching figure, and the paper's low-switching
// ratios never exceed its success ratios).
//
// Parallelism: `jobs` std::threads pull seeds from a shared counter; each training's
// result is stored at its seed's index, so the output does not depend on jobs.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sgrl/policy.h"
#include "sgrl/result.h"
#include "train/course.h"
#include "train/training.h"

namespace sgrl::tools {

struct StudySettings {
  int trainings = 100;                  ///< N >= 1; seeds 0..N-1
  TrainingMapChoice oaMap;              ///< training map of the OA policies
  TrainingSettings oaTraining;          ///< mdp must be ObstacleAvoiding
  int jobs = 1;                         ///< worker threads, >= 1
  double lowSwitchingThreshold = 0.30;  ///< "low" switching frequency: below this
  std::uint64_t saSeed = 0;             ///< seed of the fixed SA policy
};

struct StudyTraining {
  std::uint64_t seed = 0;
  int iterations = 0;
  bool converged = false;
  double finalWeightChange = 0.0;
  double trainingSeconds = 0.0;  ///< sampling + LSPI
  CourseRun run;                 ///< without trajectory
};

struct StudyResult {
  int trainings = 0;
  double successRatio = 0.0;
  double lowSwitchingRatio = 0.0;
  double meanIterations = 0.0;
  double seconds = 0.0;  ///< wall time of the whole study
  bool saOnlySuccess = false;
  CourseRun saOnly;
  std::vector<StudyTraining> details;  ///< by seed
};

/// Called after each finished training with (finished, total).
using StudyProgress = std::function<void(int done, int total)>;

/// The default SA policy (the bundled samples/policies/sa.json): SA MDP, random map,
/// 60,000 samples, default LSPI settings, the given seed.
Result<Policy> trainDefaultSaPolicy(std::uint64_t seed);

/// Runs the study. sa: the fixed SA policy (null: trainDefaultSaPolicy(saSeed)).
Result<StudyResult> runStudy(const Course& course, const StudySettings& settings, const Policy* sa = nullptr,
                             const StudyProgress& progress = {});

}  // namespace sgrl::tools

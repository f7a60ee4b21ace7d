// `sgrl study --trainings N --map office|random --reward concise|comparative [--penalty]
//  [--json] [--jobs J]`: the OA training study of paper 4.2 (Tables 6-8, conventions 9.2).
// docs/training-study.md.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "command.h"
#include "import_flags.h"
#include "train/course.h"
#include "train/course_render.h"
#include "train/office_map.h"
#include "train/policy_json.h"
#include "train/study.h"
#include "train/terminal_progress.h"
#include "train/training_cli.h"

namespace sgrl::cli {
namespace {

struct StudyCommandOptions {
  tools::TrainingOptions training;
  ImportFlags import;  ///< --collision-layer, --collision-objects, --coverage (Tiled --map files)
  int trainings = 100;
  int jobs = 0;  // 0: hardware concurrency
  bool json = false;
  bool details = false;
  bool quiet = false;
  std::string saPolicy;
  std::string png;
  int pngSeed = 0;
  std::vector<double> courseStart, courseGoal, finishLine;  // cells / world units
};

// Course overrides: --course-start X,Y and --course-goal X,Y (cells), --finish-line X1,Y1,X2,Y2.
std::optional<std::string> applyCourseOverrides(const StudyCommandOptions& o, tools::CourseSettings& course) {
  if (!o.courseStart.empty()) {
    if (o.courseStart.size() != 2) return "--course-start needs two cell coordinates X,Y";
    course.start = {static_cast<int>(o.courseStart[0]), static_cast<int>(o.courseStart[1])};
  }
  if (!o.courseGoal.empty()) {
    if (o.courseGoal.size() != 2) return "--course-goal needs two cell coordinates X,Y";
    course.goal = {static_cast<int>(o.courseGoal[0]), static_cast<int>(o.courseGoal[1])};
  }
  if (!o.finishLine.empty()) {
    if (o.finishLine.size() != 4) return "--finish-line needs four world coordinates X1,Y1,X2,Y2";
    course.finishA = {o.finishLine[0], o.finishLine[1]};
    course.finishB = {o.finishLine[2], o.finishLine[3]};
  }
  return std::nullopt;
}

nlohmann::json runJson(const tools::CourseRun& run) {
  return {{"success", run.success},         {"collided", run.collided},
          {"timed_out", run.timedOut},      {"seconds", run.seconds},
          {"decisions", run.decisions},     {"switching_frequency", run.switchingFrequency()},
          {"oa_decisions", run.oaDecisions}};
}

int run(const StudyCommandOptions& options) {
  if (options.trainings < 1 || options.trainings > 100000)
    return badInput("--trainings " + std::to_string(options.trainings) + " is not valid; expected 1 to 100000");
  if (options.jobs < 0 || options.jobs > 256)
    return badInput("--jobs " + std::to_string(options.jobs) + " is not valid; expected 1 to 256 (0: all cores)");
  if (options.pngSeed < 0 || options.pngSeed >= options.trainings)
    return badInput("--png-seed must name one of the trainings, 0 to " + std::to_string(options.trainings - 1));
  tools::TrainingOptions trainingOptions = options.training;
  trainingOptions.mdp = "oa";
  Result<tools::ResolvedTraining> resolved = tools::resolveTrainingOptions(trainingOptions);
  if (!resolved) return badInput(resolved.message());
  const std::string mapFile =
      resolved->map.kind == tools::TrainingMapKind::Random ? resolved->map.describe() : resolved->map.path;
  if (Status flags = applyImportFlags(options.import, mapFile, resolved->map.import); !flags)
    return badInput(flags.message());

  const std::string officePath = options.training.office.empty() ? tools::findOfficeMap() : options.training.office;
  Result<Grid> office = tools::makeTrainingMap(tools::trainingMapChoice("office", officePath), 0);
  if (!office) return badInput("course map: " + office.message());
  tools::CourseSettings courseSettings;
  if (auto problem = applyCourseOverrides(options, courseSettings)) return badInput(*problem);
  Result<tools::Course> course = tools::Course::build(*office, courseSettings);
  if (!course) return badInput(course.message());
  if (resolved->map.kind == tools::TrainingMapKind::File) {
    Result<Grid> probe = tools::makeTrainingMap(resolved->map, 0);
    if (!probe) return badInput("--map: " + probe.message());
  }

  std::optional<Policy> sa;
  if (!options.saPolicy.empty()) {
    Result<tools::PolicyFile> file = tools::readPolicyJson(options.saPolicy);
    if (!file) return badInput("--sa: " + file.message());
    if (file->policy.mdp() != MdpKind::SubgoalApproaching)
      return badInput("--sa " + options.saPolicy + " holds an OA policy; give an SA policy file");
    sa = std::move(file->policy);
  }

  tools::StudySettings settings;
  settings.trainings = options.trainings;
  settings.oaMap = resolved->map;
  settings.oaTraining = resolved->settings;
  const unsigned cores = std::thread::hardware_concurrency();
  settings.jobs = options.jobs > 0 ? options.jobs : static_cast<int>(cores == 0 ? 1 : cores);

  tools::TerminalProgress progress(options.quiet);
  progress.update("study: training 0 / " + std::to_string(options.trainings));
  Result<tools::StudyResult> study = tools::runStudy(*course, settings, sa ? &*sa : nullptr, [&](int done, int total) {
    progress.update("study: training " + std::to_string(done) + " / " + std::to_string(total));
  });
  progress.finish();
  if (!study) return badInput(study.message());

  nlohmann::json report;
  report["trainings"] = study->trainings;
  report["success_ratio"] = study->successRatio;
  report["low_switching_ratio"] = study->lowSwitchingRatio;
  report["mean_iterations"] = study->meanIterations;
  report["seconds"] = study->seconds;
  report["sa_only_success"] = study->saOnlySuccess;
  report["map"] = resolved->map.describe();
  report["reward"] = tools::oaRewardDescription(resolved->settings.sampling.oa);
  report["variant"] = resolved->settings.variant;
  report["samples"] = resolved->settings.sampling.sampleCount;
  report["jobs"] = settings.jobs;
  report["course"] = {{"boxes", course->boxes().size()},
                      {"plan_length", course->plan().length},
                      {"time_limit", course->timeLimit()},
                      {"sa_only", runJson(study->saOnly)}};
  if (options.details) {
    nlohmann::json list = nlohmann::json::array();
    for (const tools::StudyTraining& t : study->details) {
      nlohmann::json entry = runJson(t.run);
      entry["seed"] = t.seed;
      entry["iterations"] = t.iterations;
      entry["converged"] = t.converged;
      entry["training_seconds"] = t.trainingSeconds;
      list.push_back(entry);
    }
    report["details"] = list;
  }

  if (!options.png.empty()) {
    // Retrain the chosen seed (deterministic: the same policy) and record its run.
    const auto seed = static_cast<std::uint64_t>(options.pngSeed);
    Result<std::vector<Grid>> map = tools::makeTrainingMaps(settings.oaMap, seed);
    if (!map) return badInput(map.message());
    Result<tools::TrainingOutcome> trained =
        tools::trainPolicy(*map, settings.oaMap.describe(), settings.oaTraining, seed);
    if (!trained) return badInput(trained.message());
    Result<Policy> defaultSa = sa ? Result<Policy>(*sa) : tools::trainDefaultSaPolicy(settings.saSeed);
    if (!defaultSa) return badInput(defaultSa.message());
    const Result<tools::CourseRun> ran = course->run(*defaultSa, &trained->policy, true);
    if (!ran) return badInput(ran.message());
    const tools::CourseRun& run = *ran;
    if (Status written = tools::writeCourseRunPng(*course, run, options.png); !written)
      return badInput(written.message());
    report["png"] = options.png;
  }

  if (options.json) {
    std::printf("%s\n", report.dump(2).c_str());
    return kExitOk;
  }
  std::printf("study: %d OA trainings on %s, reward %s (%s variant), %zu samples each\n", study->trainings,
              report["map"].get<std::string>().c_str(), report["reward"].get<std::string>().c_str(),
              resolved->settings.variant.c_str(), resolved->settings.sampling.sampleCount);
  std::printf("successful policies:               %5.1f %%\n", 100.0 * study->successRatio);
  std::printf("switching frequency below 30 %%:    %5.1f %%\n", 100.0 * study->lowSwitchingRatio);
  std::printf("mean LSPI iterations:              %5.2f\n", study->meanIterations);
  std::printf("SA policy alone on the course:     %s\n", study->saOnlySuccess ? "passes" : "fails");
  std::printf("time: %.1f s with %d jobs\n", study->seconds, settings.jobs);
  if (!options.png.empty()) std::printf("wrote %s (seed %d)\n", options.png.c_str(), options.pngSeed);
  return kExitOk;
}

const CommandRegistration reg{
    "study", "OA training study on the test course: success and switching ratios (paper Tables 6-8, conventions 9.2)",
    [](CLI::App& sub) -> CommandRun {
      auto options = std::make_shared<StudyCommandOptions>();
      sub.add_option("--trainings", options->trainings, "Independent OA trainings, seeds 0..N-1")
          ->capture_default_str();
      addImportFlags(sub, options->import);
      tools::addTrainingOptions(sub, options->training, false);
      sub.add_option("--jobs", options->jobs, "Worker threads (default: all cores)");
      sub.add_flag("--json", options->json, "Print the results as JSON");
      sub.add_flag("--details", options->details, "With --json: one entry per training");
      sub.add_flag("--quiet", options->quiet, "No progress on stderr");
      sub.add_option("--sa", options->saPolicy, "Fixed SA policy file (default: train the default SA policy, seed 0)");
      sub.add_option("--png", options->png, "Draw the course run of one training (paper Figure 8)");
      sub.add_option("--png-seed", options->pngSeed, "Which training --png draws")->capture_default_str();
      sub.add_option("--course-start", options->courseStart, "Course start cell X,Y (default 29,47)")->delimiter(',');
      sub.add_option("--course-goal", options->courseGoal, "Course goal cell X,Y beyond the finish line (default 45,3)")
          ->delimiter(',');
      sub.add_option("--finish-line", options->finishLine,
                     "Finish line X1,Y1,X2,Y2 in world units (default 44,1,44,11)")
          ->delimiter(',');
      sub.footer("Example: sgrl study --trainings 100 --map random --reward concise --penalty --json");
      return [options] { return run(*options); };
    }};

}  // namespace
}  // namespace sgrl::cli

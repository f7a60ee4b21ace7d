// `sgrl train --mdp sa|oa --map office|random|<file> --reward concise|comparative
//  [--penalty] --samples N --seed S -o policy.json`: one LSPI training (conventions 8),
// written as a versioned JSON policy. docs/training-study.md.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.h"
#include "import_flags.h"
#include "train/course.h"
#include "train/course_render.h"
#include "train/office_map.h"
#include "train/policy_json.h"
#include "train/study.h"
#include "train/terminal_progress.h"
#include "train/training.h"
#include "train/training_cli.h"

namespace sgrl::cli {
namespace {

struct TrainCommandOptions {
  tools::TrainingOptions training;
  std::uint64_t seed = 0;
  std::string output;
  bool quiet = false;
  bool json = false;
  std::string coursePng;
  std::string saPolicy;
  ImportFlags import;  ///< --collision-layer, --collision-objects, --coverage (Tiled --map files)
};

std::string fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string scientific(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

// Drives the course with the new policy (OA: with the default SA or --sa; SA: alone).
int renderCourse(const TrainCommandOptions& options, const tools::ResolvedTraining& resolved, const Policy& trained,
                 nlohmann::json& report) {
  const std::string officePath = options.training.office.empty() ? tools::findOfficeMap() : options.training.office;
  Result<Grid> office = tools::makeTrainingMap(tools::trainingMapChoice("office", officePath), 0);
  if (!office) return badInput("--course-png: " + office.message());
  Result<tools::Course> course = tools::Course::build(*office);
  if (!course) return badInput("--course-png: " + course.message());
  const Policy* sa = &trained;
  const Policy* oa = nullptr;
  std::optional<Policy> ownSa;
  if (resolved.settings.mdp == MdpKind::ObstacleAvoiding) {
    oa = &trained;
    if (!options.saPolicy.empty()) {
      Result<tools::PolicyFile> file = tools::readPolicyJson(options.saPolicy);
      if (!file) return badInput("--sa: " + file.message());
      if (file->policy.mdp() != MdpKind::SubgoalApproaching)
        return badInput("--sa " + options.saPolicy + " holds an OA policy; give an SA policy file");
      ownSa = std::move(file->policy);
    } else {
      Result<Policy> trainedSa = tools::trainDefaultSaPolicy(0);
      if (!trainedSa) return badInput(trainedSa.message());
      ownSa = std::move(*trainedSa);
    }
    sa = &*ownSa;
  }
  const Result<tools::CourseRun> ran = course->run(*sa, oa, true);
  if (!ran) return badInput(ran.message());
  const tools::CourseRun& run = *ran;
  if (Status written = tools::writeCourseRunPng(*course, run, options.coursePng); !written)
    return badInput(written.message());
  report["course"] = {{"success", run.success},
                      {"collided", run.collided},
                      {"seconds", run.seconds},
                      {"switching_frequency", run.switchingFrequency()},
                      {"png", options.coursePng}};
  return kExitOk;
}

int run(const TrainCommandOptions& options) {
  Result<tools::ResolvedTraining> resolved = tools::resolveTrainingOptions(options.training);
  if (!resolved) return badInput(resolved.message());
  const std::string mapFile =
      resolved->map.kind == tools::TrainingMapKind::Random ? resolved->map.describe() : resolved->map.path;
  if (Status flags = applyImportFlags(options.import, mapFile, resolved->map.import); !flags)
    return badInput(flags.message());
  Result<std::vector<Grid>> map = tools::makeTrainingMaps(resolved->map, options.seed);
  if (!map) return badInput(map.message());

  tools::TerminalProgress progress(options.quiet);
  tools::TrainingProgress callbacks;
  callbacks.sampling = [&](std::size_t done, std::size_t total) {
    progress.update("sampling " + std::to_string(done * 100 / total) + " % (" + std::to_string(done) + " / " +
                    std::to_string(total) + ")");
  };
  callbacks.iteration = [&](int iteration, double change) {
    progress.line("LSPI iteration " + std::to_string(iteration) + ": weight change " + scientific(change));
  };
  progress.update("sampling 0 %");
  Result<tools::TrainingOutcome> outcome =
      tools::trainPolicy(*map, resolved->map.describe(), resolved->settings, options.seed, callbacks);
  progress.finish();
  if (!outcome) return badInput(outcome.message());

  if (Status written = tools::writePolicyJson(options.output, outcome->policy, &outcome->info); !written)
    return badInput(written.message());

  nlohmann::json report;
  report["policy"] = options.output;
  report["mdp"] = mdpKindName(resolved->settings.mdp);
  report["map"] = resolved->map.describe();
  report["reward"] = outcome->info.reward;
  report["seed"] = options.seed;
  report["samples"] = outcome->info.samples;
  report["iterations"] = outcome->lspi.iterations;
  report["converged"] = outcome->lspi.converged;
  report["final_weight_change"] = outcome->lspi.finalWeightChange;
  nlohmann::json history = nlohmann::json::array();
  for (const tools::LspiIteration& it : outcome->lspi.history)
    history.push_back({{"weight_change", it.weightChange}, {"policy_changes", it.policyChanges}});
  report["history"] = history;
  report["sampling_seconds"] = outcome->samplingSeconds;
  report["lspi_seconds"] = outcome->lspiSeconds;
  report["seconds"] = outcome->samplingSeconds + outcome->lspiSeconds;
  if (!options.coursePng.empty()) {
    if (int code = renderCourse(options, *resolved, outcome->policy, report); code != kExitOk) return code;
  }
  if (options.json) {
    std::printf("%s\n", report.dump(2).c_str());
    return kExitOk;
  }
  std::printf("trained %s policy on %s (%s), seed %llu: %zu samples\n", report["mdp"].get<std::string>().c_str(),
              report["map"].get<std::string>().c_str(), outcome->info.reward.c_str(),
              static_cast<unsigned long long>(options.seed), outcome->info.samples);
  std::printf("LSPI: %d iterations, final weight change %s (%s)\n", outcome->lspi.iterations,
              scientific(outcome->lspi.finalWeightChange).c_str(),
              outcome->lspi.converged ? "converged" : "iteration limit reached");
  std::printf("time: %s s (sampling %s s, LSPI %s s)\n",
              fixed(outcome->samplingSeconds + outcome->lspiSeconds, 2).c_str(),
              fixed(outcome->samplingSeconds, 2).c_str(), fixed(outcome->lspiSeconds, 2).c_str());
  if (report.contains("course")) {
    std::printf("course: %s, switching frequency %s -> %s\n",
                report["course"]["success"].get<bool>() ? "success" : "failure",
                fixed(report["course"]["switching_frequency"].get<double>(), 3).c_str(), options.coursePng.c_str());
  }
  std::printf("wrote %s\n", options.output.c_str());
  return kExitOk;
}

const CommandRegistration reg{
    "train", "Train an SA or OA policy with LSPI on random-policy samples (paper 3.4, conventions 8)",
    [](CLI::App& sub) -> CommandRun {
      auto options = std::make_shared<TrainCommandOptions>();
      addImportFlags(sub, options->import);
      tools::addTrainingOptions(sub, options->training, true);
      sub.add_option("--seed", options->seed, "Seed of the samples (and of the random map)")->capture_default_str();
      sub.add_option("-o,--output", options->output, "Policy JSON file to write (replaced atomically)")->required();
      sub.add_flag("--quiet", options->quiet, "No progress on stderr");
      sub.add_flag("--json", options->json, "Print the report as JSON");
      sub.add_option("--course-png", options->coursePng,
                     "Also drive the test course with the new policy and draw the run (paper Figure 8)");
      sub.add_option("--sa", options->saPolicy,
                     "SA policy file for --course-png with an OA policy "
                     "(default: train the default SA policy)");
      sub.footer(
          "Example: sgrl train --mdp oa --map random --reward concise --penalty --samples 60000 --seed 0 -o oa.json");
      return [options] { return run(*options); };
    }};

}  // namespace
}  // namespace sgrl::cli

// `smoothbench generate --family NAME --count N --seed S --out DIR`: a seeded family of scenario
// files (bench/scenario/scenario_generator.hpp); the same arguments give the same files everywhere.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "bench/cli/bench_commands.hpp"
#include "bench/cli/commands.hpp"
#include "bench/scenario/scenario_generator.hpp"

namespace smoothbench {
namespace {

constexpr std::string_view kCommand = "generate";

struct GenerateOptions {
  std::string family;
  int count = 0;
  std::uint64_t seed = 0;
  std::string out;
};

int runGenerate(const GenerateOptions& options) {
  auto files = writeScenarioFamily(options.family, options.count, options.seed, options.out);
  if (!files) {
    reportError(kCommand, files.error());
    return kExitInputError;
  }
  std::printf("smoothbench generate: wrote %zu scenarios of family %s (seed %llu) to %s\n",
              files->size(), options.family.c_str(), static_cast<unsigned long long>(options.seed),
              options.out.c_str());
  return kExitOk;
}

}  // namespace

void addGenerateCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<GenerateOptions>();
  const std::string families = fmt::format("{}", fmt::join(scenarioFamilies(), ", "));
  CLI::App* command =
      app.add_subcommand("generate", "Write a seeded family of generated scenario files");
  command->add_option("--family", options->family, "Family: " + families)->required();
  command->add_option("--count", options->count, "Number of scenarios")
      ->required()
      ->check(CLI::PositiveNumber);
  command->add_option("--seed", options->seed, "Seed (unsigned 64-bit)")->required();
  command->add_option("--out", options->out, "Output directory")
      ->required()
      ->check(CLI::Validator(checkOutDirectory, "DIR"));
  command->callback([options, &exit_code] { exit_code = runGenerate(*options); });
}

}  // namespace smoothbench

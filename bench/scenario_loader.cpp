// PLACEHOLDER: being written this session.
#include "bench/scenario_loader.hpp"

#include <stdexcept>

namespace smoothbench {
Expected<Problem> parseScenario(std::string_view, const std::string&) { return Error{"PLACEHOLDER"}; }
Expected<Problem> loadScenarioFile(const std::filesystem::path&) { return Error{"PLACEHOLDER"}; }
std::vector<std::filesystem::path> listScenarioFiles(const std::filesystem::path&) { return {}; }
}  // namespace smoothbench

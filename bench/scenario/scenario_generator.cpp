#include "bench/scenario/scenario_generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include <fmt/format.h>

#include "bench/io/atomic_write.hpp"
#include "solvers/parameters.hpp"

namespace smoothbench {
namespace {

// Uniform numbers from mt19937_64, mapped by hand so every standard library gives the same values.
class PortableRandom {
 public:
  explicit PortableRandom(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1) with 53 random bits.
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double low, double high) { return low + (high - low) * unit(); }
  /// Uniform integer in [low, high].
  int integer(int low, int high) {
    const int value = low + static_cast<int>(unit() * (high - low + 1));
    return value > high ? high : value;
  }

 private:
  std::mt19937_64 engine_;
};

double roundTo(double value, double step) {
  const double rounded = std::round(value / step) * step;
  // formatNumber writes the shortest text that reads back exactly; rounding through text keeps
  // e.g. 0.1·3 from printing as 0.30000000000000004.
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", step < 0.005 ? 3 : 2, rounded);
  return std::strtod(buffer, nullptr);
}

std::string numberList(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ", ";
    out += formatNumber(values[i]);
  }
  return out + "]";
}

struct Box {
  double x_max, y_max, z_max;  // lower corner is the origin
};

// `speed` is written only when given (NaN: the chord default), so random-2d/3d files keep their
// exact text.
std::string poseJson(const std::vector<double>& position, double yaw, double pitch, bool spatial,
                     double speed) {
  std::string out =
      "{\"position\": " + numberList(position) + ", \"yaw_deg\": " + formatNumber(yaw);
  if (spatial) out += ", \"pitch_deg\": " + formatNumber(pitch);
  if (!std::isnan(speed)) out += ", \"speed\": " + formatNumber(speed);
  return out + "}";
}

// What one generated scenario draws.
struct Draw {
  std::vector<double> start, goal;
  double start_yaw = 0, goal_yaw = 0, start_pitch = 0, goal_pitch = 0;
  double start_speed = std::nan(""), goal_speed = std::nan("");  // NaN: the chord default
  int degree = 0;
};

// random-2d / random-3d: the original sequence of draws (do not reorder: their files must stay
// byte-identical).
Draw drawRandom(PortableRandom& random, bool spatial) {
  const Box box{10.0, 10.0, spatial ? 3.0 : 0.0};
  const int dim = spatial ? 3 : 2;
  const double min_distance = 2.0;
  Draw draw;
  draw.start.resize(dim);
  draw.goal.resize(dim);
  for (int attempt = 0;; ++attempt) {
    const double limits[3] = {box.x_max, box.y_max, box.z_max};
    double distance_squared = 0.0;
    for (int k = 0; k < dim; ++k) {
      draw.start[k] = roundTo(random.uniform(0.0, limits[k]), 0.001);
      draw.goal[k] = roundTo(random.uniform(0.0, limits[k]), 0.001);
      distance_squared += (draw.goal[k] - draw.start[k]) * (draw.goal[k] - draw.start[k]);
    }
    // Rejection keeps the poses apart; with these boxes it accepts ~85% of draws.
    if (distance_squared >= min_distance * min_distance || attempt > 1000) break;
  }
  draw.start_yaw = roundTo(random.uniform(-180.0, 180.0), 0.01);
  draw.goal_yaw = roundTo(random.uniform(-180.0, 180.0), 0.01);
  draw.start_pitch = spatial ? roundTo(random.uniform(-20.0, 20.0), 0.01) : 0.0;
  draw.goal_pitch = spatial ? roundTo(random.uniform(-20.0, 20.0), 0.01) : 0.0;
  draw.degree = random.integer(5, 10);
  return draw;
}

// An angle in degrees wrapped into [-180, 180).
double wrapDegrees(double angle) {
  return angle - 360.0 * std::floor((angle + 180.0) / 360.0);
}

// The planar families that make the claims bite (scenario_generator.hpp). The start is uniform in
// the 10 m box with a uniform yaw; the goal is placed in the start's frame (forward f, left l).
Draw drawShaped(const std::string& family, PortableRandom& random) {
  constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180.0;
  Draw draw;
  draw.start = {roundTo(random.uniform(0.0, 10.0), 0.001),
                roundTo(random.uniform(0.0, 10.0), 0.001)};
  draw.start_yaw = roundTo(random.uniform(-180.0, 180.0), 0.01);
  double forward = 0, left = 0, turn = 0;  // goal offset (m) and heading change (°)
  if (family == "sharp-turn-2d") {
    const double distance = random.uniform(2.0, 6.0);
    const double bearing = random.uniform(-60.0, 60.0) * kRadiansPerDegree;
    forward = distance * std::cos(bearing);
    left = distance * std::sin(bearing);
    turn = (random.unit() < 0.5 ? -1.0 : 1.0) * random.uniform(90.0, 150.0);
  } else if (family == "u-turn-2d") {
    forward = random.uniform(-1.0, 1.0);
    left = (random.unit() < 0.5 ? -1.0 : 1.0) * random.uniform(1.0, 4.0);
    turn = 180.0 + random.uniform(-10.0, 10.0);
  } else if (family == "nearly-straight-2d") {
    forward = random.uniform(3.0, 10.0);
    left = random.uniform(-0.2, 0.2);
    turn = random.uniform(-5.0, 5.0);
  } else {  // high-speed-2d, low-speed-2d: goal at 2–10 m in any direction, any heading
    const double distance = random.uniform(2.0, 10.0);
    const double bearing = random.uniform(-180.0, 180.0) * kRadiansPerDegree;
    forward = distance * std::cos(bearing);
    left = distance * std::sin(bearing);
    turn = random.uniform(-180.0, 180.0);
  }
  const double yaw = draw.start_yaw * kRadiansPerDegree;
  draw.goal = {roundTo(draw.start[0] + forward * std::cos(yaw) - left * std::sin(yaw), 0.001),
               roundTo(draw.start[1] + forward * std::sin(yaw) + left * std::cos(yaw), 0.001)};
  draw.goal_yaw = roundTo(wrapDegrees(draw.start_yaw + turn), 0.01);
  if (family == "high-speed-2d" || family == "low-speed-2d") {
    const double chord = std::hypot(draw.goal[0] - draw.start[0], draw.goal[1] - draw.start[1]);
    const bool high = family == "high-speed-2d";
    draw.start_speed = roundTo(chord * random.uniform(high ? 2.0 : 0.2, high ? 4.0 : 0.5), 0.001);
    draw.goal_speed = roundTo(chord * random.uniform(high ? 2.0 : 0.2, high ? 4.0 : 0.5), 0.001);
  }
  draw.degree = random.integer(5, 10);
  return draw;
}

}  // namespace

const std::vector<std::string>& scenarioFamilies() {
  static const std::vector<std::string> families = {
      "random-2d",          "random-3d",     "sharp-turn-2d", "u-turn-2d",
      "nearly-straight-2d", "high-speed-2d", "low-speed-2d"};
  return families;
}

Expected<GeneratedScenario> generateScenario(const std::string& family, std::uint64_t seed,
                                             int index) {
  const bool spatial = family == "random-3d";
  const auto& families = scenarioFamilies();
  if (std::find(families.begin(), families.end(), family) == families.end()) {
    return Error{fmt::format("family '{}': unknown, the families are: {}", family,
                             fmt::join(scenarioFamilies(), ", "))};
  }
  if (index < 0) return Error{"index " + std::to_string(index) + ": must be >= 0"};
  // One generator per scenario, seeded from (seed, index) through SplitMix64-style mixing, so a
  // scenario is the same whatever `count` was asked for.
  std::uint64_t mixed = seed + 0x9e3779b97f4a7c15ULL * (static_cast<std::uint64_t>(index) + 1);
  mixed = (mixed ^ (mixed >> 30)) * 0xbf58476d1ce4e5b9ULL;
  mixed = (mixed ^ (mixed >> 27)) * 0x94d049bb133111ebULL;
  mixed ^= mixed >> 31;
  PortableRandom random(mixed);

  const bool random_family = family == "random-2d" || spatial;
  const Draw draw = random_family ? drawRandom(random, spatial) : drawShaped(family, random);

  char suffix[32];
  std::snprintf(suffix, sizeof(suffix), "%04d", index);
  GeneratedScenario scenario;
  scenario.name = family + "-s" + std::to_string(seed) + "-" + suffix;
  std::string weights = "[";
  for (std::size_t i = 0; i < kGeneratedWeights.size(); ++i) {
    weights += (i == 0 ? "" : ", ") + numberList(kGeneratedWeights[i]);
  }
  weights += "]";
  std::string& text = scenario.json_text;
  text = "{\n";
  text += "  \"name\": \"" + scenario.name + "\",\n";
  text += "  \"description\": \"generated by smoothbench generate --family " + family + " --seed " +
          std::to_string(seed) + " (scenario " + std::to_string(index) + ")\",\n";
  text += "  \"degree\": " + std::to_string(draw.degree) + ",\n";
  text += "  \"start\": " +
          poseJson(draw.start, draw.start_yaw, draw.start_pitch, spatial, draw.start_speed) + ",\n";
  text += "  \"goal\": " +
          poseJson(draw.goal, draw.goal_yaw, draw.goal_pitch, spatial, draw.goal_speed) + ",\n";
  text += "  \"weights\": " + weights + ",\n";
  text += "  \"turning_radius\": 1,\n";
  if (spatial) text += "  \"max_climb_deg\": 15,\n";
  text += "  \"tags\": [\"generated\", \"" + family + "\"]\n";
  text += "}\n";
  return scenario;
}

Expected<std::vector<std::filesystem::path>> writeScenarioFamily(
    const std::string& family, int count, std::uint64_t seed,
    const std::filesystem::path& out_dir) {
  if (count < 1) return Error{"count " + std::to_string(count) + ": must be >= 1"};
  std::vector<std::filesystem::path> files;
  for (int i = 0; i < count; ++i) {
    auto scenario = generateScenario(family, seed, i);
    if (!scenario) return Error{scenario.error()};
    const auto file = out_dir / (scenario->name + ".json");
    if (auto status = writeFileAtomically(file, scenario->json_text); !status) {
      return Error{status.error()};
    }
    files.push_back(file);
  }
  return files;
}

}  // namespace smoothbench

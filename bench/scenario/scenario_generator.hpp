// Seeded families of generated scenarios (`smoothbench generate`), so that anyone can regenerate a
// large corpus from (family, count, seed) instead of storing it.
//
// Families:
//  random-2d  start and goal positions uniform in the box [0, 10] m × [0, 10] m, at least 2 m
//             apart; yaw uniform in [−180°, 180°); degree uniform in 5..10; turning radius 1 m.
//  random-3d  as random-2d with z uniform in [0, 3] m and pitch uniform in [−20°, 20°] at both
//             ends; max climb 15°.
// Planar families that make the paper's claims bite (data/claims.json). The start is uniform in
// the 10 m box with a uniform yaw; the goal is placed in the start's frame (forward f along the
// start heading, left l), its yaw is the start's plus a turn; speeds default to the chord:
//  sharp-turn-2d       goal 2–6 m away at a bearing within ±60° of the heading, turn ±(90°–150°).
//  u-turn-2d           f in [−1, 1] m, |l| in [1, 4] m (either side), turn 180° ± 10°.
//  nearly-straight-2d  f in [3, 10] m, l in [−0.2, 0.2] m, turn within ±5°.
//  high-speed-2d       goal 2–10 m away in any direction, any turn; both end speeds 2–4 × chord.
//  low-speed-2d        as high-speed-2d with end speeds 0.2–0.5 × chord.
// Goals may lie outside the box. random-2d and random-3d draw exactly as before these were added
// (their files are unchanged).
// Each scenario carries the weight settings kGeneratedWeights (w1 from 1 down to 0), speeds
// default to the chord length. Numbers are rounded to 0.001 (positions, m) and 0.01 (angles, °)
// so the files stay readable.
//
// Determinism: a std::mt19937_64 seeded with `seed`, mapped to [0, 1) by taking its top 53 bits
// (u = (x >> 11)·2⁻⁵³) — not std::uniform_real_distribution, whose output differs between standard
// libraries. The same (family, count, seed) gives byte-identical files everywhere; scenario i
// does not depend on `count` (each scenario draws from its own generator seeded by (seed, i)).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "solvers/expected.hpp"

namespace smoothbench {

inline const std::vector<std::vector<double>> kGeneratedWeights = {
    {1.0, 0.0}, {0.5, 0.5}, {0.1, 0.9}, {0.0, 1.0}};

/// Names of the families above.
const std::vector<std::string>& scenarioFamilies();

struct GeneratedScenario {
  std::string name;       // "<family>-s<seed>-<index, 4 digits>", e.g. "random-2d-s42-0007"
  std::string json_text;  // the scenario file's content (data/README.md format)
};

/// Scenario `index` of `family` for `seed`; an unknown family is an error listing the families.
Expected<GeneratedScenario> generateScenario(const std::string& family, std::uint64_t seed,
                                             int index);

/// Writes `count` scenarios as <out_dir>/<name>.json (atomically, creating out_dir) and returns
/// the files written. Errors: unknown family (listing the families), count < 1, write failure.
Expected<std::vector<std::filesystem::path>> writeScenarioFamily(
    const std::string& family, int count, std::uint64_t seed, const std::filesystem::path& out_dir);

}  // namespace smoothbench

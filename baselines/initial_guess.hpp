// Where the optimizing baselines (exact-bending, exact-length) start.
//  - kLinear (the default): each movable point evenly spaced on the segment between its nearest
//    fixed neighbours (by index), so a comparison with the composite method does not start from
//    the composite answer. A movable point with a fixed neighbour on one side only copies it.
//  - kComposite: the composite-energy minimizer for the given weights (solvers/composite_energy).
// Through waypoints the start is over the chain's free points instead (startingVariables in
// baselines/bezier_variables.hpp: linear = points on their segments' chords, composite = the
// joint chain solve).
#pragma once

#include <string_view>

#include "solvers/composite_energy.hpp"
#include "solvers/expected.hpp"
#include "solvers/parameters.hpp"
#include "solvers/problem.hpp"

namespace smoothbench {

enum class InitialGuess { kLinear, kComposite };

/// The parameter "init": choices and their meaning, shared by both baselines.
inline constexpr std::string_view kInitLinear = "linear";
inline constexpr std::string_view kInitComposite = "composite";

/// Overwrites the movable rows of `bezier.points` with the chosen start. Fails with a message
/// (and leaves the points unchanged) when the template has no fixed point (kLinear) or the
/// composite system is singular (kComposite).
Status applyInitialGuess(BezierTemplate& bezier, InitialGuess policy,
                         const CompositeWeights& composite_weights);

/// The ParamSpec "init" both optimizing baselines declare; `composite_meaning` names the weights
/// used for init=composite, e.g. "w1=0,w2=1".
ParamSpec initParamSpec(std::string_view composite_meaning);

/// The problem's Bézier template with its movable rows set by the "init" choice (kInitLinear or
/// kInitComposite with `composite_weights`). Errors are the template's or the start's.
Expected<BezierTemplate> startingTemplate(const Problem& problem, std::string_view init,
                                          const CompositeWeights& composite_weights);

}  // namespace smoothbench

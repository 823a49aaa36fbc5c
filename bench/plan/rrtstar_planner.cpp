#include "bench/plan/rrtstar_planner.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/Planner.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <string>
#include <utility>

#include "solvers/parameters.hpp"

namespace smoothbench {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// Seeds of the two generators, derived from the plan's seed so they differ.
constexpr std::uint32_t kSamplerSeedOffset = 0x9E3779B9u;

Point toPoint(const ob::State* state, int dim) {
  const auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
  Point p(dim);
  for (int c = 0; c < dim; ++c) p[c] = values[c];
  return p;
}

// Uniform sampling in the box from a locally seeded generator (OMPL's default sampler draws its
// seed from a process-wide sequence, so a plan would depend on what ran before it).
class SeededBoxSampler : public ob::StateSampler {
 public:
  SeededBoxSampler(const ob::StateSpace* space, std::uint32_t seed) : ob::StateSampler(space) {
    rng_.setLocalSeed(seed);
  }

  void sampleUniform(ob::State* state) override {
    const auto& bounds = space_->as<ob::RealVectorStateSpace>()->getBounds();
    auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t c = 0; c < bounds.low.size(); ++c) {
      values[c] = rng_.uniformReal(bounds.low[c], bounds.high[c]);
    }
  }

  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto& bounds = space_->as<ob::RealVectorStateSpace>()->getBounds();
    auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const auto* centre = near->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t c = 0; c < bounds.low.size(); ++c) {
      values[c] = rng_.uniformReal(std::max(bounds.low[c], centre[c] - distance),
                                   std::min(bounds.high[c], centre[c] + distance));
    }
  }

  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    const auto& bounds = space_->as<ob::RealVectorStateSpace>()->getBounds();
    auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const auto* centre = mean->as<ob::RealVectorStateSpace::StateType>()->values;
    for (std::size_t c = 0; c < bounds.low.size(); ++c) {
      values[c] = std::clamp(rng_.gaussian(centre[c], std_dev), bounds.low[c], bounds.high[c]);
    }
  }
};

// RRTstar whose goal-bias generator is seeded locally.
class SeededRrtStar : public og::RRTstar {
 public:
  SeededRrtStar(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::RRTstar(si) {
    rng_.setLocalSeed(seed);
  }
};

// The obstacles as inflated spheres (circles in 2D).
struct InflatedObstacles {
  std::vector<Obstacle> obstacles;
  double margin = 0.0;
  int dim = 2;

  bool pointClear(const Point& p) const {
    return std::all_of(obstacles.begin(), obstacles.end(), [&](const Obstacle& o) {
      return (p - o.center).norm() > o.radius + margin;
    });
  }

  // Smallest s ∈ [0, 1] where a + s (b − a) is on or inside an inflated obstacle, or > 1 when the
  // segment is clear (distance to each centre along the segment is a quadratic in s).
  double firstContact(const Point& a, const Point& b) const {
    const Point d = b - a;
    const double dd = d.squaredNorm();
    double first = 2.0;
    for (const Obstacle& o : obstacles) {
      const double r = o.radius + margin;
      const Point f = a - o.center;
      const double c = f.squaredNorm() - r * r;
      if (c <= 0.0) return 0.0;  // starts inside
      if (dd == 0.0) continue;
      const double half_b = f.dot(d);
      const double disc = half_b * half_b - dd * c;
      if (disc < 0.0) continue;  // the line misses the sphere
      const double entry = (-half_b - std::sqrt(disc)) / dd;
      if (entry >= 0.0 && entry <= 1.0) first = std::min(first, entry);
    }
    return first;
  }
};

class ClearOfObstacles : public ob::StateValidityChecker {
 public:
  ClearOfObstacles(const ob::SpaceInformationPtr& si, const InflatedObstacles& obstacles)
      : ob::StateValidityChecker(si), obstacles_(obstacles) {}
  bool isValid(const ob::State* state) const override {
    return si_->satisfiesBounds(state) && obstacles_.pointClear(toPoint(state, obstacles_.dim));
  }

 private:
  const InflatedObstacles& obstacles_;
};

class SegmentClearOfObstacles : public ob::MotionValidator {
 public:
  SegmentClearOfObstacles(const ob::SpaceInformationPtr& si, const InflatedObstacles& obstacles)
      : ob::MotionValidator(si), obstacles_(obstacles) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    return si_->isValid(s2) &&
           obstacles_.firstContact(toPoint(s1, obstacles_.dim), toPoint(s2, obstacles_.dim)) > 1.0;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const double contact =
        obstacles_.firstContact(toPoint(s1, obstacles_.dim), toPoint(s2, obstacles_.dim));
    if (contact > 1.0 && si_->isValid(s2)) return true;
    // Just before the contact (the contact point itself is not valid).
    last_valid.second = std::clamp(std::min(contact, 1.0) - 1e-9, 0.0, 1.0);
    if (last_valid.first != nullptr) {
      si_->getStateSpace()->interpolate(s1, s2, last_valid.second, last_valid.first);
    }
    return false;
  }

 private:
  const InflatedObstacles& obstacles_;
};

void quietOmpl() {
  // RRTstar reports progress at info level; keep warnings and errors.
  static const bool once = [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    return true;
  }();
  (void)once;
}

}  // namespace

Expected<PlannedPolyline> planRrtStar(const Problem& problem) {
  if (!problem.plan) return Error{problem.name + ": plan: the scenario asks for no plan"};
  const PlanRequest& plan = *problem.plan;
  const int dim = problem.dim;
  try {
    quietOmpl();
    InflatedObstacles obstacles{problem.obstacles, plan.margin, dim};
    auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(dim));
    ob::RealVectorBounds bounds(static_cast<unsigned>(dim));
    for (int c = 0; c < dim; ++c) {
      bounds.setLow(static_cast<unsigned>(c), plan.bounds_min[c]);
      bounds.setHigh(static_cast<unsigned>(c), plan.bounds_max[c]);
    }
    space->setBounds(bounds);
    const std::uint32_t sampler_seed = plan.seed ^ kSamplerSeedOffset;
    space->setStateSamplerAllocator([sampler_seed](const ob::StateSpace* s) {
      return std::make_shared<SeededBoxSampler>(s, sampler_seed);
    });
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<ClearOfObstacles>(si, obstacles));
    si->setMotionValidator(std::make_shared<SegmentClearOfObstacles>(si, obstacles));
    si->setup();

    ob::ScopedState<> start(space), goal(space);
    for (int c = 0; c < dim; ++c) {
      start[static_cast<unsigned>(c)] = problem.start.position[c];
      goal[static_cast<unsigned>(c)] = problem.goal.position[c];
    }
    auto definition = std::make_shared<ob::ProblemDefinition>(si);
    definition->setStartAndGoalStates(start, goal);
    definition->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));

    auto planner = std::make_shared<SeededRrtStar>(si, plan.seed);
    planner->setRange(plan.range);
    // OMPL's default nearest-neighbour structure (GNAT): exact, so the answers, and with them the
    // tree, do not depend on its randomly chosen pivots (distance ties have probability zero).
    planner->setProblemDefinition(definition);
    planner->setup();

    int evaluations = 0;
    const ob::PlannerTerminationCondition budget(
        [&evaluations, &plan] { return evaluations++ >= plan.iterations; });
    const ob::PlannerStatus status = planner->solve(budget);
    if (status != ob::PlannerStatus::EXACT_SOLUTION || !definition->hasExactSolution()) {
      std::string closest;
      if (definition->hasApproximateSolution()) {
        closest = "; closest approach to the goal " +
                  formatNumber(definition->getSolutionDifference()) + " m";
      }
      return Error{problem.name + ": plan: RRT* found no collision-free path to the goal within " +
                   std::to_string(plan.iterations) + " iterations (OMPL: " + status.asString() +
                   closest + "); raise plan.iterations or plan.range, or widen plan.bounds"};
    }
    const auto& path = *definition->getSolutionPath()->as<og::PathGeometric>();
    PlannedPolyline result;
    result.iterations = plan.iterations;
    for (std::size_t i = 0; i < path.getStateCount(); ++i) {
      result.vertices.push_back(toPoint(path.getState(i), dim));
    }
    // The ends exactly as given (OMPL copies them, but the harness relies on equality).
    result.vertices.front() = problem.start.position;
    result.vertices.back() = problem.goal.position;
    for (std::size_t i = 1; i < result.vertices.size(); ++i) {
      result.length += (result.vertices[i] - result.vertices[i - 1]).norm();
    }
    return result;
  } catch (const std::exception& e) {
    return Error{problem.name + ": plan: OMPL failed: " + e.what()};
  }
}

}  // namespace smoothbench

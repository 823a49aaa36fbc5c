// ph-quintic: the Pythagorean-hodograph quintic baselines (closed-form Hermite, and "iterative"
// PH with free end speeds / angles found by NLopt for least bending energy).
//
// The curve is always a single Bézier segment of degree 5, whatever the scenario's `degree`.
// Only the poses are used: explicit `control_points` and `end_curvature_zero` are ignored (a PH
// quintic Hermite interpolant has no other freedom to honour them).
//
// mode=hermite: d0 = v_s u_s, d1 = v_f u_f (scenario speeds, default the chord length; headings
//   from yaw/pitch). 2D: the four Farouki–Neff interpolants; 3D: φ0 = 0, φ2 = phi2_deg and
//   φ1 scanned over phi1_samples equally spaced angles. The candidate of least ∫κ² ds wins.
// mode=optimized: the speeds (2D), the speeds and the free angles φ1, φ2 (3D) minimize ∫κ² ds with
//   a derivative-free NLopt algorithm. Speeds are bounded to [0.2, 5]× chord; the start point is
//   the hermite answer (scenario speeds clamped to the bounds), so optimized is never worse than
//   it.
// Objective in both modes: ∫κ² ds on a fixed composite Gauss–Legendre rule with the exact PH speed
// (phBendingEnergy); the harness measures the result with its own adaptive quadrature.
// Summary: objective (that ∫κ² ds of the chosen curve); evaluations (NLopt's objective
// evaluations, mode=optimized; empty for hermite); iterations empty: NLopt counts evaluations
// only. max_time_s is NLopt's maxtime, which NLopt measures in wall-clock time (gettimeofday).
// On a status other than ok the path holds the best iterate (summary.path_kind = kLastIterate).
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <nlopt.hpp>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "baselines/leg_chain.hpp"
#include "baselines/nlopt_glue.hpp"
#include "baselines/ph_hermite.hpp"
#include "baselines/time_limit.hpp"
#include "solvers/solver.hpp"

namespace smoothbench {
namespace {

constexpr double kSpeedFactorMin = 0.2;  // speed bounds in units of the chord length
constexpr double kSpeedFactorMax = 5.0;

// 10-point Gauss–Legendre on 4 pieces (40 nodes); looked up once (the lookup takes a lock).
const QuadratureRule& objectiveRule() {
  static const QuadratureRule& rule = gaussLegendreRule(10, 4);
  return rule;
}

// The data every candidate is built from: poses, unit headings, chord.
struct HermiteData {
  int dim = 2;
  Point p0, p5, u0, u1;
  double chord = 0.0;
};

struct Candidate {
  PhQuintic curve;
  double energy = std::numeric_limits<double>::infinity();
  int index = -1;
  double phi1 = 0.0, phi2 = 0.0;  // 3D only, radians
};

// Least-energy planar interpolant at speeds v0, v1.
Candidate bestPlanar(const HermiteData& data, double v0, double v1) {
  const auto curves = planarPhHermite(data.p0.head<2>(), v0 * data.u0.head<2>(), data.p5.head<2>(),
                                      v1 * data.u1.head<2>());
  Candidate best;
  for (int i = 0; i < 4; ++i) {
    const double energy = phBendingEnergy(curves[i], objectiveRule());
    // NaN compares false, so a NaN candidate is never chosen over a finite one.
    if (best.index < 0 || energy < best.energy) {
      best.curve = curves[i];
      best.energy = energy;
      best.index = i;
    }
  }
  return best;
}

Candidate spatial(const HermiteData& data, double v0, double v1, double phi1, double phi2) {
  Candidate c;
  c.curve = spatialPhHermite(data.p0.head<3>(), v0 * data.u0.head<3>(), data.p5.head<3>(),
                             v1 * data.u1.head<3>(), 0.0, phi1, phi2);
  c.energy = phBendingEnergy(c.curve, objectiveRule());
  c.phi1 = phi1;
  c.phi2 = phi2;
  c.index = 0;
  return c;
}

// Least-energy spatial interpolant over the φ1 scan at fixed φ2.
Candidate bestSpatialScan(const HermiteData& data, double v0, double v1, double phi2,
                          int phi1_samples) {
  Candidate best;
  for (int j = 0; j < phi1_samples; ++j) {
    Candidate c = spatial(data, v0, v1, 2.0 * std::numbers::pi * j / phi1_samples, phi2);
    if (best.index < 0 || c.energy < best.energy) {
      best = c;
      best.index = j;
    }
  }
  return best;
}

nlopt::algorithm algorithmByName(const std::string& name) {
  if (name == "sbplx") return nlopt::LN_SBPLX;
  if (name == "neldermead") return nlopt::LN_NELDERMEAD;
  if (name == "cobyla") return nlopt::LN_COBYLA;
  return nlopt::LN_BOBYQA;
}

// State shared with the NLopt callback: the data, the best point seen, and why it stopped.
struct OptimizationContext {
  const HermiteData* data = nullptr;
  nlopt::opt* optimizer = nullptr;
  long evaluations = 0;
  bool saw_non_finite = false;
  Candidate best;
  std::vector<double> best_x;
};

// x = (v0/chord, v1/chord[, φ1, φ2]).
Candidate candidateAt(const HermiteData& data, const double* x) {
  const double v0 = x[0] * data.chord, v1 = x[1] * data.chord;
  return data.dim == 2 ? bestPlanar(data, v0, v1) : spatial(data, v0, v1, x[2], x[3]);
}

double objective(unsigned n, const double* x, double* /*gradient: derivative-free*/, void* opaque) {
  auto& context = *static_cast<OptimizationContext*>(opaque);
  ++context.evaluations;
  Candidate c = candidateAt(*context.data, x);
  if (!std::isfinite(c.energy)) {
    context.saw_non_finite = true;
    context.optimizer->force_stop();
    return std::numeric_limits<double>::max();
  }
  if (context.best.index < 0 || c.energy < context.best.energy) {
    context.best = c;
    context.best_x.assign(x, x + n);
  }
  return c.energy;
}

Result resultWithCurve(const Candidate& chosen, const HermiteData& data, SolveStatus status,
                       std::string message) {
  Result result;
  result.status = status;
  result.message = std::move(message);
  ControlPoints points = chosen.curve.points;
  // The closed form meets the end points up to rounding; make them exact.
  points.row(0) = data.p0.transpose();
  points.row(5) = data.p5.transpose();
  result.path.dim = data.dim;
  result.path.segments.push_back(BezierSegment{BezierCurve(std::move(points))});
  return result;
}

class PhQuinticSolver final : public Solver {
 public:
  std::string_view name() const override { return "ph-quintic"; }
  std::string_view description() const override {
    return "Pythagorean-hodograph quintic Hermite interpolant (Farouki-Neff 2D, "
           "Farouki-al-Kandari-Sakkalis 3D), degree 5, least bending energy";
  }
  const std::vector<ParamSpec>& parameters() const override {
    static const std::vector<ParamSpec> specs{
        ParamSpec::choice("mode", {"optimized", "hermite"}, "optimized",
                          "optimized: free end speeds (and 3D angles) by NLopt; hermite: scenario "
                          "speeds, closed form"),
        ParamSpec::choice("algorithm", {"bobyqa", "sbplx", "neldermead", "cobyla"}, "bobyqa",
                          "derivative-free NLopt algorithm (mode=optimized)"),
        ParamSpec::real("rel_tolerance", 1e-8, ParamRange::openClosed(0.0, 1e-1),
                        "relative tolerance on objective and variables (NLopt ftol_rel, xtol_rel)"),
        ParamSpec::integer("max_evaluations", 2000, 1, 10000000,
                           "objective evaluations allowed (NLopt maxeval)"),
        maxTimeParam("of the NLopt run (its maxtime)"),
        ParamSpec::integer("phi1_samples", 8, 1, 360,
                           "3D: number of equally spaced angles phi1 scanned (hermite, and the "
                           "optimizer's start)"),
        ParamSpec::real("phi2_deg", 0.0, ParamRange::closed(-360.0, 360.0),
                        "3D: free angle phi2 in degrees for hermite (phi0 = 0) and the start"),
    };
    return specs;
  }
  SolverCapabilities capabilities() const override {
    SolverCapabilities can;
    can.minimizes =
        "the bending energy ∫κ² ds over the Pythagorean-hodograph quintics that meet both poses "
        "(mode=optimized: free end speeds and 3D angles, NLopt; hermite: closed form, scenario "
        "speeds)";
    can.method = SolverCapabilities::Method::kIterative;  // the default mode, optimized
    can.thread_safe = true;
    can.planar = true;
    can.spatial = true;
    can.waypoints = true;  // leg by leg, G1 at the waypoints (leg_chain.hpp)
    return can;
  }

 protected:
  Result solveImpl(const Problem& problem, const ParamValues& params) const override {
    if (!problem.waypoints.empty()) {
      return solveLegByLeg(problem, [&](const Problem& leg) { return solveImpl(leg, params); });
    }
    HermiteData data;
    data.dim = problem.dim;
    data.p0 = problem.start.position;
    data.p5 = problem.goal.position;
    data.u0 = headingVector(problem.start.yaw_deg, problem.start.pitch_deg, problem.dim);
    data.u1 = headingVector(problem.goal.yaw_deg, problem.goal.pitch_deg, problem.dim);
    data.chord = (data.p5 - data.p0).norm();
    // The speeds are finite and > 0 (validateProblem); the PH construction also needs a chord.
    const double v0 = startSpeed(problem), v1 = goalSpeed(problem);
    if (!(data.chord > 0.0) || !std::isfinite(data.chord)) {
      return Result::failure(SolveStatus::kInvalidInput,
                             "start and goal positions: chord length = " +
                                 formatNumber(data.chord) + ": must be finite and > 0");
    }

    const bool hermite = params.choice("mode") == "hermite";
    const int phi1_samples = static_cast<int>(params.integer("phi1_samples"));
    const double phi2 = params.real("phi2_deg") * std::numbers::pi / 180.0;

    // Start / hermite answer at the scenario speeds (clamped to the optimizer's bounds).
    auto clampSpeed = [&](double v) {
      return std::clamp(v, kSpeedFactorMin * data.chord, kSpeedFactorMax * data.chord);
    };
    const double s0 = hermite ? v0 : clampSpeed(v0), s1 = hermite ? v1 : clampSpeed(v1);
    const Candidate start = data.dim == 2 ? bestPlanar(data, s0, s1)
                                          : bestSpatialScan(data, s0, s1, phi2, phi1_samples);
    if (hermite) return finish(start, data, "hermite", SolveStatus::kOk, "ok", std::nullopt, "");
    return optimize(start, data, s0, s1, params);
  }

 private:
  Result optimize(const Candidate& start, const HermiteData& data, double s0, double s1,
                  const ParamValues& params) const {
    const unsigned n = data.dim == 2 ? 2u : 4u;
    std::vector<double> x{s0 / data.chord, s1 / data.chord};
    std::vector<double> lower(2, kSpeedFactorMin), upper(2, kSpeedFactorMax);
    std::vector<double> step{0.25, 0.25};
    if (n == 4) {
      x.insert(x.end(), {start.phi1, start.phi2});
      for (double phi : {start.phi1, start.phi2}) {
        lower.push_back(phi - std::numbers::pi);
        upper.push_back(phi + std::numbers::pi);
        step.push_back(std::numbers::pi / 8.0);
      }
    }

    OptimizationContext context;
    context.data = &data;
    context.best = start;
    context.best_x = x;
    double final_value = 0.0;
    const NloptStop stop = runNlopt([&] {
      nlopt::opt optimizer(algorithmByName(params.choice("algorithm")), n);
      context.optimizer = &optimizer;
      optimizer.set_lower_bounds(lower);
      optimizer.set_upper_bounds(upper);
      optimizer.set_initial_step(step);
      optimizer.set_min_objective(&objective, &context);
      optimizer.set_ftol_rel(params.real("rel_tolerance"));
      optimizer.set_xtol_rel(params.real("rel_tolerance"));
      optimizer.set_maxeval(static_cast<int>(params.integer("max_evaluations")));
      optimizer.set_maxtime(params.real("max_time_s"));
      return optimizer.optimize(x, final_value);
    });
    context.optimizer = nullptr;  // it lived in the run
    const nlopt::result code = stop.code;
    const std::string& library_message = stop.library_message;

    SolveStatus status = SolveStatus::kOk;
    std::string message = "ok";
    const std::string best_note = "; the path is the best iterate found";
    if (context.saw_non_finite) {
      status = SolveStatus::kNumericalFailure;
      message = "bending energy was not finite at an iterate (NaN/Inf); stopped" + best_note;
    } else {
      status = solveStatusOf(code);
      switch (code) {
        case nlopt::SUCCESS:
        case nlopt::STOPVAL_REACHED:
        case nlopt::FTOL_REACHED:
        case nlopt::XTOL_REACHED:
          break;
        case nlopt::MAXEVAL_REACHED:
          message = "max_evaluations = " + std::to_string(params.integer("max_evaluations")) +
                    " reached before rel_tolerance was met" + best_note;
          break;
        case nlopt::MAXTIME_REACHED:
          message = "max_time_s = " + formatNumber(params.real("max_time_s")) +
                    " reached before rel_tolerance was met" + best_note;
          break;
        case nlopt::ROUNDOFF_LIMITED:
          message = "NLopt stopped: roundoff errors limited progress (" + library_message + ")" +
                    best_note;
          break;
        default:
          message = "NLopt failed with " + nloptResultName(code) + " (" + library_message + ")";
          break;
      }
    }
    // 3D: report the φ1-scan index the optimizer started from (the basin it searched).
    if (data.dim == 3) context.best.index = start.index;
    return finish(context.best, data, "optimized", status, message, context.evaluations,
                  nloptResultName(code));
  }

  static Result finish(const Candidate& chosen, const HermiteData& data, const std::string& mode,
                       SolveStatus status, const std::string& message,
                       std::optional<long> evaluations, const std::string& nlopt_result) {
    if (status == SolveStatus::kOk && !std::isfinite(chosen.energy)) {
      return Result::failure(SolveStatus::kNumericalFailure,
                             "bending energy of every PH candidate is not finite");
    }
    Result result = resultWithCurve(chosen, data, status, message);
    result.summary.evaluations = evaluations;
    result.summary.objective = chosen.energy;
    result.summary.path_kind =
        status == SolveStatus::kOk ? PathKind::kAnswer : PathKind::kLastIterate;
    // mode=optimized chooses the end speeds itself: the scenario's are not its constraints.
    result.summary.free_end_speed = mode == "optimized";
    result.diagnostics.set("mode", mode);
    result.diagnostics.set("candidate", std::int64_t{chosen.index});
    if (!nlopt_result.empty()) result.diagnostics.set("nlopt_result", nlopt_result);
    result.diagnostics.set("closed_form_length", chosen.curve.arc_length);
    if (data.dim == 3) {
      result.diagnostics.set("phi1_deg", chosen.phi1 * 180.0 / std::numbers::pi);
      result.diagnostics.set("phi2_deg", chosen.phi2 * 180.0 / std::numbers::pi);
    }
    return result;
  }
};

}  // namespace

std::unique_ptr<Solver> makePhQuinticSolver() {
  return std::make_unique<PhQuinticSolver>();
}

}  // namespace smoothbench

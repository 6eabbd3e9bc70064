#include "gg/planners/reach_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include "gg/common/config_checks.h"
#include "gg/planners/classifying_motion_validator.h"
#include "gg/planners/exploration_rrg.h"

namespace gg::planners {

namespace ob = ompl::base;

namespace {

// The goal of a reach plan: a disc in x/y around the target, within a height band of it (the
// same storey). Its samples are uniform in the disc at the target's height; the planner's
// extension toward them decides validity, so they need not be valid themselves.
class TargetDisc : public ob::GoalSampleableRegion {
 public:
  TargetDisc(const ob::SpaceInformationPtr& si, const Vec3& target, double radius, double max_dz,
             std::uint32_t seed)
      : ob::GoalSampleableRegion(si),
        target_(target),
        radius_(radius),
        max_dz_(max_dz),
        rng_(seed) {
    // OMPL's region is satisfied strictly below its threshold; a state inside the disc has 0.
    setThreshold(1e-9);
  }

  double distanceGoal(const ob::State* st) const override {
    const double* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
    const double xy = std::hypot(v[0] - target_.x(), v[1] - target_.y());
    const double dz = std::max(0.0, std::abs(v[2] - target_.z()) - max_dz_);
    return std::max(0.0, xy - radius_) + dz;
  }

  void sampleGoal(ob::State* st) const override {
    const double r = radius_ * std::sqrt(rng_.uniform01());
    const double a = rng_.uniformReal(-M_PI, M_PI);
    double* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
    v[0] = target_.x() + r * std::cos(a);
    v[1] = target_.y() + r * std::sin(a);
    v[2] = target_.z();
    si_->enforceBounds(st);
  }

  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned>::max(); }

 private:
  Vec3 target_;
  double radius_;
  double max_dz_;
  mutable ompl::RNG rng_;
};

// OMPL's uniform sampler with a generator seeded by the plan, not by OMPL's global seed
// sequence: the planner draws its goal-mode samples from it.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

}  // namespace

void ReachPlannerConfig::validate() const {
  ConfigChecker c("reach");
  c.require(max_attempts >= 1, "max_attempts (" + std::to_string(max_attempts) + ") must be >= 1");
  c.positive("margin_m", margin_m);
  c.positive("max_extension_m", max_extension_m);
  c.inRange("goal_bias", goal_bias, 0.0, 1.0);
  c.positive("time_limit_s", time_limit_s);
  c.throwIfAny();
}

ReachPlanner::ReachPlanner(std::shared_ptr<const map::StateClassifier> classifier,
                           const Aabb& bounds, const ReachPlannerConfig& config, std::uint32_t seed)
    : classifier_(std::move(classifier)), bounds_(bounds), config_(config), seed_(seed) {
  config_.validate();
}

ReachPlan ReachPlanner::plan(const Vec3& from, const Vec3& target, double radius, double max_dz) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  ReachPlan out;
  // One space per plan: the box around both ends. The height range is the one the robot can
  // reach between them (a step at either end); the classifier finds each sample's ground.
  const double step = classifier_->robot().max_step;
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds b(3);
  for (int a = 0; a < 2; ++a) {
    b.setLow(a, std::max(bounds_.min[a], std::min(from[a], target[a]) - config_.margin_m));
    b.setHigh(a, std::min(bounds_.max[a], std::max(from[a], target[a]) + config_.margin_m));
  }
  b.setLow(2, std::max(bounds_.min.z(), std::min(from.z(), target.z()) - step));
  b.setHigh(2, std::min(bounds_.max.z(), std::max(from.z(), target.z()) + step));
  for (int a = 0; a < 3; ++a) {
    if (!(b.low[a] < b.high[a])) {
      out.solve_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
      out.status = ReachPlan::Status::kInvalidStart;
      return out;
    }
  }
  space->setBounds(b);
  // Every call gets its own streams, derived from the seed and the call's number.
  const std::uint32_t stream = seed_ * 2654435761U + 97U * ++calls_;
  space->setStateSamplerAllocator([stream](const ob::StateSpace* sp) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(sp, stream ^ 0x9e3779b9U);
  });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  installClassifier(si, classifier_);
  si->setup();
  auto goal = std::make_shared<TargetDisc>(si, target, radius, max_dz, stream ^ 0x5bd1e995U);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(space);
  start = std::vector<double>{from.x(), from.y(), from.z()};
  pdef->addStartState(start);
  pdef->setGoal(goal);

  ExplorationRRG planner(si);
  planner.setMode(ExplorationRRG::Mode::kGoal);
  planner.setMaxExtension(config_.max_extension_m);
  planner.setGoalBias(config_.goal_bias);
  planner.setSeed(stream);
  planner.setProblemDefinition(pdef);
  planner.setup();
  // One evaluation per growth iteration: a count the plan is reproducible by, and the wall
  // clock as a safety limit only.
  int attempts = 0;
  bool timed_out = false;
  const ob::PlannerTerminationCondition timed =
      ob::timedPlannerTerminationCondition(config_.time_limit_s);
  const ob::PlannerTerminationCondition ptc([&] {
    if (attempts >= config_.max_attempts) return true;
    timed_out = timed.eval();
    if (!timed_out) ++attempts;
    return timed_out;
  });
  const ob::PlannerStatus status = planner.solve(ptc);
  out.attempts = attempts;
  out.hit_time_limit = timed_out;
  if (status == ob::PlannerStatus::INVALID_START) {
    out.status = ReachPlan::Status::kInvalidStart;
  } else if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    std::vector<Vec3> raw;
    for (const ob::State* st :
         pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates()) {
      const double* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
      raw.emplace_back(v[0], v[1], v[2]);
    }
    // Greedy shortening: from each kept waypoint, the farthest later one a free motion reaches
    // (the planner's neighbour is always one). The positions become the motions' last valid
    // samples, so each stands at its own ground as the robot will.
    out.path.push_back(classifier_->classify(raw.front()).position);
    std::size_t i = 0;
    while (i + 1 < raw.size()) {
      std::size_t next = i + 1;
      Vec3 reached = Vec3::Zero();
      for (std::size_t j = raw.size() - 1; j > i; --j) {
        const map::MotionResult m = classifier_->classifyMotion(out.path.back(), raw[j]);
        if (m.state == map::StateClass::kFree) {
          next = j;
          reached = m.last_valid;
          break;
        }
        if (j == i + 1) next = 0;
      }
      if (next == 0) {
        // The validated edge fails from the re-grounded waypoint: no path to hand on.
        out.path.clear();
        break;
      }
      out.path.push_back(reached);
      i = next;
    }
    // The planner's nodes keep the heights it sampled; the storey is checked on the ground the
    // way's end stands on.
    if (!out.path.empty() && std::abs(out.path.back().z() - target.z()) > max_dz) {
      out.path.clear();
    }
    out.status = out.path.empty() ? ReachPlan::Status::kNotFound : ReachPlan::Status::kReached;
  }
  out.solve_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  return out;
}

}  // namespace gg::planners

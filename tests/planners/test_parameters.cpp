// ExplorationRRG's declared parameters behave as OMPL's ParamSet promises: what getParams()
// reports, setParams() takes back unchanged, and every value inside a declared range hint is
// accepted and read back. Also the explicit mode, the goal vertex of goal mode, and that a
// planner made to check parameters does not start OMPL's random number generation.
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include "gg/planners/exploration_rrg.h"
#include "gg/planners/local_stage.h"

namespace gg::planners {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

std::shared_ptr<og::SimpleSetup> openSquare() {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 10.0);
  auto ss = std::make_shared<og::SimpleSetup>(space);
  ss->setStateValidityChecker([](const ob::State*) { return true; });
  ss->setPlanner(allocExplorationRRG(ss->getSpaceInformation()));
  ob::ScopedState<> start(space), goal(space);
  start = std::vector<double>{1.0, 1.0};
  goal = std::vector<double>{9.0, 9.0};
  ss->setStartAndGoalStates(start, goal, 0.5);
  return ss;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, sep);) parts.push_back(part);
  return parts;
}

// Values inside a range hint: "low:step:high" gives low, low + step and high; "a,b,c" each
// listed value.
std::vector<std::string> valuesInRange(const std::string& hint) {
  if (hint.find(',') != std::string::npos) return split(hint, ',');
  const std::vector<std::string> p = split(hint, ':');
  EXPECT_EQ(p.size(), 3u) << hint;
  if (p.size() != 3) return {};
  const double low = std::stod(p[0]), step = std::stod(p[1]), high = std::stod(p[2]);
  std::vector<std::string> out;
  for (const double v : {low, low + step, high}) {
    std::ostringstream s;
    s << v;
    out.push_back(s.str());
  }
  return out;
}

class ParametersTest : public ::testing::Test {
 protected:
  void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

TEST_F(ParametersTest, GetParamsSetParamsRoundTripsEveryParameter) {
  auto ss = openSquare();
  ob::PlannerPtr planner = ss->getPlanner();
  // Fresh, and configured (setup() resolves the automatic values, which must not leak into the
  // parameters).
  for (const bool configured : {false, true}) {
    if (configured) ss->setup();
    std::map<std::string, std::string> before, after;
    planner->params().getParams(before);
    EXPECT_EQ(before.size(), planner->params().size());
    ASSERT_NO_THROW(EXPECT_TRUE(planner->params().setParams(before, /*ignoreUnknown=*/false)));
    planner->params().getParams(after);
    EXPECT_EQ(before, after);
  }
}

TEST_F(ParametersTest, EveryValueInsideTheRangeHintIsAcceptedAndReadBack) {
  auto ss = openSquare();
  ob::PlannerPtr planner = ss->getPlanner();
  const auto& declared = planner->params().getParams();
  ASSERT_FALSE(declared.empty());
  for (const auto& [name, param] : declared) {
    const std::string hint = param->getRangeSuggestion();
    EXPECT_FALSE(hint.empty()) << name << " declares no range hint";
    for (const std::string& value : valuesInRange(hint)) {
      bool accepted = false;
      ASSERT_NO_THROW(accepted = planner->params().setParam(name, value)) << name << " = " << value;
      EXPECT_TRUE(accepted) << name << " = " << value;
      const std::string read = param->getValue();
      if (name == "mode") {
        EXPECT_EQ(read, value);
      } else {
        EXPECT_DOUBLE_EQ(std::stod(read), std::stod(value)) << name;
      }
    }
  }
}

TEST_F(ParametersTest, AutomaticValuesReadAsZero) {
  auto ss = openSquare();
  ob::PlannerPtr planner = ss->getPlanner();
  for (const char* name : {"min_extension", "max_extension", "connection_radius",
                           "min_vertex_spacing", "sample_radius"}) {
    EXPECT_DOUBLE_EQ(std::stod(planner->params()[name].getValue()), 0.0) << name;
  }
  EXPECT_EQ(planner->params()["mode"].getValue(), "goal");
}

TEST_F(ParametersTest, ModeIsExplicit) {
  auto ss = openSquare();
  auto* rrg = ss->getPlanner()->as<ExplorationRRG>();
  EXPECT_EQ(rrg->getMode(), ExplorationRRG::Mode::kGoal);
  EXPECT_TRUE(rrg->params().setParam("mode", "exploration"));
  EXPECT_EQ(rrg->getMode(), ExplorationRRG::Mode::kExploration);
  EXPECT_THROW(rrg->params().setParam("mode", "explore"), ompl::Exception);
  EXPECT_EQ(rrg->getMode(), ExplorationRRG::Mode::kExploration);
  // Exploration mode without a ranker: nothing can pick the viewpoint.
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  EXPECT_EQ(ss->solve(0.5), ob::PlannerStatus::ABORT);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  rrg->setMode(ExplorationRRG::Mode::kGoal);
  rrg->clear();
  EXPECT_EQ(ss->solve(2.0), ob::PlannerStatus::EXACT_SOLUTION);
}

TEST_F(ParametersTest, GoalModeExportsTheSolutionEndAsGoalVertex) {
  auto ss = openSquare();
  ASSERT_EQ(ss->solve(2.0), ob::PlannerStatus::EXACT_SOLUTION);
  ob::PlannerData data(ss->getSpaceInformation());
  ss->getPlanner()->getPlannerData(data);
  EXPECT_EQ(data.numStartVertices(), 1u);
  ASSERT_EQ(data.numGoalVertices(), 1u);
  const ob::State* end = ss->getSolutionPath().getStates().back();
  EXPECT_TRUE(ss->getSpaceInformation()->equalStates(data.getGoalVertex(0).getState(), end));
  // clear() forgets it with the graph.
  ss->getPlanner()->clear();
  ob::PlannerData empty(ss->getSpaceInformation());
  ss->getPlanner()->getPlannerData(empty);
  EXPECT_EQ(empty.numGoalVertices(), 0u);
}

// Counts OMPL's error messages (the late-seed complaint is one).
class ErrorCounter : public ompl::msg::OutputHandler {
 public:
  void log(const std::string& /*text*/, ompl::msg::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level == ompl::msg::LOG_ERROR) ++errors;
  }
  int errors = 0;
};

TEST_F(ParametersTest, ConstructingAPlannerLeavesOmplsSeedSettable) {
  // OMPL takes a seed only before its first generator exists, process-wide: the check runs in a
  // fresh process (the threadsafe death-test style re-executes this test alone).
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        // What loading a config with planner parameters does before `bench planner` seeds.
        validatePlannerParams({{"min_vertex_spacing", "0.8"}});
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(0.0, 1.0);
        ExplorationRRG planner(std::make_shared<ob::SpaceInformation>(space));
        ErrorCounter counter;
        ompl::msg::useOutputHandler(&counter);
        ompl::RNG::setSeed(5);
        ompl::msg::restorePreviousOutputHandler();
        std::exit(counter.errors == 0 && ompl::RNG::getSeed() == 5 ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace gg::planners

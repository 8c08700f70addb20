// The abstract example's claims (paper Table 1 and its discussion), as tests.
#include <gtest/gtest.h>

#include <map>

#include "da_bsp_planner/paper/abstract_example.h"
#include "test_helpers.h"

namespace da_bsp {
namespace {

const StateSpace kPlane = StateSpace::euclidean(2);

class AbstractExample : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { rows_ = new std::vector<TableRow>(runAbstractExample(AbstractExampleOptions())); }
  static void TearDownTestSuite() { delete rows_; }
  static const TableRow& row(Aliasing a, const std::string& primitive) {
    for (const TableRow& r : *rows_)
      if (r.aliasing == a && r.primitive == primitive) return r;
    throw std::runtime_error("no row");
  }
  static std::vector<TableRow>* rows_;
};
std::vector<TableRow>* AbstractExample::rows_ = nullptr;

TEST_F(AbstractExample, RightIsUnambiguousWhateverTheAliasing) {
  for (Aliasing a : allAliasings()) {
    const TableRow& r = row(a, "u2");
    EXPECT_LT(r.modes, 1.01) << toString(a);
    EXPECT_NEAR(r.eps_bsp, r.eps_da, 0.01) << toString(a);
  }
  EXPECT_FALSE(row(Aliasing::kNone, "u2").kl_applicable);
}

TEST_F(AbstractExample, UpUnderAliasingIsMultiModalAndDaEstimatesBetter) {
  for (Aliasing a : {Aliasing::kAll, Aliasing::kA1A2, Aliasing::kA1A3}) {
    const TableRow& r = row(a, "u1");
    EXPECT_GT(r.modes, 1.05) << toString(a);
    EXPECT_TRUE(r.kl_applicable) << toString(a);
    EXPECT_LT(r.eps_da, r.eps_bsp) << toString(a);
  }
  // More aliasing, more modes: all three > two neighbours > two far apart > none.
  EXPECT_GT(row(Aliasing::kAll, "u1").modes, row(Aliasing::kA1A2, "u1").modes);
  EXPECT_GT(row(Aliasing::kA1A2, "u1").modes, row(Aliasing::kA1A3, "u1").modes);
  EXPECT_GT(row(Aliasing::kA1A3, "u1").modes, row(Aliasing::kNone, "u1").modes);
}

TEST_F(AbstractExample, PlannerPicksTheDisambiguatingActionUnderAliasing) {
  for (Aliasing a : {Aliasing::kAll, Aliasing::kA1A2, Aliasing::kA1A3}) {
    EXPECT_TRUE(row(a, "u2").chosen) << toString(a);
    EXPECT_FALSE(row(a, "u1").chosen) << toString(a);
  }
}

TEST(AbstractExampleWeights, WithAllObjectsAliasedTheWeightsFollowThePrior) {
  // With identical objects, z says where the robot is relative to *some* object, not which: each
  // hypothesis i puts the robot at x_i = z + x_i - s; its weight is the prior density there.
  AbstractExampleOptions o;
  o.measurement_sigma = 1e-3;
  const AbstractWorld w = makeAbstractWorld(Aliasing::kAll, o);
  const Gmm propagated = propagate(w.prior, *w.motion, w.primitives[0]);
  const Gaussian prior = propagated.components[0].gaussian();
  for (double x_true : {-0.2, 0.0, 0.15, 0.3}) {
    const Eigen::Vector2d truth(x_true, 2.1);
    const auto z = w.model->bind(w.model->predict(truth, 1));
    const UpdateResult r = update(propagated, *z, *w.events, kPlane, UpdateOptions());
    ASSERT_EQ(r.posterior.size(), 3u);
    std::map<int, double> expected;
    double sum = 0.0;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector2d hypothesis = truth + w.objects[i] - w.objects[1];
      expected[i] = std::exp(logDensity(prior, hypothesis, kPlane));
      sum += expected[i];
    }
    for (const Component& c : r.posterior.components)
      EXPECT_NEAR(c.weight, expected[c.scene] / sum, 1e-3) << "x_true " << x_true << " scene " << c.scene;
    EXPECT_EQ(heaviest(r.posterior).scene, 1);  // the object nearest the prior mean
  }
}

TEST(AbstractExampleWeights, WithoutAliasingTheTrueSceneTakesAllTheWeight) {
  const AbstractWorld w = makeAbstractWorld(Aliasing::kNone, AbstractExampleOptions());
  const Gmm propagated = propagate(w.prior, *w.motion, w.primitives[0]);
  const auto z = w.model->bind(w.model->predict(Eigen::Vector2d(-0.7, 2.0), 0));
  const UpdateResult r = update(propagated, *z, *w.events, kPlane, UpdateOptions());
  ASSERT_EQ(r.posterior.size(), 1u);
  EXPECT_EQ(r.posterior.components[0].scene, 0);
}

TEST(AbstractExampleFigure, OnePanelPerConfigurationWithValidPosteriors) {
  const auto panels = abstractFigure(AbstractExampleOptions(), Eigen::Vector2d(0.3, 0.1));
  ASSERT_EQ(panels.size(), 4u);
  for (const FigurePanel& p : panels) {
    EXPECT_EQ(p.true_scene, 1);
    EXPECT_TRUE(isValidBelief(p.posterior, 2));
  }
  EXPECT_EQ(panels[1].posterior.size(), 3u);  // all aliased
}

}  // namespace
}  // namespace da_bsp

// The rule surface learned from labels (swerve fit --structure labels): each
// cell's lateral-acceleration demand is the firing-strength-weighted mean of
// its samples' demand labels, its rules steer for it through the prior's yaw
// loop (where braking does not suffice), an unlabelled cell its nearest labelled cell's (the cascade law only
// where a brake_ratio term has no label), and the fitted rulebase
// says those conclusions at the cells' centres.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "fuzzy/controller/label_surface.hpp"
#include "fuzzy/engine/names.hpp"
#include "fuzzy/learn/fit.hpp"
#include "generator/util/error.hpp"
#include "tests/training_set_fixture.hpp"

using namespace swerve;
namespace fz = swerve::fuzzy;

namespace {

using test::feature_index;

// The index of the cell whose centre is `point` (label_inputs' order).
std::size_t cell_at(const fz::LabelCells& c, std::array<double, 6> point) {
  for (std::size_t i = 0; i < c.weight.size(); ++i) {
    bool same = true;
    for (std::size_t j = 0; j < 6; ++j) same = same && std::fabs(c.centres[i * 6 + j] - point[j]) < 1e-12;
    if (same) return i;
  }
  FAIL("no cell at that centre");
  return 0;
}

}  // namespace

TEST_CASE("label surface: a cell's demand is its labels' weighted mean, the prior where none reach", "[fuzzy][fit]") {
  const std::vector<fz::Axis> axes = fz::label_input_axes();
  REQUIRE(axes.size() == 6);
  // The friction estimate's two terms at snow's and wet's peak friction.
  REQUIRE(axes[4].lo == 0.3);
  REQUIRE(axes[4].hi == 0.82);
  // Braking suffices wholly up to brake_ratio 1; the blend lies above it.
  REQUIRE(axes[0].lo == 1.0);
  REQUIRE(axes[0].hi == 1.04);
  const fz::CascadeLaw prior;  // yaw_gain 2: the rules steer demand + 2 (demand - turn_ratio)
  REQUIRE(prior.yaw_gain == 2.0);
  // Two samples at one cell's centre (demands 0.05 and 0.15), and one midway
  // between two cells along clear_ratio (demand 0.4: weight 1/2 in each);
  // all three straight (heading 0, a centre).
  const std::vector<double> x = {2.0, 0.5,   0.0, 0.0, 1.0, 0.0,  //
                                 2.0, 0.5,   0.0, 0.0, 1.0, 0.0,  //
                                 2.0, 0.875, 1.5, 0.0, 1.0, 0.0};
  const std::vector<double> demand = {0.05, 0.15, 0.4}, brake = {0.0, 0.1, 0.0};
  const fz::LabelCells c = fz::label_cells(axes, x, demand, brake, {}, prior, 0.5);
  REQUIRE(c.weight.size() == 2 * 5 * 5 * 3 * 2 * 5);
  const std::size_t a = cell_at(c, {1.04, 0.5, 0.0, 0.0, 0.82, 0.0});
  CHECK(c.weight[a] == Approx(2.0));
  CHECK(c.values[a * 2] == Approx(0.3));  // demand 0.1, at turn_ratio 0: 0.1 + 2 (0.1 - 0)
  CHECK(c.values[a * 2 + 1] == Approx(0.05));
  // The same demand's rules at the other turn_ratio centres: the inner loop
  // steers against the yaw the car has, and clamps at the full range.
  const std::size_t a_turn = cell_at(c, {1.04, 0.5, 0.0, 0.0, 0.82, 0.75});
  CHECK(c.weight[a_turn] == Approx(2.0));
  CHECK(c.values[a_turn * 2] == Approx(-1.0));  // 0.1 + 2 (0.1 - 0.75) = -1.2
  CHECK(c.values[a_turn * 2 + 1] == Approx(0.05));
  CHECK(c.values[cell_at(c, {1.04, 0.5, 0.0, 0.0, 0.82, -0.75}) * 2] == Approx(1.0));
  // clear_ratio 0.875 lies halfway between the centres 0.5 and 1.25; stopping_error 1.5 is a centre.
  for (const double clear : {0.5, 1.25}) {
    const std::size_t b = cell_at(c, {1.04, clear, 1.5, 0.0, 0.82, 0.0});
    CHECK(c.weight[b] == Approx(0.5));
    CHECK(c.values[b * 2] == Approx(1.0));                                           // 0.4 + 2 (0.4 - 0) = 1.2: clamped
    CHECK(c.values[cell_at(c, {1.04, clear, 1.5, 0.0, 0.82, 0.75}) * 2] == Approx(-0.3));  // 0.4 + 2 (0.4 - 0.75)
  }
  CHECK(c.from_labels == 3 * 2 * 5);  // three demand cells, in both friction terms, five turn_ratio terms each
  // The other 72 demand cells of brake_ratio's upper term take their nearest
  // labelled cell's demand and brake: (clear_ratio 2, stopping_error -3) is
  // nearest (0.5, 0) by grid distance (2^2 + 2^2, against 2^2 + 3^2 and 1 + 3^2),
  // and the same cell with the car heading 0.1 rad away is one heading term from it.
  CHECK(c.from_nearest == 72 * 2 * 5);
  const std::size_t far = cell_at(c, {1.04, 2.0, -3.0, 0.0, 0.82, 0.0});
  CHECK(c.weight[far] == 0.0);
  CHECK(c.values[far * 2] == Approx(0.3));
  CHECK(c.values[far * 2 + 1] == Approx(0.05));
  const std::size_t turned = cell_at(c, {1.04, 0.5, 0.0, 0.1, 0.82, 0.0});
  CHECK(c.weight[turned] == 0.0);
  CHECK(c.values[turned * 2] == Approx(0.3));
  // The lower term (braking suffices) has no label: no neighbour crosses
  // that decision, and its cells say the cascade law at their centres.
  CHECK(c.from_prior == 75 * 2 * 5);
  const std::size_t p = cell_at(c, {1.0, -1.0, 3.0, 0.1, 0.82, 1.5});
  CHECK(c.weight[p] == 0.0);
  const auto law = fz::cascade_command(prior, 1.0, -1.0, 3.0, 1.5);
  CHECK(c.values[p * 2] == law[0]);
  CHECK(c.values[p * 2 + 1] == law[1]);
  // Below the minimum weight the labels do not count.
  const fz::LabelCells strict = fz::label_cells(axes, x, demand, brake, {}, prior, 1.0);
  CHECK(strict.from_labels == 2 * 5);
  CHECK(strict.from_nearest == 74 * 2 * 5);
  // A sample's weight scales its say: the third sample at weight 4 makes its two cells count.
  const std::vector<double> w = {1.0, 1.0, 4.0};
  const fz::LabelCells weighted = fz::label_cells(axes, x, demand, brake, w, prior, 1.0);
  CHECK(weighted.from_labels == 30);
  CHECK(weighted.weight[a] == Approx(2.0));
  // A different yaw gain is a different inner loop on the same demand.
  fz::CascadeLaw soft = prior;
  soft.yaw_gain = 1.0;
  const fz::LabelCells d = fz::label_cells(axes, x, demand, brake, {}, soft, 0.5);
  CHECK(d.values[cell_at(d, {1.04, 0.5, 0.0, 0.0, 0.82, 0.75}) * 2] == Approx(0.1 + (0.1 - 0.75)));
  // Inconsistent columns are refused.
  CHECK_THROWS_AS(fz::label_cells(axes, x, std::vector<double>{0.1}, brake, {}, prior, 0.5), InputError);
}

TEST_CASE("label surface: where braking suffices the rules steer the demand, without the yaw loop", "[fuzzy][fit]") {
  // Two samples where braking suffices (brake_ratio 0.5: wholly the lower
  // term) and two where it does not, at the same other inputs, demand 0.1.
  const std::vector<fz::Axis> axes = fz::label_input_axes();
  const std::vector<double> x = {0.5, 0.5, 0.0, 0.0, 1.0, 0.0,  //
                                 0.5, 0.5, 0.0, 0.0, 1.0, 0.0,  //
                                 2.0, 0.5, 0.0, 0.0, 1.0, 0.0,  //
                                 2.0, 0.5, 0.0, 0.0, 1.0, 0.0};
  const std::vector<double> demand = {0.1, 0.1, 0.1, 0.1}, brake = {1.0, 1.0, 0.0, 0.0};
  const fz::CascadeLaw prior;
  const fz::LabelCells c = fz::label_cells(axes, x, demand, brake, {}, prior, 0.5);
  for (const double turn : {-1.5, -0.75, 0.0, 0.75, 1.5}) {
    INFO("turn_ratio " << turn);
    const std::size_t brakes = cell_at(c, {1.0, 0.5, 0.0, 0.0, 0.82, turn}), swerves = cell_at(c, {1.04, 0.5, 0.0, 0.0, 0.82, turn});
    CHECK(c.values[brakes * 2] == Approx(0.1));
    CHECK(c.values[brakes * 2 + 1] == Approx(1.0));
    CHECK(c.values[swerves * 2] == Approx(std::clamp(0.1 + prior.yaw_gain * (0.1 - turn), -1.0, 1.0)));
  }
}

TEST_CASE("label surface: the heading separates cells the other inputs share", "[fuzzy][fit]") {
  // Past the obstacle and slow, two states differ only in the heading: their
  // labels must not average, and halfway between the heading centres a
  // sample counts half in each.
  const std::vector<fz::Axis> axes = fz::label_input_axes();
  const std::vector<double> x = {2.0, -1.0, 0.0, 0.1,  1.0, 0.0,  //
                                 2.0, -1.0, 0.0, -0.1, 1.0, 0.0,  //
                                 2.0, -1.0, 0.0, 0.05, 1.0, 0.0};
  const std::vector<double> demand = {-0.2, 0.2, 0.0}, brake = {0.0, 0.0, 0.0};
  const fz::LabelCells c = fz::label_cells(axes, x, demand, brake, {}, fz::CascadeLaw{}, 0.4);
  const std::size_t left = cell_at(c, {1.04, -1.0, 0.0, 0.1, 0.82, 0.0}), right = cell_at(c, {1.04, -1.0, 0.0, -0.1, 0.82, 0.0});
  const std::size_t straight = cell_at(c, {1.04, -1.0, 0.0, 0.0, 0.82, 0.0});
  CHECK(c.weight[left] == Approx(1.5));
  CHECK(c.weight[right] == Approx(1.0));
  CHECK(c.weight[straight] == Approx(0.5));
  CHECK(c.values[left * 2] == Approx(3.0 * (-0.2 / 1.5)));  // (1 x -0.2 + 0.5 x 0) / 1.5, steered at turn_ratio 0
  CHECK(c.values[right * 2] == Approx(0.6));
  CHECK(c.values[straight * 2] == Approx(0.0));
}

TEST_CASE("label surface: past the obstacle the brake is its friction term's, the demand both terms'", "[fuzzy][fit]") {
  // The same states on a high-friction road (1.0) and a low-friction one
  // (0.1), past the obstacle (clear_ratio -1) and before it (0.5): the
  // low-friction plans brake on, the high-friction ones do not, and they
  // steer for opposite demands.
  const std::vector<fz::Axis> axes = fz::label_input_axes();
  const std::vector<double> x = {2.0, -1.0, 0.0, 0.0, 1.0, 0.0,  //
                                 2.0, -1.0, 0.0, 0.0, 0.1, 0.0,  //
                                 2.0, 0.5,  0.0, 0.0, 1.0, 0.0,  //
                                 2.0, 0.5,  0.0, 0.0, 0.1, 0.0};
  const std::vector<double> demand = {0.2, -0.2, 0.2, -0.2}, brake = {0.0, 0.8, 0.0, 0.8};
  const fz::LabelCells c = fz::label_cells(axes, x, demand, brake, {}, fz::CascadeLaw{}, 0.5);
  const std::size_t past_high = cell_at(c, {1.04, -1.0, 0.0, 0.0, 0.82, 0.0});
  const std::size_t past_low = cell_at(c, {1.04, -1.0, 0.0, 0.0, 0.3, 0.0});
  CHECK(c.values[past_high * 2 + 1] == Approx(0.0));
  CHECK(c.values[past_low * 2 + 1] == Approx(0.8));
  for (const std::size_t k : {past_high, past_low}) {
    CHECK(c.weight[k] == Approx(2.0));             // both terms' labels
    CHECK(c.values[k * 2] == Approx(0.0).margin(1e-12));  // the mean demand, at turn_ratio 0
  }
  for (const double friction : {0.3, 0.82}) {
    const std::size_t before = cell_at(c, {1.04, 0.5, 0.0, 0.0, friction, 0.0});
    CHECK(c.values[before * 2 + 1] == Approx(0.4));
    CHECK(c.values[before * 2] == Approx(0.0).margin(1e-12));
  }
  // A friction term whose own labels weigh less than the minimum takes the pooled brake.
  const std::vector<double> w = {1.0, 0.2, 1.0, 1.0};
  const fz::LabelCells thin = fz::label_cells(axes, x, demand, brake, w, fz::CascadeLaw{}, 0.5);
  CHECK(thin.values[past_high * 2 + 1] == Approx(0.0));
  CHECK(thin.values[past_low * 2 + 1] == Approx(0.8 * 0.2 / 1.2));
}

TEST_CASE("label surface: the fitted rulebase answers each labelled cell's mean at its centre", "[fuzzy][fit]") {
  fz::TrainingSet set;
  test::add_cases(set, 1);
  const std::array<double, 3> demand = {0.05, -0.4 / 3.0, 0.7 / 3.0};  // at turn_ratio 0 the rules steer 3 x the demand
  const std::array<double, 3> clear = {-0.25, 0.5, 1.25};
  for (std::size_t k = 0; k < 3; ++k)
    for (int rep = 0; rep < 3; ++rep) {
      fz::Features f{};
      f[feature_index("brake_ratio")] = 2.0;
      f[feature_index("clear_ratio")] = clear[k];
      f[feature_index("friction")] = 1.0;
      test::add_sample(set, f, 0.0, 0.0, 0, 0.05 * static_cast<double>(3 * k + rep), demand[k]);
    }
  fz::FitOptions o;
  o.inputs = fz::grid_fit_inputs(fz::FitStructure::labels);
  o.tune_generations = 0;
  REQUIRE(o.structure == fz::FitStructure::labels);  // the default
  const fz::FitResult fit = fz::fit_controller(set, o);
  // A demand cell sets the rules of its five turn_ratio terms; the other
  // cells of brake_ratio's upper term take their nearest labelled cell's;
  // the lower term, without labels, the prior.
  CHECK(fit.report.rules_from_labels == 750);
  CHECK(fit.report.rules_from_nearest == 720);
  CHECK(fit.report.rules_from_prior == 750);
  CHECK(fit.engine.rule_count() == 1500);
  fz::Engine e = fit.engine;
  const double spacing = 2.0 / 16.0;  // the steer fraction's terms
  for (std::size_t k = 0; k < 3; ++k) {
    const std::vector<double> in = {2.0, clear[k], 0.0, 0.0, 1.0, 0.0};
    const auto out = e.process(in);
    CHECK(std::fabs(out[0] - 3.0 * demand[k]) <= 0.5 * spacing + 1e-9);
  }
}

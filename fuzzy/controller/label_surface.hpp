#pragma once
// The rule surface learned from the optimiser's labels (`swerve fit
// --structure labels`, the default): the cascade's physical inputs
// (brake_ratio, clear_ratio, stopping_error_m, turn_ratio), the heading and
// the friction estimate on a fixed grid, and every rule's conclusion taken
// from the labels in its cell, or in the nearest cell that has them.
//
// What is learned is the cascade's outer loop, the lateral-acceleration
// demand; the inner yaw loop stays the prior's (fuzzy/controller/cascade_law.hpp):
// steer = demand + yaw_gain (demand - turn_ratio), except in the cells where
// braking suffices, which steer the demand alone. There the car brakes at
// the friction limit and its front tyres have no side force to spare: a steer
// turns their braking force sideways, which yaws the car the other way, so
// the loop's answer to a little sensed yaw (sensor noise) feeds the yaw and
// the car ends its stop askew or with a corner off the road. Without the
// loop there, noisy sensing keeps 27 of the 29 brake-only successes of
// grids/learn.toml instead of 15, and costs nothing with exact sensing
// (docs/studies/2026-12-24-braking-yaw.md). Each sample's label is
// the demand its plan says (fuzzy/learn/demand_label.hpp: the lateral
// acceleration the plan's next push reaches) and its brake fraction. A cell
// of the first five inputs (brake_ratio, clear_ratio, stopping_error_m,
// heading_rad, friction: 300 cells) takes the firing-strength-weighted mean of the
// demands and of the brakes over the samples that fire it: each sample
// weighs in every cell by its own weight times the product of its
// memberships (the grid's triangles cross at 0.5, so a sample spreads over
// at most 2^5 cells, its weights summing to 1): Wang–Mendel with the
// winner-takes-all replaced by a weighted mean, the least-squares answer for
// a lone firing rule. The rules of that cell, one per turn_ratio term, then
// conclude the inner loop at their turn_ratio centre on that demand (the
// demand itself where braking suffices), and the mean brake; the engine
// quantises both to the nearest output term.
//
// Why the heading: without it a car that is past the obstacle and slow has
// nothing to turn its heading out by (its lateral speed, which
// stopping_error_m reads, is small), and the plans it learns from brake to a
// stop from such states, so without the heading such cars end not settled. With
// three heading terms over +-0.1 rad the fit drives far more of the scenarios
// the optimiser solves (docs/studies/2026-12-22-dagger-labels.md).
//
// Why the friction, and only for the brake past the obstacle: the plans
// brake on through the return on snow and ice, where a slower return is one
// that stays on the road, and not on dry and wet roads. Pooled, the cells past
// the obstacle (clear_ratio's lowest term) braked dry and wet returns to a
// stop short of the lane centre, and a friction estimate 20% high made the
// car brake less on snow and ice. So the cells past the obstacle take the brake
// of their own friction term (snow and ice below 0.3, dry and wet above 0.82:
// the surfaces' peak friction); everywhere else, and for the demand, both
// friction terms take the labels of both, so the friction splits no other
// cell's data. It drives 159 of the 162 scenarios that the optimiser solves on
// grids/train.toml (153 pooled), and under a friction estimate 20% high 89 of
// grids/learn.toml's 95 (69) (docs/studies/2026-12-24-friction-brake.md).
//
// Why not the steer itself: a cell's mean steer has no yaw feedback, and
// the plan's first commands are gentle where the plan relies on what
// follows (docs/studies/2026-12-17-dagger.md, 2026-12-18-demand.md).
//
// A cell whose labels weigh less than `min_weight` (in samples) has no data
// to speak of: its rules take the demand and brake of the nearest cell that
// has, among the cells of its brake_ratio term (braking suffices or not: no
// neighbour crosses that decision), by grid distance over clear_ratio,
// stopping_error_m, heading_rad and friction. Only where a brake_ratio term has no
// labelled cell at all do its rules take the cascade law's answer at their
// centres, the prior (which does not read the heading).
// The report counts rules of the three kinds. (The neighbour rather than the
// prior: as many training scenarios succeed, and far more rules come from
// labels: docs/studies/2026-12-18-next-push.md.)
#include <array>
#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "fuzzy/controller/cascade_law.hpp"
#include "fuzzy/learn/term_layout.hpp"

namespace swerve::fuzzy {

// The structure's inputs, in the rulebase's order: turn_ratio, the inner
// loop's, last.
inline constexpr std::array<std::string_view, 6> label_inputs{"brake_ratio", "clear_ratio", "stopping_error_m",
                                                              "heading_rad", "friction",  "turn_ratio"};

// The grid, in label_inputs' order: brake_ratio's two terms over
// [brake_ratio_full, brake_ratio_full + 0.04], then 5 terms each on
// clear_ratio [-1, 2] and stopping_error_m [-3, 3], 3 on heading_rad
// [-0.1, 0.1], 2 on friction [0.3, 0.82] and 5 on turn_ratio [-1.5, 1.5]:
// 1,500 cells.
std::vector<Axis> label_input_axes();

// Up to this brake_ratio the surface is wholly in its "braking suffices"
// term. Between the two terms the rulebase blends full braking with a swerve,
// and a car that brakes less than fully there needs more deceleration the
// next instant: from a blend it is soon swerving. brake_ratio leaves out drag
// and rolling resistance and keeps a 0.2 m margin, so full braking still
// succeeds a little above 1. Hence terms over [1, 1.04] rather than the
// cascade's [0.98, 1.02]: a case that full braking solves from just below 1
// is less often blended into a swerve that does not settle
// (docs/studies/2026-12-22-low-friction.md).
inline constexpr double brake_ratio_full = 1.0;

struct LabelCells {
  std::vector<double> centres;   // cells x inputs, row-major (cell_centres order)
  std::vector<double> values;    // cells x 2: steer and brake fractions
  std::vector<double> weight;    // per cell: the summed firing strength of the labels of its own demand cell
  std::size_t from_labels = 0;   // rules of a cell with labels enough
  std::size_t from_nearest = 0;  // rules that took the nearest labelled cell's
  std::size_t from_prior = 0;    // rules of a brake_ratio term without labels
};

// `x`: samples x 5 features in label_inputs' order; `demand` and `brake`:
// each sample's demand (over mu g) and brake fraction; `w`: each sample's
// weight (empty: all 1); `prior`: the law where no label reaches, and its
// yaw_gain the inner loop.
LabelCells label_cells(const std::vector<Axis>& axes, std::span<const double> x, std::span<const double> demand,
                       std::span<const double> brake, std::span<const double> w, const CascadeLaw& prior,
                       double min_weight);

}  // namespace swerve::fuzzy

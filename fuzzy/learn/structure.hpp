#pragma once
// The structures of `swerve fit --structure NAME`, one registered entry each
// (as fuzzylite's factories and pagmo's user-defined algorithms): its name and
// help, the description its engines carry, the inputs and fixed grid it fits
// on, and what its report says beyond the fit's common figures. The fit
// (fit.hpp) runs the steps they share: the training split, Wang–Mendel over
// the structure's cells or over the samples, the tuning, the error figures.
//
//   labels       the default: every cell's demand and brake from the
//                optimiser's labels (fuzzy/controller/label_surface.hpp);
//   wang-mendel  one rule per visited cell of the chosen inputs, on
//                partitions of the data: the data-driven baseline;
//   cascade      every cell says the hand-written cascade law
//                (fuzzy/controller/cascade_law.hpp): the hand-made baseline.
// No PD tracking law: fitted to the samples, with or without the heading, it
// drives worse in closed loop than the cascade
// (docs/studies/2026-12-22-controller-figures.md, "Closed-loop attempts").
#include <nlohmann/json.hpp>

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "fuzzy/learn/fit.hpp"

namespace swerve::fuzzy {

// The training split as a structure reads it, row-major: the chosen inputs,
// the outputs (fractions, or absolute), each sample's weight, and the labels
// structure's labels (demand over mu g, brake fraction).
struct FitSamples {
  std::vector<double> x, y, w, demand, push_brake;
};

// A fixed grid: its axes, and each cell's centre and conclusions, which
// Wang–Mendel turns into one rule a cell.
struct FixedGrid {
  std::vector<Axis> inputs, outputs;
  std::vector<double> cell_x, cell_y;
};

struct Structure {
  FitStructure id;
  std::string_view name;
  std::string_view help;         // for --structure's help
  std::string_view description;  // the fitted engine's
  // A fixed-grid structure's inputs, in the rulebase's order (its outputs are
  // fractions); empty: any --inputs, on partitions of the data.
  std::span<const std::string_view> inputs;
  // The grid and its cells; fills the structure's part of the report. Null:
  // Wang–Mendel on the samples.
  FixedGrid (*grid)(const TrainingSet&, const FitSamples&, const FitOptions&, FitReport&) = nullptr;
  // The report's lines beyond the common figures, and its JSON members.
  std::string (*report_text)(const FitReport&) = nullptr;
  void (*report_json)(const FitReport&, nlohmann::ordered_json&) = nullptr;

  // Fixed axes over `inputs` and fraction outputs, rather than partitions of the data.
  bool fixed_grid() const { return grid != nullptr; }
};

// Every structure, the default (labels) first.
std::span<const Structure> structures();
const Structure& structure(FitStructure s);

}  // namespace swerve::fuzzy

#pragma once
// Grid files: the case list and the one settings set of a sweep.
//
//   name = "band"                    optional, free text (stored in the dataset)
//   description = "..."              optional
//   [cases]                          one block, or [[cases]] repeated: the case list is
//                                    the blocks' cases in file order
//   speed_kmh = {start = 30, stop = 80, step = 10}   required
//   surface = ["dry", "wet"]         default "dry"
//   gap_m = [20, 30]                 exactly one of gap_m, gap_over_limit and gap_ttc_s
//   gap_over_limit = [1.1, 1.5]      gap = factor x the case's combined limit (docs/method.md §8)
//   gap_ttc_s = [0.7, 1.0]           gap = time to collision x the closing speed at t = 0
//   obstacle_speed_kmh = 0           defaults: a stopped car-sized obstacle, centred
//   obstacle_decel_mps2 = 0
//   obstacle_length_m = 4.5
//   obstacle_width_m = 1.8
//   obstacle_offset_m = 0
//   skip_below_limit = false         drop cases whose gap is below the combined limit
//   [solve] [objective] [optimiser] [vehicle] [tyres.*] [switches] [actuators]
//                                    see grid_settings.hpp
//
// Axes are lists, single values or ranges (axis.hpp). A block's cases are the
// cartesian product, ordered with the gap varying fastest, then the obstacle
// offset, width, length, deceleration, speed, then the ego speed, and the
// surface slowest. The case index is the position in the whole list.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "generator/manoeuvre/solve.hpp"
#include "generator/replay/sensing.hpp"

namespace swerve {

// A grid this large is a mistake (and would not fit a night).
inline constexpr std::size_t max_grid_cases = 1000000;

struct Grid {
  std::string file;  // as given, for messages
  std::string text;  // the file's exact text: stored in the dataset, compared by --resume
  std::string name, description;
  SolveSettings settings;
  // [sensing]: what a controller replayed on these scenarios senses (swerve
  // replay's options override it); the optimiser and generate ignore it.
  SensingSettings sensing;
  std::vector<CaseSpec> cases;
  // Empty, or one per case: the manoeuvre a mid-manoeuvre case was on, which
  // solve() judges beside its own result (DAgger's labels; not from a file);
  // one with no genes: none for that case.
  std::vector<Continuation> continuations;
  std::size_t blocks = 0;
  std::size_t skipped_below_limit = 0;
};

// Throws InputError "FILE:LINE: key 'x.y': problem" for any mistake.
Grid read_grid_file(const std::string& path);
Grid parse_grid(std::string_view text, const std::string& file);

}  // namespace swerve

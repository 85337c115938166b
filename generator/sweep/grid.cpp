#include "generator/sweep/grid.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "generator/io/toml_reader.hpp"
#include "generator/sweep/axis.hpp"
#include "generator/sweep/grid_settings.hpp"
#include "generator/util/error.hpp"

namespace swerve {

namespace {

enum class GapKind { metres, over_limit, ttc };

struct Block {
  std::vector<Surface> surfaces;
  std::vector<double> speeds_kmh, gaps;  // metres, factors of the combined limit, or seconds to collision
  GapKind gap_kind = GapKind::metres;
  std::vector<double> obstacle_speeds_kmh, decels_mps2, lengths_m, widths_m, offsets_m;
  bool skip_below_limit = false;
};

Block read_block(TomlSection& s) {
  Block b;
  if (!s.has("speed_kmh")) s.fail("speed_kmh", "missing (every block of cases needs the ego speeds)");
  b.speeds_kmh = read_number_axis(s, "speed_kmh", NumberCheck::between(1.0, 250.0), {});
  b.surfaces = read_surface_axis(s, "surface", {Surface::dry});
  int given = 0;
  for (const char* k : {"gap_m", "gap_over_limit", "gap_ttc_s"}) given += s.has(k) ? 1 : 0;
  if (given == 0) s.fail("gap_m", "missing (give gap_m, gap_over_limit or gap_ttc_s)");
  if (given > 1)
    s.fail(s.has("gap_ttc_s") ? "gap_ttc_s" : "gap_over_limit", "give one of gap_m, gap_over_limit and gap_ttc_s");
  if (s.has("gap_over_limit")) {
    b.gap_kind = GapKind::over_limit;
    b.gaps = read_number_axis(s, "gap_over_limit", NumberCheck{0.0, 100.0, true}, {});
  } else if (s.has("gap_ttc_s")) {
    b.gap_kind = GapKind::ttc;
    b.gaps = read_number_axis(s, "gap_ttc_s", NumberCheck{0.0, 60.0, true}, {});
  } else {
    b.gaps = read_number_axis(s, "gap_m", NumberCheck{0.0, 10000.0, true}, {});
  }
  for (const char* k : {"gap_m", "gap_over_limit", "gap_ttc_s"}) s.node(k);
  b.obstacle_speeds_kmh = read_number_axis(s, "obstacle_speed_kmh", NumberCheck::between(0.0, 250.0), {0.0});
  b.decels_mps2 = read_number_axis(s, "obstacle_decel_mps2", NumberCheck::between(0.0, 15.0), {0.0});
  const Obstacle def;
  b.lengths_m = read_number_axis(s, "obstacle_length_m", NumberCheck{0.0, 30.0, true}, {def.length_m});
  b.widths_m = read_number_axis(s, "obstacle_width_m", NumberCheck{0.0, 5.0, true}, {def.width_m});
  b.offsets_m = read_number_axis(s, "obstacle_offset_m", NumberCheck::between(-5.0, 5.0), {def.lateral_offset_m});
  s.read("skip_below_limit", b.skip_below_limit);
  s.finish();
  return b;
}

double product_size(const Block& b) {
  return static_cast<double>(b.surfaces.size()) * static_cast<double>(b.speeds_kmh.size()) *
         static_cast<double>(b.gaps.size()) * static_cast<double>(b.obstacle_speeds_kmh.size()) *
         static_cast<double>(b.decels_mps2.size()) * static_cast<double>(b.lengths_m.size()) *
         static_cast<double>(b.widths_m.size()) * static_cast<double>(b.offsets_m.size());
}

using CaseKey = std::array<double, 8>;
CaseKey key_of(const CaseSpec& c) {
  const Obstacle& o = c.obstacle;
  return {c.speed_mps, static_cast<double>(c.surface), o.gap_m, o.length_m, o.width_m, o.lateral_offset_m, o.speed_mps,
          o.decel_mps2};
}

std::string describe(const CaseSpec& c) {
  const Obstacle& o = c.obstacle;
  std::string s = fmt::format("{:g} km/h on {}, gap {:.4g} m", c.speed_mps * 3.6, to_string(c.surface), o.gap_m);
  if (o.speed_mps > 0) s += fmt::format(", obstacle at {:g} km/h", o.speed_mps * 3.6);
  if (o.decel_mps2 > 0) s += fmt::format(" braking at {:g} m/s^2", o.decel_mps2);
  return s;
}

struct Expansion {
  std::vector<CaseSpec>& cases;
  std::set<CaseKey>& seen;
  std::size_t& skipped;
};

void expand(const Block& b, const TomlSection& s, const SolveSettings& settings, Expansion out) {
  const char* gap_key = b.gap_kind == GapKind::over_limit ? "gap_over_limit"
                        : b.gap_kind == GapKind::ttc      ? "gap_ttc_s"
                                                          : "gap_m";
  const double margin = settings.objective.clearance_margin_m;
  for (Surface surface : b.surfaces)
    for (double v_kmh : b.speeds_kmh)
      for (double vo_kmh : b.obstacle_speeds_kmh)
        for (double decel : b.decels_mps2)
          for (double length : b.lengths_m)
            for (double width : b.widths_m)
              for (double offset : b.offsets_m) {
                CaseSpec base;
                base.speed_mps = v_kmh / 3.6;
                base.surface = surface;
                base.obstacle = Obstacle{1.0, length, width, offset, vo_kmh / 3.6, decel};
                // The limits do not depend on the gap: once for all of them.
                const double combined = case_limits(base, settings.vehicle, margin).combined_gap_m;
                for (double gap : b.gaps) {
                  CaseSpec c = base;
                  if (b.gap_kind == GapKind::over_limit) {
                    if (!(combined > 0.0 && std::isfinite(combined)))
                      s.fail(gap_key, fmt::format("{:g} km/h on {}: the combined limit is {:g} m (no gap is too "
                                                  "short: the obstacle is out of the path or braking avoids it "
                                                  "from any gap), so gap_over_limit means nothing; give gap_m "
                                                  "for this block",
                                                  v_kmh, to_string(surface), combined));
                    c.obstacle.gap_m = gap * combined;
                  } else if (b.gap_kind == GapKind::ttc) {
                    const double closing_mps = (v_kmh - vo_kmh) / 3.6;
                    if (!(closing_mps > 0.0))
                      s.fail(gap_key, fmt::format("{:g} km/h against an obstacle at {:g} km/h: no closing speed, so "
                                                  "gap_ttc_s means nothing; give gap_m for this block",
                                                  v_kmh, vo_kmh));
                    c.obstacle.gap_m = gap * closing_mps;
                  } else {
                    c.obstacle.gap_m = gap;
                  }
                  try {
                    validate(c);
                  } catch (const InputError& e) {
                    s.fail(vo_kmh > 0 ? "obstacle_speed_kmh" : gap_key,
                           fmt::format("case {}: {}; put such cases in a [[cases]] block of their own", describe(c),
                                       e.what()));
                  }
                  if (b.skip_below_limit && c.obstacle.gap_m < combined) {
                    ++out.skipped;
                    continue;
                  }
                  if (!out.seen.insert(key_of(c)).second)
                    s.fail(gap_key,
                           fmt::format("case {} is already in the grid (each case may appear once)", describe(c)));
                  out.cases.push_back(c);
                }
              }
}

}  // namespace

Grid parse_grid(std::string_view text, const std::string& file) {
  const toml::table doc = parse_toml_text(text, file);
  TomlSection root(doc, "", file);
  Grid g;
  g.file = file;
  g.text = std::string(text);
  root.read("name", g.name);
  root.read("description", g.description);
  read_settings_sections(root, g.settings);
  read_sensing_section(root, g.sensing);

  const toml::node* cases = root.node("cases");
  if (!cases) root.fail("cases", "missing (a grid needs a [cases] table or [[cases]] blocks)");
  std::vector<TomlSection> blocks;
  if (const toml::table* t = cases->as_table()) {
    blocks.emplace_back(*t, "cases", file);
  } else if (const toml::array* a = cases->as_array(); a && a->is_array_of_tables() && !a->empty()) {
    for (std::size_t i = 0; i < a->size(); ++i)
      blocks.emplace_back(*a->get(i)->as_table(), fmt::format("cases[{}]", i), file);
  } else {
    root.fail("cases", fmt::format("expected a [cases] table or [[cases]] blocks, got {}", type_name(*cases)));
  }
  root.finish();

  std::set<CaseKey> seen;
  double total = 0;
  for (TomlSection& s : blocks) {
    const Block b = read_block(s);
    total += product_size(b);
    if (total > static_cast<double>(max_grid_cases))
      s.fail("speed_kmh", fmt::format("the grid has {:.0f} cases{}, more than the limit of {}", total,
                                      blocks.size() > 1 ? " up to this block" : "", max_grid_cases));
    expand(b, s, g.settings, {g.cases, seen, g.skipped_below_limit});
  }
  g.blocks = blocks.size();
  if (g.cases.empty())
    blocks.back().fail("skip_below_limit",
                       fmt::format("no case left: all {} cases are below the combined limit", g.skipped_below_limit));
  return g;
}

Grid read_grid_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open the grid file", path));
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) throw InputError(fmt::format("{}: cannot read the grid file", path));
  if (text.view().starts_with("\x89HDF\r\n\x1a\n"))  // a dataset given in its place
    throw InputError(fmt::format("{}: is an HDF5 file, not a grid file (TOML)", path));
  return parse_grid(text.str(), path);
}

}  // namespace swerve

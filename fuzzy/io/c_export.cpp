#include "fuzzy/io/c_export.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>

#include "generator/util/error.hpp"

namespace swerve::fuzzy {

CReal parse_c_real(std::string_view name, std::string_view where) {
  if (name == "double") return CReal::float64;
  if (name == "float") return CReal::float32;
  throw InputError(fmt::format("{}: unknown C real type '{}' (expected double or float)", where, name));
}

std::string_view to_string(CReal r) { return r == CReal::float32 ? "float" : "double"; }

std::string c_identifier(std::string_view stem) {
  std::string id;
  for (char c : stem) id += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (id.empty() || std::isdigit(static_cast<unsigned char>(id.front()))) id.insert(id.begin(), '_');
  return id;
}

namespace {

constexpr std::size_t max_table_values = std::size_t{1} << 18;
// Postfix operator codes; a proposition is its input-term index, | negated_bit.
constexpr unsigned op_and = Engine::op_and, op_or = Engine::op_or, negated_bit = Engine::negated_bit;

// A literal of the chosen type that reads back as the same value (a float
// table holds the double rounded to float).
std::string literal(double v, CReal real) {
  if (std::isnan(v)) return "NAN";
  if (std::isinf(v)) return v > 0 ? "INFINITY" : "-INFINITY";
  if (real == CReal::float64) {
    std::string s = fmt::format("{}", v);  // shortest round-trip
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return s;
  }
  std::string s = fmt::format("{}", static_cast<float>(v));
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s + "f";
}

template <class T, class F>
std::string table(std::string_view type, std::string_view name, const std::vector<T>& values, F format) {
  std::string s = fmt::format("static const {} {}[{}] = {{", type, name, std::max<std::size_t>(values.size(), 1));
  if (values.empty()) s += "0";
  for (std::size_t i = 0; i < values.size(); ++i) {
    s += i % 6 == 0 ? "\n    " : " ";
    s += format(values[i]);
    if (i + 1 < values.size()) s += ',';
  }
  return s + "};\n";
}

// Each class's membership in C, over its parameters p[] (the height last),
// copied from term.hpp line for line.
const std::map<std::size_t, std::string_view>& membership_cases() {
  static const std::map<std::size_t, std::string_view> cases = {
      {0, R"(    case 0: /* Triangle a b c */
      if (lt(x, p[0]) || gt(x, p[2])) return h * 0;
      if (eq(x, p[1])) return h * 1;
      if (lt(x, p[1])) return p[0] == -INFINITY ? h * 1 : h * (x - p[0]) / (p[1] - p[0]);
      return p[2] == INFINITY ? h * 1 : h * (p[2] - x) / (p[2] - p[1]);
)"},
      {1, R"(    case 1: /* Trapezoid a b c d */
      if (lt(x, p[0]) || gt(x, p[3])) return h * 0;
      if (lt(x, p[1])) return p[0] == -INFINITY ? h * 1 : h * mn(1, (x - p[0]) / (p[1] - p[0]));
      if (le(x, p[2])) return h * 1;
      if (lt(x, p[3])) return p[3] == INFINITY ? h * 1 : h * (p[3] - x) / (p[3] - p[2]);
      return p[3] == INFINITY ? h * 1 : h * 0;
)"},
      {2, R"(    case 2: /* Gaussian mean sd */
      return h * EXP((-(x - p[0]) * (x - p[0])) / (2 * p[1] * p[1]));
)"},
      {4, R"(    case 4: /* Bell center width slope */
      return h * (1 / (1 + POW(FABS((x - p[0]) / p[1]), 2 * p[2])));
)"},
      {5, R"(    case 5: /* Binary start direction */
      if (p[1] > p[0] && ge(x, p[0])) return h * 1;
      if (p[1] < p[0] && le(x, p[0])) return h * 1;
      return h * 0;
)"},
      {6, R"(    case 6: /* Concave inflection end */
      if (le(p[0], p[1])) {
        if (lt(x, p[1])) return h * (p[1] - p[0]) / (2 * p[1] - p[0] - x);
      } else if (gt(x, p[1])) {
        return h * (p[0] - p[1]) / (p[0] - 2 * p[1] + x);
      }
      return h * 1;
)"},
      {7, R"(    case 7: /* Cosine center width */
      if (lt(x, p[0] - (real)0.5 * p[1]) || gt(x, p[0] + (real)0.5 * p[1])) return h * 0;
      return h * ((real)0.5 * (1 + COS(2 / p[1] * (4 * ATAN(1)) * (x - p[0]))));
)"},
      {8, R"(    case 8: { /* Discrete x0 y0 x1 y1 ... */
      const int pairs = (n - 1) / 2;
      int lower = 0, upper;
      if (le(x, p[0])) return h * p[1];
      if (ge(x, p[2 * (pairs - 1)])) return h * p[2 * (pairs - 1) + 1];
      while (lower < pairs && p[2 * lower] < x) ++lower;
      if (eq(x, p[2 * lower])) return h * p[2 * lower + 1];
      upper = lower;
      while (upper < pairs && !(x < p[2 * upper])) ++upper;
      --lower;
      return h * ((p[2 * upper + 1] - p[2 * lower + 1]) / (p[2 * upper] - p[2 * lower]) * (x - p[2 * lower]) +
                  p[2 * lower + 1]);
    }
)"},
      {9, R"(    case 9: { /* GaussianProduct meanA sdA meanB sdB */
      real a = 1, b = 1;
      if (lt(x, p[0])) a = EXP((-(x - p[0]) * (x - p[0])) / (2 * p[1] * p[1]));
      if (gt(x, p[2])) b = EXP((-(x - p[2]) * (x - p[2])) / (2 * p[3] * p[3]));
      return h * a * b;
    }
)"},
      {10, R"(    case 10: { /* PiShape bottomLeft topLeft topRight bottomRight */
      real s, z;
      if (le(x, p[0])) s = 0;
      else if (le(x, (real)0.5 * (p[0] + p[1]))) s = 2 * POW((x - p[0]) / (p[1] - p[0]), 2);
      else if (lt(x, p[1])) s = 1 - 2 * POW((x - p[1]) / (p[1] - p[0]), 2);
      else s = 1;
      if (le(x, p[2])) z = 1;
      else if (le(x, (real)0.5 * (p[2] + p[3]))) z = 1 - 2 * POW((x - p[2]) / (p[3] - p[2]), 2);
      else if (lt(x, p[3])) z = 2 * POW((x - p[3]) / (p[3] - p[2]), 2);
      else z = 0;
      return h * s * z;
    }
)"},
      {11, R"(    case 11: /* Ramp start end */
      if (eq(p[0], p[1])) return h * 0;
      if (lt(p[0], p[1])) {
        if (le(x, p[0])) return h * 0;
        if (ge(x, p[1])) return h * 1;
        return h * (x - p[0]) / (p[1] - p[0]);
      }
      if (ge(x, p[0])) return h * 0;
      if (le(x, p[1])) return h * 1;
      return h * (p[0] - x) / (p[0] - p[1]);
)"},
      {12, R"(    case 12: /* Rectangle start end */
      return (ge(x, p[0]) && le(x, p[1])) ? h * 1 : h * 0;
)"},
      {13, R"(    case 13: /* SShape start end */
      if (le(x, p[0])) return h * 0;
      if (le(x, (real)0.5 * (p[0] + p[1]))) return h * (2 * POW((x - p[0]) / (p[1] - p[0]), 2));
      if (lt(x, p[1])) return h * (1 - 2 * POW((x - p[1]) / (p[1] - p[0]), 2));
      return h * 1;
)"},
      {14, R"(    case 14: /* Sigmoid inflection slope */
      return h * 1 / (1 + EXP(-p[1] * (x - p[0])));
)"},
      {15, R"(    case 15: { /* SigmoidDifference left rising falling right */
      const real a = 1 / (1 + EXP(-p[1] * (x - p[0])));
      const real b = 1 / (1 + EXP(-p[2] * (x - p[3])));
      return h * FABS(a - b);
    }
)"},
      {16, R"(    case 16: { /* SigmoidProduct left rising falling right */
      const real a = 1 + EXP(-p[1] * (x - p[0]));
      const real b = 1 + EXP(-p[2] * (x - p[3]));
      return h * 1 / (a * b);
    }
)"},
      {17, R"(    case 17: /* Spike center width */
      return h * EXP(-FABS(10 / p[1] * (x - p[0])));
)"},
      {18, R"(    case 18: /* ZShape start end */
      if (le(x, p[0])) return h * 1;
      if (le(x, (real)0.5 * (p[0] + p[1]))) return h * (1 - 2 * POW((x - p[0]) / (p[1] - p[0]), 2));
      if (lt(x, p[1])) return h * (2 * POW((x - p[1]) / (p[1] - p[0]), 2));
      return h * 0;
)"},
  };
  return cases;
}

// The interpreter every export shares; '@' stands for "PREFIX_", @INPUTS and
// @OUTPUTS for the header's counts.
constexpr std::string_view runtime = R"(
static int eq(real a, real b) { return a == b || FABS(a - b) < (real)1e-6 || (a != a && b != b); }
static int lt(real a, real b) { return !eq(a, b) && a < b; }
static int le(real a, real b) { return eq(a, b) || a < b; }
static int gt(real a, real b) { return !eq(a, b) && a > b; }
static int ge(real a, real b) { return eq(a, b) || a > b; }
static real mn(real a, real b) { if (a != a) return b; if (b != b) return a; return a < b ? a : b; }
static real mx(real a, real b) { if (a != a) return b; if (b != b) return a; return a > b ? a : b; }
static int fires(real activation) { return activation >= (real)1e-6; }
static real bound(real x, real lo, real hi) { return x > hi ? hi : x < lo ? lo : x; }

static real tnorm(int k, real a, real b) {
  switch (k) {
    case 1: return mn(a, b);
    case 2: return a * b;
    case 3: return mx(0, a + b - 1);
    case 4: return eq(mx(a, b), 1) ? mn(a, b) : 0;
    case 5: return (a * b) / (2 - (a + b - a * b));
    case 6: return eq(a + b, 0) ? 0 : (a * b) / (a + b - a * b);
    case 7: return gt(a + b, 1) ? mn(a, b) : 0;
    default: return NAN;
  }
}

static real snorm(int k, real a, real b) {
  switch (k) {
    case 1: return mx(a, b);
    case 2: return a + b - (a * b);
    case 3: return mn(1, a + b);
    case 4: return eq(mn(a, b), 0) ? mx(a, b) : 1;
    case 5: return (a + b) / (1 + a * b);
    case 6: return eq(a * b, 1) ? 1 : (a + b - 2 * a * b) / (1 - a * b);
    case 7: return lt(a + b, 1) ? mx(a, b) : 1;
    case 8: return (a + b) / mx(1, a + b);
    case 9: return a + b;
    default: return NAN;
  }
}

static real membership(int kind, const real* p, int n, real x) {
  const real h = p[n - 1];
  (void)h, (void)le, (void)ge; /* not every class uses them */
  if (x != x) return x;
  switch (kind) {
@CASES    default: return NAN;
  }
}

struct entry { unsigned term; int implication; real degree; };

void @restart(@state* state) {
  int o;
  for (o = 0; o < @OUTPUTS; ++o) state->last[o] = state->previous[o] = NAN;
}

/* The index of the lowest set bit of a nonzero 32-bit word (de Bruijn). */
static unsigned lowest_bit(unsigned long x) {
  static const unsigned char position[32] = {0,  1,  28, 2,  29, 14, 24, 3, 30, 22, 20, 15, 25, 17, 4,  8,
                                             31, 27, 13, 23, 21, 19, 16, 7, 26, 12, 18, 6,  11, 5,  10, 9};
  return position[(((x & (0ul - x)) * 0x077CB531ul) & 0xFFFFFFFFul) >> 27];
}

static real value(const real* mu, unsigned op) {
  return (op & NEGATED) ? 1 - mu[op & ~NEGATED] : mu[op & ~NEGATED];
}

static real centroid(int o, const real* degree, const struct entry* entries, unsigned fired, real* y) {
  const struct output* v = &outputs[o];
  const real* x = grid_x + v->grid_begin;
  real xcentroid = 0, area = 0;
  int i;
  unsigned t, k;
  if (v->fold) {
    for (i = 0; i < v->resolution; ++i) y[i] = 0;
    /* Only over each term's support: elsewhere its membership is 0, every
       t-norm of 0 is 0, and max(y, 0) = y, so skipping it changes no bit. */
    for (t = v->term_begin; t < v->term_end; ++t) {
      const real d = degree[t];
      const real* mu = grid_mu + grid_mu_begin[t];
      const int first = support_begin[t], last = support_end[t];
      if (d < 0) continue;
      if (v->implication == 1) {
        for (i = first; i < last; ++i) y[i] = mx(y[i], mn(mu[i], d));
      } else if (v->implication == 2) {
        for (i = first; i < last; ++i) y[i] = mx(y[i], mu[i] * d);
      } else {
        for (i = first; i < last; ++i) y[i] = mx(y[i], tnorm(v->implication, mu[i], d));
      }
    }
  } else {
    for (i = 0; i < v->resolution; ++i) {
      real m = 0;
      for (k = 0; k < fired; ++k) {
        const struct entry* e = &entries[v->entry_begin + k];
        m = snorm(v->aggregation, m, tnorm(e->implication, grid_mu[grid_mu_begin[e->term] + i], e->degree));
      }
      y[i] = m;
    }
  }
  for (i = 0; i < v->resolution; ++i) {
    xcentroid += y[i] * x[i];
    area += y[i];
  }
  return xcentroid / area;
}

void @process(const @real in[@INPUTS], @real out[@OUTPUTS], @state* state) {
  real mu[INPUT_TERMS];
  real degree[OUTPUT_TERMS];
  struct entry entries[ENTRIES];
  unsigned fired[@OUTPUTS];
  real sum[@OUTPUTS], weights[@OUTPUTS];
  real y[RESOLUTION];
  real stack[STACK] = {0};
  /* A term whose membership is exactly 0 rules out the min-chain rules that
     read it unnegated (term_rules): their minimum is 0, so they cannot fire.
     The others are visited in rule order, so every sum is the engine's. */
  unsigned long ruled_out[RULE_WORDS], live;
  int i, o;
  unsigned t, r, k, w;
  for (w = 0; w < RULE_WORDS; ++w) ruled_out[w] = 0;
  for (i = 0; i < @INPUTS; ++i) {
    const real x = inputs[i].lock_range ? bound(in[i], inputs[i].minimum, inputs[i].maximum) : in[i];
    for (t = inputs[i].term_begin; t < inputs[i].term_end; ++t) {
      mu[t] = membership(input_terms[t].kind, input_parameters + input_terms[t].first, input_terms[t].count, x);
      if (mu[t] == 0)
        for (w = 0; w < RULE_WORDS; ++w) ruled_out[w] |= term_rules[t * RULE_WORDS + w];
    }
  }
  for (t = 0; t < OUTPUT_TERMS; ++t) degree[t] = -1;
  for (o = 0; o < @OUTPUTS; ++o) fired[o] = 0, sum[o] = 0, weights[o] = 0;

  for (w = 0; w < RULE_WORDS; ++w)
  for (live = ~ruled_out[w] & 0xFFFFFFFFul; live != 0; live &= live - 1) {
    const struct rule* rule;
    r = w * 32 + lowest_bit(live);
    if (r >= RULES) break;
    rule = &rules[r];
    const unsigned* op = ops + rule->op_begin;
    const unsigned* const end = ops + rule->op_end;
    real activation;
    if (rule->min_chain) {
      real m = value(mu, *op++);
      int dead = 0;
      for (; op != end; ++op) {
        if (*op == AND) continue;
        m = mn(m, value(mu, *op));
        if (m == m && !fires(rule->weight * m)) {
          dead = 1;
          break;
        }
      }
      if (dead) continue;
      activation = rule->weight * m;
    } else {
      unsigned top = 0;
      for (; op != end; ++op) {
        if (*op == AND) {
          --top;
          stack[top - 1] = tnorm(rule->conjunction, stack[top - 1], stack[top]);
        } else if (*op == OR) {
          --top;
          stack[top - 1] = snorm(rule->disjunction, stack[top - 1], stack[top]);
        } else {
          stack[top++] = value(mu, *op);
        }
      }
      activation = rule->weight * stack[0];
    }
    if (!fires(activation)) continue;
    for (k = rule->conclusion_begin; k < rule->conclusion_end; ++k) {
      const unsigned c = conclusion_output[k], term = conclusion_term[k];
      const struct output* v = &outputs[c];
      if (v->weighted_average) {
        sum[c] += activation * output_constant[term];
        weights[c] += activation;
      } else if (v->fold) {
        if (degree[term] < activation) degree[term] = activation;
      } else {
        entries[v->entry_begin + fired[c]].term = term;
        entries[v->entry_begin + fired[c]].implication = rule->implication;
        entries[v->entry_begin + fired[c]].degree = activation;
      }
      ++fired[c];
    }
  }

  for (o = 0; o < @OUTPUTS; ++o) {
    const struct output* v = &outputs[o];
    real result;
    if (isfinite(state->last[o])) state->previous[o] = state->last[o];
    if (fired[o] == 0) {
      result = v->lock_previous && !isnan(state->previous[o]) ? state->previous[o] : v->default_value;
    } else if (v->weighted_average) {
      result = sum[o] / weights[o];
    } else {
      result = centroid(o, degree, entries, fired[o], y);
    }
    if (v->lock_range) result = bound(result, v->minimum, v->maximum);
    state->last[o] = result;
    out[o] = result;
  }
}
)";

std::string replace_all(std::string s, std::string_view from, std::string_view to) {
  for (std::size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += to.size())
    s.replace(at, from.size(), to);
  return s;
}

std::string quoted_names(const auto& variables) {
  std::string s;
  for (const auto& v : variables) s += fmt::format("{}\"{}\"", s.empty() ? "" : ", ", v.name);
  return s;
}

}  // namespace

CSource to_c(const Engine& e, std::string_view prefix, CReal real) {
  if (c_identifier(prefix) != prefix) {
    throw InputError(fmt::format("C export: prefix '{}' is not a C identifier", prefix));
  }
  const auto lit = [real](double v) { return literal(v, real); };
  const auto uint = [](unsigned v) { return fmt::format("{}u", v); };

  // Input terms: kind, their parameters (height last) in one flat table.
  std::vector<std::string> input_terms;
  std::vector<double> input_parameters;
  std::vector<std::size_t> kinds;
  std::vector<unsigned> term_begin;
  for (const InputVariable& v : e.inputs()) {
    term_begin.push_back(static_cast<unsigned>(input_terms.size()));
    for (const Term& t : v.terms) {
      const std::size_t first = input_parameters.size();
      std::visit(
          [&](const auto& s) {
            for (double p : s.parameters()) input_parameters.push_back(p);
            if constexpr (!std::is_same_v<std::decay_t<decltype(s)>, Constant>) input_parameters.push_back(s.height);
          },
          t.shape);
      kinds.push_back(t.shape.index());
      input_terms.push_back(fmt::format("{{{}, {}u, {}}} /* {}.{} */", t.shape.index(), first,
                                        input_parameters.size() - first, v.name, t.name));
    }
  }
  term_begin.push_back(static_cast<unsigned>(input_terms.size()));

  // The engine's compiled rules, written out as they are.
  const std::vector<unsigned> ops(e.program().begin(), e.program().end());
  std::vector<unsigned> conclusion_output, conclusion_term;
  for (const Engine::CompiledConclusion& c : e.compiled_conclusions()) {
    conclusion_output.push_back(c.output);
    conclusion_term.push_back(c.term);
  }
  std::vector<std::string> rules;
  for (const Engine::CompiledRule& r : e.compiled_rules()) {
    rules.push_back(fmt::format("{{{}u, {}u, {}u, {}u, {}, {}, {}, {}, {}}}", r.op_begin, r.op_end, r.conclusion_begin,
                                r.conclusion_end, lit(r.weight), static_cast<int>(r.conjunction),
                                static_cast<int>(r.disjunction), static_cast<int>(r.implication), r.min_chain ? 1 : 0));
  }
  const std::size_t stack_depth = std::max<std::size_t>(e.stack_depth(), 1);

  // Outputs, their centroid grids and tabulated terms, and Constant values.
  std::vector<std::string> outputs;
  const unsigned output_terms = e.compiled_outputs().back().term_end;
  std::vector<double> grid_x, grid_mu, output_constant(output_terms, 0.0);
  std::vector<unsigned> grid_mu_begin(output_terms, 0);
  std::vector<int> support_begin(output_terms, 0), support_end(output_terms, 0);  // where each term's mu != 0
  std::size_t resolution = 1;
  for (std::size_t o = 0; o < e.outputs().size(); ++o) {
    const OutputVariable& v = e.outputs()[o];
    const Engine::CompiledOutput& c = e.compiled_outputs()[o];
    const bool weighted = v.defuzzifier == Defuzzifier::weighted_average;
    const bool fold = c.fold_terms;
    const std::size_t grid_begin = grid_x.size();
    if (!weighted) {
      const std::size_t res = static_cast<std::size_t>(v.resolution);
      if (res * (v.terms.size() + 1) > max_table_values) {
        throw InputError(
            fmt::format("C export: output '{}' would need {} table values (resolution {} x {} terms); "
                        "at most {}",
                        v.name, res * (v.terms.size() + 1), res, v.terms.size(), max_table_values));
      }
      resolution = std::max(resolution, res);
      for (int i = 0; i < v.resolution; ++i) grid_x.push_back(e.centroid_grid()[c.grid_begin + i]);
    }
    for (std::size_t t = 0; t < v.terms.size(); ++t) {
      const unsigned global = c.term_begin + static_cast<unsigned>(t);
      if (weighted) {
        output_constant[global] = std::get<Constant>(v.terms[t].shape).value;
        continue;
      }
      grid_mu_begin[global] = static_cast<unsigned>(grid_mu.size());
      int first = v.resolution, last = 0;
      for (int i = 0; i < v.resolution; ++i) {
        const double mu = membership(v.terms[t].shape, grid_x[grid_begin + i]);
        grid_mu.push_back(mu);
        if (mu != 0.0) first = std::min(first, i), last = i + 1;
      }
      support_begin[global] = first < last ? first : 0;
      support_end[global] = first < last ? last : 0;
    }
    outputs.push_back(fmt::format(
        "{{{}u, {}u, {}u, {}, {}, {}, {}, {}u, {}, {}, {}, {}, {}, {}}} /* {} */", c.term_begin, c.term_end,
        c.entry_begin, fold ? 1 : 0, fold ? static_cast<int>(c.implication) : 1, static_cast<int>(v.aggregation),
        weighted ? 1 : 0, grid_begin, weighted ? 0 : v.resolution, lit(v.minimum), lit(v.maximum), lit(v.default_value),
        v.lock_range ? 1 : 0, v.lock_previous ? 1 : 0, v.name));
  }

  // term_rules: the engine's per-term bitsets over the rules, in 32-bit words
  // (C99's unsigned long holds at least 32 bits).
  const std::size_t rule_words = std::max<std::size_t>((rules.size() + 31) / 32, 1);
  std::vector<unsigned long> term_rules(std::max<std::size_t>(input_terms.size(), 1) * rule_words, 0);
  for (std::size_t t = 0; t < input_terms.size(); ++t)
    for (std::size_t w = 0; w < rule_words && w / 2 < e.rule_words(); ++w)
      term_rules[t * rule_words + w] = (e.term_rules()[t * e.rule_words() + w / 2] >> (32 * (w % 2))) & 0xFFFFFFFFul;

  const std::string p(prefix);
  const std::string real_type(to_string(real));
  std::string upper = p;
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));

  CSource out;
  out.header = fmt::format(
      "/* {p}.h: the fuzzy engine '{name}' as C99, written by swerve export ({rules} rules).\n"
      " * Inputs, in order: {inputs}.\n"
      " * Outputs, in order: {outputs}.\n"
      " * No heap, no globals written: all state is in {p}_state. */\n"
      "#ifndef {up}_H\n#define {up}_H\n\n"
      "#ifdef __cplusplus\nextern \"C\" {{\n#endif\n\n"
      "#define {up}_INPUTS {ni}\n#define {up}_OUTPUTS {no}\n\n"
      "typedef {real} {p}_real;\n\n"
      "/* The lock-previous memory of one controller instance. */\n"
      "typedef struct {{\n  {p}_real last[{up}_OUTPUTS];\n  {p}_real previous[{up}_OUTPUTS];\n}} {p}_state;\n\n"
      "/* Call once before the first {p}_process, and whenever the controller starts afresh. */\n"
      "void {p}_restart({p}_state* state);\n\n"
      "/* One evaluation: in[] in the input order above, out[] in the output order. */\n"
      "void {p}_process(const {p}_real in[{up}_INPUTS], {p}_real out[{up}_OUTPUTS], {p}_state* state);\n\n"
      "extern const char* const {p}_input_names[{up}_INPUTS];\n"
      "extern const char* const {p}_output_names[{up}_OUTPUTS];\n\n"
      "#ifdef __cplusplus\n}}\n#endif\n\n#endif\n",
      fmt::arg("p", p), fmt::arg("up", upper), fmt::arg("name", e.name()), fmt::arg("rules", rules.size()),
      fmt::arg("inputs", quoted_names(e.inputs())), fmt::arg("outputs", quoted_names(e.outputs())),
      fmt::arg("ni", e.inputs().size()), fmt::arg("no", e.outputs().size()), fmt::arg("real", real_type));

  std::string& s = out.source;
  s = fmt::format(
      "/* {p}.c: written by swerve export from the engine '{name}'; see {p}.h. */\n"
      "#include <math.h>\n\n#include \"{p}.h\"\n\n"
      "typedef {p}_real real;\n",
      fmt::arg("p", p), fmt::arg("name", e.name()));
  if (real == CReal::float64) {
    s += "#define FABS fabs\n#define EXP exp\n#define POW pow\n#define COS cos\n#define ATAN atan\n";
  } else {
    s += "#define FABS fabsf\n#define EXP expf\n#define POW powf\n#define COS cosf\n#define ATAN atanf\n";
  }
  s += fmt::format(
      "\n#define INPUT_TERMS {}\n#define OUTPUT_TERMS {}\n#define RULES {}\n#define ENTRIES {}\n"
      "#define RESOLUTION {}\n#define STACK {}\n#define AND {}u\n#define OR {}u\n#define NEGATED {}u\n"
      "#define RULE_WORDS {}\n\n",
      std::max<std::size_t>(input_terms.size(), 1), std::max<unsigned>(output_terms, 1), rules.size(),
      std::max<std::size_t>(e.entry_capacity(), 1), resolution, stack_depth, op_and, op_or, negated_bit, rule_words);
  s += fmt::format("const char* const {}_input_names[{}] = {{{}}};\n", p, e.inputs().size(), quoted_names(e.inputs()));
  s += fmt::format("const char* const {}_output_names[{}] = {{{}}};\n\n", p, e.outputs().size(),
                   quoted_names(e.outputs()));
  s += "struct input { unsigned term_begin, term_end; real minimum, maximum; int lock_range; };\n";
  s += "struct input_term { int kind; unsigned first; int count; };\n";
  s += "struct rule {\n  unsigned op_begin, op_end, conclusion_begin, conclusion_end;\n  real weight;\n"
       "  int conjunction, disjunction, implication, min_chain;\n};\n";
  s += "struct output {\n  unsigned term_begin, term_end, entry_begin;\n  int fold, implication, aggregation, "
       "weighted_average;\n  unsigned grid_begin;\n  int resolution;\n  real minimum, maximum, default_value;\n"
       "  int lock_range, lock_previous;\n};\n\n";
  {
    std::vector<std::string> rows;
    for (std::size_t i = 0; i < e.inputs().size(); ++i) {
      const InputVariable& v = e.inputs()[i];
      rows.push_back(fmt::format("{{{}u, {}u, {}, {}, {}}} /* {} */", term_begin[i], term_begin[i + 1], lit(v.minimum),
                                 lit(v.maximum), v.lock_range ? 1 : 0, v.name));
    }
    s += table("struct input", "inputs", rows, [](const std::string& x) { return x; });
  }
  s += table("struct input_term", "input_terms", input_terms, [](const std::string& x) { return x; });
  s += table("real", "input_parameters", input_parameters, lit);
  s += table("unsigned", "ops", ops, uint);
  s += table("struct rule", "rules", rules, [](const std::string& x) { return x; });
  s += table("unsigned long", "term_rules", term_rules, [](unsigned long v) { return fmt::format("0x{:x}ul", v); });
  s += table("unsigned", "conclusion_output", conclusion_output, uint);
  s += table("unsigned", "conclusion_term", conclusion_term, uint);
  s += table("struct output", "outputs", outputs, [](const std::string& x) { return x; });
  s += table("real", "output_constant", output_constant, lit);
  s += table("real", "grid_x", grid_x, lit);
  s += table("unsigned", "grid_mu_begin", grid_mu_begin, uint);
  const auto integer = [](int v) { return fmt::format("{}", v); };
  s += table("int", "support_begin", support_begin, integer);
  s += table("int", "support_end", support_end, integer);
  s += table("real", "grid_mu", grid_mu, lit);

  std::string cases;
  std::sort(kinds.begin(), kinds.end());
  kinds.erase(std::unique(kinds.begin(), kinds.end()), kinds.end());
  for (std::size_t k : kinds) cases += membership_cases().at(k);
  std::string code = replace_all(std::string(runtime), "@CASES", cases);
  code = replace_all(replace_all(code, "@INPUTS", upper + "_INPUTS"), "@OUTPUTS", upper + "_OUTPUTS");
  s += replace_all(code, "@", p + "_");
  return out;
}

}  // namespace swerve::fuzzy

#include "ltl2cbf/resolve/resolve.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>

#include "ltl2cbf/barrier/proposition_barrier.hpp"
#include "ltl2cbf/barrier/region_barrier.hpp"
#include "ltl2cbf/barrier/state_layout.hpp"
#include "ltl2cbf/grammar/mission_grammar.hpp"
#include "ltl2cbf/ltl/parse.hpp"
#include "ltl2cbf/resolve/limits.hpp"
#include "ltl2cbf/resolve/uncertainty.hpp"
#include "ltl2cbf/support/large_stack.hpp"

namespace ltl2cbf::mission {
namespace {

using grammar::Clause;
using grammar::Expr;
using grammar::Statement;
using grammar::Value;

constexpr double kPi = 3.14159265358979323846;

// The numeric ranges (limits.hpp) are checked where each number is read, so
// that each error points at its number; check_mission is the net behind.

SourceRange to_range(grammar::Span s) { return {s.begin, s.end}; }

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

class Resolver {
 public:
  Resolver(ltl::FormulaFactory& f, const SourceBuffer& s, Diagnostics& d, const ParameterOverrides& o)
      : factory_(f), src_(s), diag_(d), overrides_(o) {}

  /// One region statement in `text` (at source offsets), resolved against `m`.
  std::optional<Region> one_region(const Mission& m, std::string_view text, SourceRange range) {
    grammar::MissionAst ast;
    grammar::LtlSyntaxError syntax;
    if (!grammar::parse_mission(text, ast, syntax)) {
      diag_.error(&src_, {syntax.begin, syntax.end}, syntax.message);
      return std::nullopt;
    }
    if (ast.statements.size() != 1 || ast.statements[0].kind != Statement::Kind::Region) {
      diag_.error(&src_, ast.statements.size() > 1 ? to_range(ast.statements[1].span) : range,
                  "expected one region, NAME SHAPE CLAUSES, and nothing after it");
      return std::nullopt;
    }
    const Statement& st = ast.statements[0];
    for (const Region& r : m.regions)
      if (r.name == st.name) {
        error(st.name_span, "the mission has a region named '" + st.name + "' already");
        return std::nullopt;
      }
    m_ = m;
    workspace_ok_ = true;
    const std::size_t before = m_.regions.size();
    region_declaration(st, true);
    if (diag_.has_errors() || m_.regions.size() != before + 1) return std::nullopt;
    return m_.regions.back();
  }

  std::optional<Mission> run() {
    grammar::MissionAst ast;
    grammar::LtlSyntaxError syntax;
    if (!grammar::parse_mission(src_.text(), ast, syntax)) {
      diag_.error(&src_, {syntax.begin, syntax.end}, syntax.message);
      return std::nullopt;
    }
    m_.name = stem(src_.name());
    // Parameters first: expressions elsewhere may use them.
    for (const Statement& st : ast.statements)
      if (st.kind == Statement::Kind::Param) param(st);
    overrides_beyond_file();
    const Statement* workspace = nullptr;
    const Statement* spec = nullptr;
    for (const Statement& st : ast.statements) {
      switch (st.kind) {
        case Statement::Kind::Workspace:
          if (workspace) {
            error(st.keyword_span, "more than one 'workspace' statement");
            note(workspace->keyword_span, "the first one is here");
          } else {
            workspace = &st;
            workspace_statement(st);
          }
          break;
        case Statement::Kind::Spec:
          if (spec) {
            error(st.keyword_span, "more than one 'spec' statement");
            note(spec->keyword_span, "the first one is here");
          } else {
            spec = &st;
          }
          break;
        default: break;
      }
    }
    if (!workspace) diag_.error(&src_, {0, 0}, "the mission has no 'workspace' statement");
    for (const Statement& st : ast.statements) {
      if (st.kind == Statement::Kind::Agent) agent(st, workspace_ok_);
      if (st.kind == Statement::Kind::Region) region(st, workspace_ok_);
    }
    cost_uncertainty(m_);
    check_speed_left_by_uncertainty();
    for (const Statement& st : ast.statements)
      if (st.kind == Statement::Kind::Constraint) constraint(st);
    if (m_.agents.empty() && !diag_.has_errors()) diag_.error(&src_, {0, 0}, "the mission declares no agent");
    if (!spec)
      diag_.error(&src_, {0, 0}, "the mission has no 'spec' statement");
    else if (!diag_.has_errors())
      formula(*spec);
    if (diag_.has_errors()) return std::nullopt;
    // The net behind the located checks above: nothing unchecked reaches geometry.
    if (auto problem = check_mission(m_)) {
      diag_.error(&src_, {0, 0}, "the mission is invalid at " + problem->where + ": " + problem->what);
      return std::nullopt;
    }
    return std::move(m_);
  }

 private:
  static std::string stem(const std::string& path) {
    std::string s = path.substr(path.find_last_of('/') + 1);
    return s.substr(0, s.find('.'));
  }

  void error(grammar::Span s, std::string message) { diag_.error(&src_, to_range(s), std::move(message)); }
  void note(grammar::Span s, std::string message) { diag_.note(&src_, to_range(s), std::move(message)); }

  bool check_unique(std::map<std::string, grammar::Span>& seen, const Statement& st, const char* what) {
    auto [it, inserted] = seen.emplace(st.name, st.name_span);
    if (!inserted) {
      error(st.name_span, std::string(what) + " '" + st.name + "' is declared twice");
      note(it->second, "previously declared here");
    }
    return inserted;
  }

  // --- Expressions --------------------------------------------------------------
  std::optional<Expression> expression(const Expr& e) {
    using K = Expr::Kind;
    auto kid = [&](std::size_t i) { return expression(e.children[i]); };
    switch (e.kind) {
      case K::Number:
        if (!std::isfinite(e.value)) {
          error(e.span, "expected a finite number, found " + fmt(e.value));
          return std::nullopt;
        }
        return Expression::constant(e.value);
      case K::Name: {
        auto it = params_.find(e.name);
        if (it == params_.end()) {
          error(e.span, "unknown parameter '" + e.name + "'");
          std::vector<std::string> names;
          for (auto& [n, v] : params_) names.push_back(n);
          if (!names.empty()) note(e.span, "parameters declared so far: " + join(names));
          return std::nullopt;
        }
        return Expression::constant(it->second);
      }
      case K::Coordinate: {
        auto it = agent_index_.find(e.name);
        if (it == agent_index_.end()) {
          if (broken_.count(e.name)) return std::nullopt;  // its declaration's error says why
          error(e.span, "unknown agent '" + e.name + "'");
          return std::nullopt;
        }
        return Expression::variable_of(static_cast<int>(
            barrier::coordinate_index(static_cast<std::size_t>(it->second), e.coordinate == 'y' ? 1 : 0)));
      }
      case K::Negate:
      case K::Sqrt: {
        auto a = kid(0);
        if (!a) return std::nullopt;
        if (e.kind == K::Sqrt && a->is_constant() && a->value < 0) {
          error(e.span, "the square root of a negative number (" + fmt(a->value) + ")");
          return std::nullopt;
        }
        return Expression::unary(e.kind == K::Negate ? Expression::Op::Negate : Expression::Op::Sqrt, std::move(*a));
      }
      default: {
        auto a = kid(0), b = kid(1);
        if (!a || !b) return std::nullopt;
        if (e.kind == K::Power && !b->is_constant()) {
          error(e.children[1].span, "the exponent must be a constant");
          return std::nullopt;
        }
        if (e.kind == K::Divide && b->is_constant() && b->value == 0) {
          error(e.children[1].span, "division by zero");
          return std::nullopt;
        }
        const auto op = e.kind == K::Add        ? Expression::Op::Add
                        : e.kind == K::Subtract ? Expression::Op::Subtract
                        : e.kind == K::Multiply ? Expression::Op::Multiply
                        : e.kind == K::Divide   ? Expression::Op::Divide
                                                : Expression::Op::Power;
        Expression out = Expression::binary(op, std::move(*a), std::move(*b));
        if (out.is_constant() && !std::isfinite(out.value)) {
          error(e.span, "this expression is not finite (" + fmt(out.value) + ")");
          return std::nullopt;
        }
        return out;
      }
    }
  }

  // --- Statements -----------------------------------------------------------------
  void param(const Statement& st) {
    auto [it, inserted] = param_spans_.emplace(st.name, st.name_span);
    if (!inserted) {
      error(st.name_span, "parameter '" + st.name + "' is declared twice");
      note(it->second, "previously declared here");
      return;
    }
    const grammar::Span at = st.expression.span;
    if (auto o = overrides_.find(st.name); o != overrides_.end()) {
      set_parameter(st.name, o->second, [&](const std::string& message) {
        error(at, message + " (set by the override " + st.name + "=" + o->second + ")");
      });
      return;
    }
    auto report = [&](const std::string& message) { error(at, message); };
    if (st.name == "formulation") {
      // A word, not a number: `param formulation = distance | paper`.
      const auto& x = st.expression;
      set_formulation(x.kind == grammar::Expr::Kind::Name ? x.name : std::string(), report);
      return;
    }
    auto e = expression(st.expression);
    if (!e) return;
    if (!e->is_constant()) {
      error(at, "a parameter must be a constant (it may use earlier parameters)");
      return;
    }
    set_number(st.name, e->value, report);
  }

  /// Overrides of parameters the file does not declare.
  void overrides_beyond_file() {
    for (const auto& [name, text] : overrides_) {
      if (param_spans_.count(name)) continue;
      auto report = [&, n = name, t = text](const std::string& message) {
        diag_.error(&src_, {0, 0}, "parameter override " + n + "=" + t + ": " + message);
      };
      const auto& known = known_parameters();
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        std::vector<std::string> names(known);
        for (const auto& [n, span] : param_spans_) names.push_back(n);
        report("unknown parameter '" + name + "'; parameters: " + join(names));
        continue;
      }
      set_parameter(name, text, report);
    }
  }

  template <class Report>
  void set_parameter(const std::string& name, const std::string& text, Report report) {
    if (name == "formulation") return set_formulation(text, report);
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
      report("expected a finite number, found '" + text + "'");
      return;
    }
    set_number(name, v, report);
  }

  template <class Report>
  void set_formulation(const std::string& word, Report report) {
    if (word == "distance" || word == "paper")
      m_.params.formulation = word == "paper" ? Formulation::Paper : Formulation::Distance;
    else
      report(
          "formulation must be 'distance' (barrier functions in metres, the default) or 'paper' "
          "(the paper's quadratic ellipses)");
  }

  template <class Report>
  void set_number(const std::string& name, double v, Report report) {
    params_[name] = v;
    auto in_range = [&](const char* what, double lo, double hi) {
      if (!(v > 0))
        report(std::string(what) + " must be positive, not " + fmt(v));
      else if (!(v >= lo && v <= hi))
        report(std::string(what) + " must be in [" + fmt(lo) + ", " + fmt(hi) + "], not " + fmt(v));
    };
    if (name == "gamma") {
      in_range("gamma", kMinRate, kMaxRate);
      m_.params.gamma = v;
    } else if (name == "epsilon") {
      in_range("epsilon", 0, kMaxEpsilon);
      m_.params.epsilon = v;
    } else if (name == "alpha") {
      in_range("alpha", kMinRate, kMaxRate);
      m_.params.alpha = v;
    } else if (name == "dt") {
      in_range("dt", kMinDt, kMaxDt);
      m_.params.dt = v;
    } else if (name == "visit_margin") {
      if (!(v >= 0 && v <= kMaxMargin)) report("visit_margin must be in [0, " + fmt(kMaxMargin) + "] m, not " + fmt(v));
      m_.params.visit_margin = v;
    } else if (name == "collision_margin") {
      if (!(v >= 0 && v <= kMaxMargin))
        report("collision_margin must be in [0, " + fmt(kMaxMargin) + "] m, not " + fmt(v));
      m_.params.collision_margin = v;
    } else if (name == "collisions") {
      if (v != 0 && v != 1) report("collisions must be 1 (avoid collisions, the default) or 0 (off), not " + fmt(v));
      m_.params.collisions = v == 1;
    } else if (name == "routes") {
      if (v != 0 && v != 1)
        report("routes must be 1 (plan routes, the default) or 0 (head straight for goals), not " + fmt(v));
      m_.params.routes = v == 1;
    } else if (name == "route_clearance") {
      if (!(v >= 0 && v <= kMaxMargin))
        report("route_clearance must be in [0, " + fmt(kMaxMargin) + "] m, not " + fmt(v));
      m_.params.route_clearance = v;
    } else if (name == "rho") {
      if (!(v >= 0 && v < 1)) report("rho must be in [0, 1), not " + fmt(v));
      m_.params.rho = v;
    } else if (name == "position_error") {
      if (!(v >= 0 && v <= kMaxMargin))
        report("position_error must be in [0, " + fmt(kMaxMargin) + "] m, not " + fmt(v));
      m_.params.uncertainty.position_error = v;
    } else if (name == "heading_error") {
      if (!(v >= 0 && v <= kMaxHeadingError))
        report("heading_error must be in [0, " + fmt(kMaxHeadingError) + "] rad, not " + fmt(v));
      m_.params.uncertainty.heading_error = v;
    } else if (name == "delay") {
      if (!(v >= 0 && v <= kMaxDelay)) report("delay must be in [0, " + fmt(kMaxDelay) + "] s, not " + fmt(v));
      m_.params.uncertainty.delay = v;
    } else if (name == "disturbance") {
      if (!(v >= 0 && v <= kMaxRate)) report("disturbance must be in [0, " + fmt(kMaxRate) + "] m/s, not " + fmt(v));
      m_.params.uncertainty.disturbance = v;
    }
  }

  void workspace_statement(const Statement& st) {
    const auto& v = st.clauses[0].values;
    m_.workspace = {v[0].numbers[0], v[0].numbers[1], v[1].numbers[0], v[1].numbers[1]};
    for (const auto& value : v)
      for (double x : value.numbers)
        if (!(std::abs(x) <= kMaxCoordinate))
          return error(value.span,
                       "workspace bounds must be finite numbers within ±" + fmt(kMaxCoordinate) + " m, not " + fmt(x));
    if (!(m_.workspace.xmin < m_.workspace.xmax) || !(m_.workspace.ymin < m_.workspace.ymax))
      return error(st.clauses[0].span, "the workspace is empty: each interval needs min < max");
    if (!(m_.workspace.xmax - m_.workspace.xmin >= kMinWorkspace &&
          m_.workspace.ymax - m_.workspace.ymin >= kMinWorkspace))
      return error(st.clauses[0].span, "each side of the workspace must be at least " + fmt(kMinWorkspace) + " m");
    workspace_ok_ = true;
  }

  /// The clauses of a statement by key, checking that only `allowed` appear,
  /// each once, with `kinds[key]` values.
  struct ClauseSpec {
    const char* key;
    Value::Kind kind;
    int min_values = 1, max_values = 1;
  };
  std::map<std::string, const Clause*> clauses(const Statement& st, std::initializer_list<ClauseSpec> specs) {
    std::map<std::string, const Clause*> out;
    std::vector<std::string> names;
    for (const ClauseSpec& s : specs) names.push_back(s.key);
    for (const Clause& c : st.clauses) {
      const ClauseSpec* spec = nullptr;
      for (const ClauseSpec& s : specs)
        if (c.key == s.key) spec = &s;
      if (!spec) {
        std::string hint;
        for (const std::string& n : names)
          if (edit_distance(n, c.key) <= 2) {
            hint = "; did you mean '" + n + "'?";
            suggested_.insert(n);
          }
        error(c.key_span, "unknown clause '" + c.key + "' for " + st.type +
                              (hint.empty() ? "; expected one of: " + join(names) : hint));
        continue;
      }
      if (out.count(c.key)) {
        error(c.key_span, "clause '" + c.key + "' is given twice");
        note(out[c.key]->key_span, "first given here");
        continue;
      }
      const int n = static_cast<int>(c.values.size());
      bool ok = n >= spec->min_values && n <= spec->max_values;
      for (const Value& v : c.values) ok = ok && v.kind == spec->kind;
      if (!ok) {
        static const char* kind_names[] = {"a number", "a point (x, y)", "an interval [min, max]",
                                           "a matrix [[a, b], [c, d]]", "a name"};
        const std::string count = spec->max_values > 1 ? std::to_string(spec->min_values) + " or more " : "";
        error(c.span, "clause '" + c.key + "' takes " + count + kind_names[static_cast<int>(spec->kind)] +
                          (spec->max_values > 1 ? " values" : ""));
        continue;
      }
      bool finite = true;
      for (const Value& v : c.values)
        for (double x : v.numbers) {
          // Matrix entries scale as 1/size²: only finite; everything else is a length or an angle.
          const double limit = v.kind == Value::Kind::Matrix ? std::numeric_limits<double>::max() : kMaxCoordinate;
          if (finite && !(std::abs(x) <= limit)) {
            suggested_.insert(c.key);  // reported: no "needs a clause" error after this one
            error(v.span, v.kind == Value::Kind::Matrix
                              ? "expected a finite number, found " + fmt(x)
                              : "expected a finite number within ±" + fmt(kMaxCoordinate) + ", found " + fmt(x));
            finite = false;
          }
        }
      if (finite) out[c.key] = &c;
    }
    return out;
  }

  /// The smallest radius, semi-axis, box side or polygon edge accepted.
  double min_feature() const { return workspace_ok_ ? mission::min_feature(m_.workspace) : kMinFeatureRatio; }

  static std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t diag = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
        diag = up;
      }
    }
    return row[b.size()];
  }

  bool require(const Statement& st, const std::map<std::string, const Clause*>& got, const char* key) {
    if (got.count(key)) return true;
    if (suggested_.erase(key)) return false;  // the misspelt clause was reported already
    error(st.span, st.type + " '" + st.name + "' needs a '" + key + "' clause");
    return false;
  }

  static double number(const Clause* c) { return c->values[0].numbers[0]; }
  static Vec2 point(const Value& v) { return {v.numbers[0], v.numbers[1]}; }

  /// Runs a declaration; a name whose declaration failed is remembered, so
  /// that its uses do not repeat the error as "unknown".
  template <class F>
  void declare(const Statement& st, F f) {
    const std::size_t before = diag_.error_count();
    f();
    if (diag_.error_count() > before) broken_.insert(st.name);
  }

  void agent(const Statement& st, bool have_workspace) {
    declare(st, [&] { agent_declaration(st, have_workspace); });
  }
  void region(const Statement& st, bool have_workspace) {
    declare(st, [&] { region_declaration(st, have_workspace); });
  }

  void agent_declaration(const Statement& st, bool have_workspace) {
    if (!check_unique(agent_spans_, st, "agent")) return;
    Agent a;
    a.name = st.name;
    a.range = to_range(st.span);
    if (st.type == "single_integrator")
      a.dynamics = Dynamics::SingleIntegrator;
    else if (st.type == "unicycle")
      a.dynamics = Dynamics::Unicycle;
    else {
      error(st.type_span, "unknown dynamics '" + st.type + "'; expected single_integrator or unicycle");
      return;
    }
    auto got =
        a.dynamics == Dynamics::Unicycle
            ? clauses(st, {{"at", Value::Kind::Point},
                           {"heading", Value::Kind::Number},
                           {"speed", Value::Kind::Number},
                           {"projection", Value::Kind::Number},
                           {"radius", Value::Kind::Number},
                           {"body_offset", Value::Kind::Number}})
            : clauses(st,
                      {{"at", Value::Kind::Point}, {"speed", Value::Kind::Number}, {"radius", Value::Kind::Number}});
    if (!require(st, got, "at")) return;
    a.start = point(got["at"]->values[0]);
    if (got.count("heading")) a.heading = number(got["heading"]);
    if (got.count("speed")) {
      a.max_speed = number(got["speed"]);
      if (!(*a.max_speed >= kMinSpeed && *a.max_speed <= kMaxSpeed))
        error(got["speed"]->values[0].span, "the speed bound must be in [" + fmt(kMinSpeed) + ", " + fmt(kMaxSpeed) +
                                                "] m/s, not " + fmt(*a.max_speed));
    }
    if (got.count("projection")) {
      a.projection_distance = number(got["projection"]);
      if (!(a.projection_distance >= kMinProjection && a.projection_distance <= kMaxProjection))
        error(got["projection"]->values[0].span, "the projection distance must be in [" + fmt(kMinProjection) + ", " +
                                                     fmt(kMaxProjection) + "] m, not " + fmt(a.projection_distance));
    }
    if (a.dynamics == Dynamics::Unicycle) {
      a.radius = kGritsbotRadius;
      a.body_offset = kGritsbotBodyOffset;
    }
    if (got.count("radius")) {
      a.radius = number(got["radius"]);
      if (!(a.radius >= 0 && a.radius <= kMaxRadius))
        error(got["radius"]->values[0].span,
              "the radius must be in [0, " + fmt(kMaxRadius) + "] m, not " + fmt(a.radius));
    }
    if (got.count("body_offset")) {
      a.body_offset = number(got["body_offset"]);
      if (!(std::abs(a.body_offset) <= kMaxRadius))
        error(got["body_offset"]->values[0].span,
              "the body offset must be within ±" + fmt(kMaxRadius) + " m, not " + fmt(a.body_offset));
    }
    if (have_workspace && m_.workspace.contains(a.start)) {
      // The body must fit in the workspace and start inside it.
      const double R = a.clearance_radius();
      const auto& w = m_.workspace;
      const double room = std::min({a.start.x - w.xmin, w.xmax - a.start.x, a.start.y - w.ymin, w.ymax - a.start.y});
      if (R > 0 && room < R) {
        error(got.count("radius") ? got["radius"]->values[0].span : got["at"]->values[0].span,
              "agent '" + a.name + "' starts with its body outside the workspace " + workspace_text() +
                  ": its body needs " + fmt(R) + " m between its point and each edge, and has " +
                  fmt(std::max(room, 0.0)) + " m");
      }
    }
    if (have_workspace && !m_.workspace.contains(a.start))
      error(got["at"]->values[0].span, "agent '" + a.name + "' starts at (" + fmt(a.start.x) + ", " + fmt(a.start.y) +
                                           "), outside the workspace " + workspace_text());
    agent_index_[a.name] = static_cast<int>(m_.agents.size());
    m_.agents.push_back(std::move(a));
  }

  /// The robust rows reserve each agent's uncertainty_rate of its speed for
  /// the errors (ltl2cbf_rt/uncertainty.hpp): an agent with none left cannot
  /// be steered within the declared bounds.
  void check_speed_left_by_uncertainty() {
    const auto& u = m_.params.uncertainty;
    for (const Agent& a : m_.agents) {
      const double v = isotropic_speed(a);
      if (!(a.uncertainty_rate > 0) || !(v > 0) || a.uncertainty_rate < v) continue;
      std::string parts = "disturbance " + fmt(u.disturbance) + " m/s";
      if (a.dynamics == Dynamics::Unicycle && u.heading_error > 0)
        parts += " + heading_error " + fmt(u.heading_error) + " rad x speed " + fmt(executor_speed_bound(a)) + " m/s";
      diag_.error(&src_, a.range,
                  "agent '" + a.name +
                      "' has no speed left under the declared uncertainty: the errors may move it at " +
                      fmt(a.uncertainty_rate) + " m/s (" + parts + "), and its input reaches " + fmt(v) +
                      " m/s in every direction; lower param disturbance or heading_error, or declare a larger speed");
    }
  }

  std::string workspace_text() const {
    return "[" + fmt(m_.workspace.xmin) + ", " + fmt(m_.workspace.xmax) + "] x [" + fmt(m_.workspace.ymin) + ", " +
           fmt(m_.workspace.ymax) + "]";
  }

  /// A region's bounding box, for the workspace check.
  struct BoundingBox {
    double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  };
  bool reject(grammar::Span at, std::string message) {
    error(at, std::move(message));
    return false;
  }

  // One function per shape: the clauses into r and its bounding box; false
  // (with the error reported) when the declaration is wrong.
  bool circle_region(const Statement& st, Region& r, BoundingBox& box) {
    double &bx0 = box.x0, &bx1 = box.x1, &by0 = box.y0, &by1 = box.y1;
    auto got = clauses(st, {{"center", Value::Kind::Point}, {"radius", Value::Kind::Number}});
    if (!require(st, got, "center") || !require(st, got, "radius")) return false;
    r.shape = Region::Shape::Circle;
    r.center = point(got["center"]->values[0]);
    r.radius = number(got["radius"]);
    if (!(r.radius > 0)) return reject(got["radius"]->values[0].span, "the radius must be positive");
    if (!(r.radius >= min_feature()))
      return reject(got["radius"]->values[0].span, "the radius " + fmt(r.radius) + " is below the smallest size, " +
                                                       fmt(min_feature()) + " (1e-6 of the workspace)");
    r.P = {1 / (r.radius * r.radius), 0, 0, 1 / (r.radius * r.radius)};
    bx0 = r.center.x - r.radius, bx1 = r.center.x + r.radius, by0 = r.center.y - r.radius, by1 = r.center.y + r.radius;
    return true;
  }

  bool ellipse_region(const Statement& st, Region& r, BoundingBox& box) {
    double &bx0 = box.x0, &bx1 = box.x1, &by0 = box.y0, &by1 = box.y1;
    auto got = clauses(st, {{"center", Value::Kind::Point},
                            {"axes", Value::Kind::Point},
                            {"rotation", Value::Kind::Number},
                            {"matrix", Value::Kind::Matrix}});
    if (!require(st, got, "center")) return false;
    r.shape = Region::Shape::Ellipse;
    r.center = point(got["center"]->values[0]);
    if (got.count("axes") == got.count("matrix")) {
      return reject(st.span,
                    "ellipse '" + r.name + "' needs either 'axes (a, b)' or 'matrix [[p11, p12], [p21, p22]]'");
    }
    if (got.count("axes")) {
      const Value& ax = got["axes"]->values[0];
      r.axes = {ax.numbers[0], ax.numbers[1]};
      if (!(r.axes[0] > 0 && r.axes[1] > 0)) return reject(ax.span, "the semi-axes must be positive");
      if (!(std::min(r.axes[0], r.axes[1]) >= min_feature()))
        return reject(ax.span, "the semi-axis " + fmt(std::min(r.axes[0], r.axes[1])) +
                                   " is below the smallest size, " + fmt(min_feature()) + " (1e-6 of the workspace)");
      r.rotation = got.count("rotation") ? number(got["rotation"]) : 0;
      // P = R diag(1/a², 1/b²) Rᵀ.
      const double c = std::cos(r.rotation), s = std::sin(r.rotation);
      const double ia = 1 / (r.axes[0] * r.axes[0]), ib = 1 / (r.axes[1] * r.axes[1]);
      r.P = {c * c * ia + s * s * ib, c * s * (ia - ib), c * s * (ia - ib), s * s * ia + c * c * ib};
    } else {
      if (got.count("rotation")) error(got["rotation"]->key_span, "'rotation' goes with 'axes', not 'matrix'");
      const Value& mv = got["matrix"]->values[0];
      r.P = {mv.numbers[0], mv.numbers[1], mv.numbers[2], mv.numbers[3]};
      if (std::abs(r.P[1] - r.P[2]) > 1e-12 * (std::abs(r.P[1]) + std::abs(r.P[2]) + 1))
        return reject(mv.span, "the matrix P must be symmetric");
      // P's eigenvalues, without forming the determinant (which overflows for large entries).
      const auto [smallest, largest] = eigenvalues(r.P);
      const double det = r.P[0] * r.P[3] - r.P[1] * r.P[2];
      if (!(smallest > 0))
        return reject(mv.span, "the matrix P is not positive definite (" +
                                   (std::isfinite(det) ? "det = " + fmt(det) + ", p11 = " + fmt(r.P[0])
                                                       : "eigenvalues " + fmt(smallest) + " and " + fmt(largest)) +
                                   "): h = 1 - (x-c)'P(x-c) would not describe a bounded region");
      if (!(1 / std::sqrt(largest) >= min_feature()))
        return reject(mv.span, "the ellipse's smallest semi-axis, " + fmt(1 / std::sqrt(largest)) +
                                   ", is below the smallest size, " + fmt(min_feature()) + " (1e-6 of the workspace)");
    }
    for (double& v : r.P) v = v == 0 ? 0.0 : v;  // no -0 in the output
    // Half-widths of the bounding box: sqrt of the diagonal of P⁻¹.
    const double det = r.P[0] * r.P[3] - r.P[1] * r.P[2];
    const double hx = std::sqrt(r.P[3] / det), hy = std::sqrt(r.P[0] / det);
    bx0 = r.center.x - hx, bx1 = r.center.x + hx, by0 = r.center.y - hy, by1 = r.center.y + hy;
    return true;
  }

  bool box_region(const Statement& st, Region& r, BoundingBox& box) {
    double &bx0 = box.x0, &bx1 = box.x1, &by0 = box.y0, &by1 = box.y1;
    auto got = clauses(st, {{"x", Value::Kind::Interval}, {"y", Value::Kind::Interval}});
    if (!require(st, got, "x") || !require(st, got, "y")) return false;
    r.shape = Region::Shape::Box;
    const auto& xs = got["x"]->values[0].numbers;
    const auto& ys = got["y"]->values[0].numbers;
    if (!(xs[0] < xs[1]) || !(ys[0] < ys[1]))
      return reject(st.span, "box '" + r.name + "' is empty: each interval needs min < max");
    if (!(std::min(xs[1] - xs[0], ys[1] - ys[0]) >= min_feature()))
      return reject(st.span, "box '" + r.name + "' is thinner than the smallest size, " + fmt(min_feature()));
    r.vertices = {{xs[0], ys[0]}, {xs[1], ys[0]}, {xs[1], ys[1]}, {xs[0], ys[1]}};
    bx0 = xs[0], bx1 = xs[1], by0 = ys[0], by1 = ys[1];
    return true;
  }

  bool polygon_region(const Statement& st, Region& r, BoundingBox& box) {
    double &bx0 = box.x0, &bx1 = box.x1, &by0 = box.y0, &by1 = box.y1;
    auto got = clauses(st, {{"vertices", Value::Kind::Point, 3, 1000}});
    if (!require(st, got, "vertices")) return false;
    r.shape = Region::Shape::Polygon;
    for (const Value& v : got["vertices"]->values) r.vertices.push_back(point(v));
    const auto& values = got["vertices"]->values;
    const PolygonCheck check = check_polygon(r.vertices, min_feature());
    if (!check.ok) {
      error(values[check.vertex].span, "polygon '" + r.name + "' " + check.problem);
      return false;
    }
    bx0 = bx1 = r.vertices[0].x, by0 = by1 = r.vertices[0].y;
    for (Vec2 p : r.vertices) {
      bx0 = std::min(bx0, p.x), bx1 = std::max(bx1, p.x), by0 = std::min(by0, p.y), by1 = std::max(by1, p.y);
    }
    return true;
  }

  /// Half-planes are unbounded: they must meet the workspace instead.
  bool half_plane_region(const Statement& st, Region& r, bool have_workspace) {
    auto got = clauses(st, {{"normal", Value::Kind::Point}, {"offset", Value::Kind::Number}});
    if (!require(st, got, "normal") || !require(st, got, "offset")) return false;
    r.shape = Region::Shape::HalfPlane;
    r.normal = point(got["normal"]->values[0]);
    r.offset = number(got["offset"]);
    const double len = std::hypot(r.normal.x, r.normal.y);
    if (!(len >= 1e-9)) return reject(got["normal"]->values[0].span, "the normal must not be zero");
    r.normal = {r.normal.x / len, r.normal.y / len};
    r.offset /= len;
    if (have_workspace) {
      const Workspace& w = m_.workspace;
      double lo = 1e300, hi = -1e300;
      for (Vec2 c : {Vec2{w.xmin, w.ymin}, Vec2{w.xmax, w.ymin}, Vec2{w.xmin, w.ymax}, Vec2{w.xmax, w.ymax}}) {
        lo = std::min(lo, barrier::value(r, c));
        hi = std::max(hi, barrier::value(r, c));
      }
      if (hi <= 0) error(st.span, "half-plane '" + r.name + "' does not meet the workspace " + workspace_text());
    }
    return true;
  }

  void region_declaration(const Statement& st, bool have_workspace) {
    if (!check_unique(region_spans_, st, "region")) return;
    Region r;
    r.name = st.name;
    r.range = to_range(st.span);
    BoundingBox box;
    bool ok = false;
    if (st.type == "circle")
      ok = circle_region(st, r, box);
    else if (st.type == "ellipse")
      ok = ellipse_region(st, r, box);
    else if (st.type == "box")
      ok = box_region(st, r, box);
    else if (st.type == "polygon")
      ok = polygon_region(st, r, box);
    else if (st.type == "halfplane")
      ok = half_plane_region(st, r, have_workspace);
    else
      return error(st.type_span,
                   "unknown shape '" + st.type + "'; expected circle, ellipse, box, polygon or halfplane");
    if (!ok) return;
    const Workspace& w = m_.workspace;
    if (have_workspace && r.shape != Region::Shape::HalfPlane &&
        (box.x0 < w.xmin || box.x1 > w.xmax || box.y0 < w.ymin || box.y1 > w.ymax))
      error(st.span, "region '" + r.name + "' extends outside the workspace " + workspace_text() +
                         " (its bounding box is [" + fmt(box.x0) + ", " + fmt(box.x1) + "] x [" + fmt(box.y0) + ", " +
                         fmt(box.y1) + "])");
    region_index_[r.name] = static_cast<int>(m_.regions.size());
    r.formulation = m_.params.formulation;
    m_.regions.push_back(std::move(r));
  }

  struct PolygonCheck {
    bool ok = true;
    std::size_t vertex = 0;  ///< as written
    std::string problem;
  };
  /// A strictly convex polygon winding once, in either direction; reorders it
  /// counter-clockwise. Reports the first offending vertex as written.
  static PolygonCheck check_polygon(std::vector<Vec2>& v, double min_edge) {
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i)
      if (!(std::hypot(v[(i + 1) % n].x - v[i].x, v[(i + 1) % n].y - v[i].y) >= min_edge))
        return {false, (i + 1) % n, "repeats a vertex (an edge shorter than " + fmt(min_edge) + ")"};
    double area = 0;
    for (std::size_t i = 0; i < n; ++i) area += v[i].x * v[(i + 1) % n].y - v[(i + 1) % n].x * v[i].y;
    const double sign = area < 0 ? -1 : 1;
    // Every turn the same way, and the turns add up to one full turn.
    double turning = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 a = v[i], b = v[(i + 1) % n], c = v[(i + 2) % n];
      const double cross = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
      const double dot = (b.x - a.x) * (c.x - b.x) + (b.y - a.y) * (c.y - b.y);
      if (!(sign * cross > 0))
        return {false, (i + 1) % n,
                cross == 0 ? "has collinear vertices here; a convex polygon turns at every vertex"
                           : "is not convex: it turns the other way at this vertex"};
      turning += std::atan2(sign * cross, dot);
    }
    if (std::abs(turning - 2 * kPi) > 1e-6)
      return {false, 0,
              "winds around " + fmt(std::round(turning / (2 * kPi))) +
                  " times (a star or a doubly wound outline); a convex polygon winds once"};
    if (area < 0) std::reverse(v.begin(), v.end());
    return {};
  }

  void constraint(const Statement& st) {
    if (!check_unique(constraint_spans_, st, "constraint")) return;
    auto e = expression(st.expression);
    if (!e) return;
    Constraint c;
    c.name = st.name;
    c.h = std::move(*e);
    c.range = to_range(st.span);
    if (!c.h.derivatives_within(kMaxDerivativeNodes))
      return error(st.expression.span, "constraint '" + c.name + "' " + too_large_to_differentiate());
    // A constraint that is not finite where the robots start (a division by
    // zero, a root of a negative number) has no barrier function there.
    const std::vector<double> x0 = barrier::start_state(m_);
    if (!finite_with_gradient(c.h, x0))
      return error(st.expression.span, "constraint '" + c.name +
                                           "' or its gradient is not finite at the agents' start "
                                           "positions (" +
                                           fmt(c.h.evaluate(x0)) + "): a barrier function must be smooth there");
    constraint_index_[c.name] = static_cast<int>(m_.constraints.size());
    m_.constraints.push_back(std::move(c));
  }

  void formula(const Statement& st) {
    const SourceRange range = to_range(st.formula);
    auto parsed = ltl::parse_formula(factory_, src_, range, diag_);
    if (!parsed) return;
    m_.formula = parsed.formula;
    // The formula as written, on one line (continuation lines joined).
    for (char ch : src_.text().substr(range.begin, range.end - range.begin)) {
      const bool space = std::isspace(static_cast<unsigned char>(ch)) != 0;
      if (space && (m_.formula_text.empty() || m_.formula_text.back() == ' ')) continue;
      m_.formula_text += space ? ' ' : ch;
    }
    while (!m_.formula_text.empty() && m_.formula_text.back() == ' ') m_.formula_text.pop_back();
    m_.formula_range = range;
    std::set<std::string> reported;
    for (const ltl::ApOccurrence& occ : parsed.occurrences) {
      if (resolved_.count(occ.name)) continue;
      Proposition p;
      p.name = occ.name;
      const std::size_t dot = occ.name.find('.');
      if (dot != std::string::npos) {
        auto a = agent_index_.find(occ.name.substr(0, dot));
        auto r = region_index_.find(occ.name.substr(dot + 1));
        if (a != agent_index_.end() && r != region_index_.end()) {
          p.agent = a->second;
          p.region = r->second;
        }
      } else if (auto c = constraint_index_.find(occ.name); c != constraint_index_.end()) {
        p.constraint = c->second;
      }
      if (p.region < 0 && p.constraint < 0) {
        if (!reported.insert(occ.name).second) continue;
        if (dot != std::string::npos &&
            (broken_.count(occ.name.substr(0, dot)) || broken_.count(occ.name.substr(dot + 1))))
          continue;  // an agent or region whose declaration failed: reported there
        if (dot == std::string::npos && broken_.count(occ.name)) continue;
        diag_.error(&src_, occ.range, "unknown atomic proposition '" + occ.name + "'");
        std::vector<std::string> declared;
        for (const Agent& a : m_.agents)
          for (const Region& r : m_.regions) declared.push_back(a.name + "." + r.name);
        for (const Constraint& c : m_.constraints) declared.push_back(c.name);
        diag_.note(&src_, occ.range,
                   declared.empty() ? "the mission declares no region and no constraint"
                                    : "propositions are 'agent.region' or a constraint's name: " + join(declared));
        continue;
      }
      resolved_.insert(occ.name);
      m_.propositions.push_back(std::move(p));
    }
  }

  ltl::FormulaFactory& factory_;
  const SourceBuffer& src_;
  Diagnostics& diag_;
  const ParameterOverrides& overrides_;
  Mission m_;
  std::map<std::string, double> params_;
  std::map<std::string, grammar::Span> param_spans_, agent_spans_, region_spans_, constraint_spans_;
  std::map<std::string, int> agent_index_, region_index_, constraint_index_;
  std::set<std::string> resolved_;
  std::set<std::string> suggested_;  ///< clause keys offered as "did you mean"
  bool workspace_ok_ = false;
  std::set<std::string> broken_;  ///< names whose declarations had errors
};

}  // namespace

std::optional<Mission> parse_mission(ltl::FormulaFactory& factory, const SourceBuffer& source, Diagnostics& diagnostics,
                                     const ParameterOverrides& overrides) {
  std::optional<Mission> result;
  run_for_input(source.text().size(), [&] { result = Resolver(factory, source, diagnostics, overrides).run(); });
  return result;
}

std::optional<Region> resolve_region(const Mission& mission, const SourceBuffer& source, std::string_view statement,
                                     SourceRange range, Diagnostics& diagnostics) {
  ltl::FormulaFactory unused;
  Diagnostics found;
  std::optional<Region> result;
  run_for_input(statement.size(),
                [&] { result = Resolver(unused, source, found, {}).one_region(mission, statement, range); });
  diagnostics.append(found);
  return found.has_errors() ? std::nullopt : result;
}

const std::vector<std::string>& known_parameters() {
  static const std::vector<std::string> names{"gamma",
                                              "rho",
                                              "epsilon",
                                              "alpha",
                                              "dt",
                                              "formulation",
                                              "visit_margin",
                                              "collision_margin",
                                              "collisions",
                                              "routes",
                                              "route_clearance",
                                              "position_error",
                                              "heading_error",
                                              "delay",
                                              "disturbance"};
  return names;
}

}  // namespace ltl2cbf::mission

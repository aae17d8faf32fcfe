#include "ltl2cbf/figures/figures.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "ltl2cbf/barrier/region_barrier.hpp"
#include "ltl2cbf/support/number_text.hpp"

namespace ltl2cbf::figures {

using run::RunResult;
namespace {

using mission::Region;
using mission::Vec2;

constexpr double kPi = 3.14159265358979323846;

struct Rgb {
  double r, g, b;
};
// Matplotlib's tab10, for agents and goal functions.
const Rgb kPalette[] = {{0.122, 0.467, 0.706}, {1.0, 0.498, 0.055},   {0.173, 0.627, 0.173}, {0.839, 0.153, 0.157},
                        {0.580, 0.404, 0.741}, {0.549, 0.337, 0.294}, {0.890, 0.467, 0.761}, {0.498, 0.498, 0.498},
                        {0.737, 0.741, 0.133}, {0.090, 0.745, 0.812}};
Rgb color(std::size_t i) { return kPalette[i % 10]; }

void text(cairo_t* cr, double x, double y, const std::string& s, double size, bool center = false) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, center ? x - e.width / 2 - e.x_bearing : x, y);
  cairo_show_text(cr, s.c_str());
}

std::string fmt(double v) { return short_text(v, 3); }

// A signed logarithm: barrier values run from about −200 to 1, and both the
// approach and the crossing of 0 should be visible.
double symlog(double v) { return v >= 0 ? std::log10(1 + v) : -std::log10(1 - v); }

/// Draws with `draw` into both an SVG and a PNG of the same size.
bool render(const std::string& base, int width, int height, const std::function<void(cairo_t*)>& draw,
            std::vector<std::string>& files, Diagnostics& diagnostics) {
  cairo_surface_t* svg = cairo_svg_surface_create((base + ".svg").c_str(), width, height);
  cairo_t* cr = cairo_create(svg);
  draw(cr);
  cairo_destroy(cr);
  cairo_surface_finish(svg);
  const bool svg_ok = cairo_surface_status(svg) == CAIRO_STATUS_SUCCESS;
  cairo_surface_destroy(svg);
  cairo_surface_t* png = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 2 * width, 2 * height);
  cr = cairo_create(png);
  cairo_scale(cr, 2, 2);
  draw(cr);
  cairo_destroy(cr);
  const bool png_ok = cairo_surface_write_to_png(png, (base + ".png").c_str()) == CAIRO_STATUS_SUCCESS;
  cairo_surface_destroy(png);
  if (!svg_ok || !png_ok) {
    diagnostics.error(nullptr, {}, "cannot write '" + base + (svg_ok ? ".png" : ".svg") + "'");
    return false;
  }
  files.push_back(base + ".svg");
  files.push_back(base + ".png");
  return true;
}

/// Fig. 1's coordinates: metres to pixels, with the legend's column at the right.
struct Frame {
  mission::Workspace w;
  double margin = 40, legend = 120, s = 1;
  int width = 0, height = 0;
  double X(double x) const { return margin + (x - w.xmin) * s; }
  double Y(double y) const { return margin + (w.ymax - y) * s; }
};

Frame trajectory_frame(const mission::Mission& m, int width, int height) {
  Frame f;
  f.w = m.workspace;
  f.width = width;
  f.height = height;
  const double sx = (width - 2 * f.margin - f.legend) / (f.w.xmax - f.w.xmin),
               sy = (height - 2 * f.margin) / (f.w.ymax - f.w.ymin);
  f.s = std::min(sx, sy);
  return f;
}

/// Each agent's start and end, in pixels: labels keep clear of them.
std::vector<Vec2> start_and_end_marks(const mission::Mission& m, const RunResult& r, const Frame& f) {
  const auto X = [&](double x) { return f.X(x); };
  const auto Y = [&](double y) { return f.Y(y); };
  std::vector<Vec2> marks;
  {
    std::size_t at = 0;
    for (const auto& agent : m.agents) {
      if (!r.samples.empty()) {
        marks.push_back({X(r.samples.front().pose[at]), Y(r.samples.front().pose[at + 1])});
        marks.push_back({X(r.samples.back().pose[at]), Y(r.samples.back().pose[at + 1])});
      }
      at += agent.dynamics == mission::Dynamics::Unicycle ? 3 : 2;
    }
  }
  return marks;
}

/// Regions by role: goals filled green, regions kept out hatched red, the
/// others outlined grey; labels placed clear of the start and end marks.
void draw_regions(cairo_t* cr, const mission::Mission& m, const plan::Plan& plan, const RunResult& r, const Frame& f) {
  const auto X = [&](double x) { return f.X(x); };
  const auto Y = [&](double y) { return f.Y(y); };
  const auto& w = f.w;
  const int width = f.width, height = f.height;
  const auto roles = plan::region_roles(m, plan);
  const std::vector<Vec2> marks = start_and_end_marks(m, r, f);
  std::vector<Vec2> placed;
  for (std::size_t i = 0; i < m.regions.size(); ++i) {
    const auto pts = barrier::outline(m.regions[i], w);
    if (pts.size() < 3) continue;
    auto path = [&] {
      cairo_move_to(cr, X(pts[0].x), Y(pts[0].y));
      for (const Vec2& p : pts) cairo_line_to(cr, X(p.x), Y(p.y));
      cairo_close_path(cr);
    };
    Vec2 centroid{0, 0};
    for (const Vec2& p : pts) {
      centroid.x += p.x / static_cast<double>(pts.size());
      centroid.y += p.y / static_cast<double>(pts.size());
    }
    const plan::RegionRole role = roles[i];
    path();
    if (role == plan::RegionRole::Goal) {
      cairo_set_source_rgba(cr, 0.17, 0.63, 0.17, 0.30);
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 0.1, 0.43, 0.1);
      cairo_set_line_width(cr, 1.4);
      cairo_stroke(cr);
    } else if (role == plan::RegionRole::Avoid) {
      cairo_set_source_rgba(cr, 0.84, 0.15, 0.16, 0.12);
      cairo_fill_preserve(cr);
      cairo_save(cr);
      cairo_clip(cr);
      cairo_set_source_rgba(cr, 0.7, 0.13, 0.13, 0.8);
      cairo_set_line_width(cr, 1.0);
      for (double d = -height; d < width + height; d += 8) {  // hatching at 45°
        cairo_move_to(cr, d, 0);
        cairo_line_to(cr, d + height, height);
      }
      cairo_stroke(cr);
      cairo_restore(cr);
      path();
      cairo_set_source_rgb(cr, 0.7, 0.13, 0.13);
      cairo_set_line_width(cr, 1.6);
      cairo_stroke(cr);
    } else {
      cairo_set_source_rgba(cr, 0.55, 0.55, 0.55, 0.12);
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
      cairo_set_line_width(cr, 1.0);
      const double dash[] = {4, 3};
      cairo_set_dash(cr, dash, 2, 0);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
    }
    // The first of a few places near the centroid that no mark or label crowds.
    Vec2 at{X(centroid.x), Y(centroid.y) + 5};
    for (const Vec2 d : {Vec2{0, 0}, Vec2{0, 20}, Vec2{0, -20}, Vec2{28, 0}, Vec2{-28, 0}, Vec2{0, 34}, Vec2{0, -34}}) {
      const Vec2 c{X(centroid.x) + d.x, Y(centroid.y) + 5 + d.y};
      bool clear = true;
      for (const Vec2& k : marks) clear = clear && std::hypot(k.x - c.x, k.y - 5 - c.y) > 16;
      for (const Vec2& k : placed) clear = clear && std::hypot(k.x - c.x, k.y - c.y) > 18;
      if (clear) {
        at = c;
        break;
      }
    }
    placed.push_back(at);
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    text(cr, at.x, at.y, m.regions[i].name, 14, true);
  }
}

/// The workspace frame and its ticks.
void draw_frame(cairo_t* cr, const Frame& f) {
  const auto X = [&](double x) { return f.X(x); };
  const auto Y = [&](double y) { return f.Y(y); };
  const auto& w = f.w;
  const double s = f.s;
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1.5);
  cairo_rectangle(cr, X(w.xmin), Y(w.ymax), (w.xmax - w.xmin) * s, (w.ymax - w.ymin) * s);
  cairo_stroke(cr);
  for (double x : {w.xmin, 0.5 * (w.xmin + w.xmax), w.xmax}) text(cr, X(x), Y(w.ymin) + 18, fmt(x), 11, true);
  for (double y : {w.ymin, 0.5 * (w.ymin + w.ymax), w.ymax}) text(cr, X(w.xmin) - 34, Y(y) + 4, fmt(y), 11);
}

/// The plan's routes: dashed, in the agent's colour, waypoints dotted.
void draw_routes(cairo_t* cr, const plan::Plan& plan, const Frame& f) {
  const auto X = [&](double x) { return f.X(x); };
  const auto Y = [&](double y) { return f.Y(y); };
  for (std::size_t j = 0; j < plan.num_problems(); ++j)
    for (const auto& route : plan.problem(j).routes) {
      const Rgb c = color(route.agent);
      cairo_set_source_rgba(cr, c.r, c.g, c.b, 0.55);
      cairo_set_line_width(cr, 1.0);
      const double dash[] = {5, 4};
      cairo_set_dash(cr, dash, 2, 0);
      cairo_move_to(cr, X(route.start.x), Y(route.start.y));
      for (const Vec2& p : route.waypoints) cairo_line_to(cr, X(p.x), Y(p.y));
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
      for (const Vec2& p : route.waypoints) {
        cairo_arc(cr, X(p.x), Y(p.y), 2.5, 0, 2 * kPi);
        cairo_fill(cr);
      }
    }
}

/// Trajectories, start (circle) and end (square) marks, and each agent's legend line.
void draw_runs(cairo_t* cr, const mission::Mission& m, const RunResult& r, const Frame& f) {
  const auto X = [&](double x) { return f.X(x); };
  const auto Y = [&](double y) { return f.Y(y); };
  const double margin = f.margin, legend = f.legend;
  const int width = f.width;
  std::size_t offset = 0;
  for (std::size_t a = 0; a < m.agents.size(); ++a) {
    const std::size_t stride = m.agents[a].dynamics == mission::Dynamics::Unicycle ? 3 : 2;
    const Rgb c = color(a);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_set_line_width(cr, 1.6);
    bool first = true;
    for (std::size_t k = 0; k < r.samples.size(); k += std::max<std::size_t>(1, r.samples.size() / 4000)) {
      const auto& p = r.samples[k].pose;
      if (first)
        cairo_move_to(cr, X(p[offset]), Y(p[offset + 1]));
      else
        cairo_line_to(cr, X(p[offset]), Y(p[offset + 1]));
      first = false;
    }
    if (!r.samples.empty()) {
      const auto& last = r.samples.back().pose;
      cairo_line_to(cr, X(last[offset]), Y(last[offset + 1]));
    }
    cairo_stroke(cr);
    if (!r.samples.empty()) {
      const auto& p0 = r.samples.front().pose;
      cairo_arc(cr, X(p0[offset]), Y(p0[offset + 1]), 5, 0, 2 * kPi);
      cairo_fill(cr);
      const auto& p1 = r.samples.back().pose;
      cairo_rectangle(cr, X(p1[offset]) - 5, Y(p1[offset + 1]) - 5, 10, 10);
      cairo_fill(cr);
    }
    // Legend.
    const double lx = width - legend + 10, ly = margin + 20 + 22 * static_cast<double>(a);
    cairo_move_to(cr, lx, ly - 4);
    cairo_line_to(cr, lx + 24, ly - 4);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, lx + 30, ly, m.agents[a].name, 13);
    offset += stride;
  }
}

/// The legend's keys: marks, routes and the regions' roles.
void draw_keys(cairo_t* cr, const mission::Mission& m, const Frame& f) {
  const double margin = f.margin, legend = f.legend;
  const int width = f.width;
  cairo_set_source_rgb(cr, 0, 0, 0);
  const double ly = margin + 30 + 22 * static_cast<double>(m.agents.size());
  text(cr, width - legend + 10, ly, "o start, [] end", 11);
  text(cr, width - legend + 10, ly + 18, "- - routes", 11);
  // The regions' roles.
  const struct {
    double r, g, b;
    const char* what;
  } role_keys[] = {{0.17, 0.63, 0.17, "goal"}, {0.84, 0.15, 0.16, "must avoid"}, {0.55, 0.55, 0.55, "free"}};
  for (std::size_t k = 0; k < 3; ++k) {
    const double y = ly + 40 + 18 * static_cast<double>(k);
    cairo_set_source_rgba(cr, role_keys[k].r, role_keys[k].g, role_keys[k].b, 0.5);
    cairo_rectangle(cr, width - legend + 10, y - 10, 14, 12);
    cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, width - legend + 30, y, role_keys[k].what, 11);
  }
}

/// A stall: a red cross where each robot with a goal of the blocked problem stopped.
void draw_stall(cairo_t* cr, const mission::Mission& m, const plan::Plan& plan, const RunResult& r, const Frame& f) {
  const auto X = [&](double x) { return f.X(x); };
  const auto Y = [&](double y) { return f.Y(y); };
  if (r.stop_reason == run::StopReason::kStalled && !r.samples.empty()) {
    const auto& last = r.samples.back();
    const auto& problem = plan.problem(last.problem);
    std::size_t at = 0;
    cairo_set_source_rgb(cr, 0.85, 0, 0);
    cairo_set_line_width(cr, 2.5);
    for (std::size_t a = 0; a < m.agents.size(); ++a) {
      bool has_goal = false;
      for (const auto& l : problem.goal.literals())
        has_goal = has_goal || m.propositions[l.proposition].agent == static_cast<int>(a);
      if (has_goal) {
        const double x = X(last.pose[at]), y = Y(last.pose[at + 1]);
        cairo_move_to(cr, x - 9, y - 9);
        cairo_line_to(cr, x + 9, y + 9);
        cairo_move_to(cr, x - 9, y + 9);
        cairo_line_to(cr, x + 9, y - 9);
        cairo_stroke(cr);
        text(cr, x + 11, y - 11, "stalled (R" + std::to_string(last.problem + 1) + ", " + fmt(last.t) + " s)", 11);
      }
      at += m.agents[a].dynamics == mission::Dynamics::Unicycle ? 3 : 2;
    }
  }
}

// Fig. 1.
void draw_trajectories(cairo_t* cr, const mission::Mission& m, const plan::Plan& plan, const RunResult& r, int width,
                       int height) {
  const Frame f = trajectory_frame(m, width, height);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  draw_regions(cr, m, plan, r, f);
  draw_frame(cr, f);
  draw_routes(cr, plan, f);
  draw_runs(cr, m, r, f);
  draw_keys(cr, m, f);
  draw_stall(cr, m, plan, r, f);
}

/// Fig. 2's time axis and panels.
struct BarrierFrame {
  double left = 70, right = 160, top = 30, gap = 50, panel = 0;
  double t0 = 0, t1 = 1;
  int width = 0, height = 0;
  double stalled_at = -1;  ///< where the run stalled (< 0: it did not)
  double T(double t) const { return left + (t - t0) / (t1 - t0) * (width - left - right); }
};

/// The propositions that are some problem's goal, and the global constraints.
std::vector<std::size_t> plotted_propositions(const mission::Mission& m, const plan::Plan& plan) {
  std::vector<std::size_t> goals;
  for (std::size_t i = 0; i < m.propositions.size(); ++i) {
    bool goal = !m.propositions[i].is_region();
    for (std::size_t j = 0; j < plan.num_problems(); ++j)
      goal = goal || plan.problem(j).goal.requires_true(static_cast<std::uint32_t>(i));
    if (goal) goals.push_back(i);
  }
  return goals;
}

double first_stall(const RunResult& r) {
  double stalled_at = -1;
  for (const auto& smp : r.samples)
    if (smp.status == rt::StepStatus::kStalled) {
      stalled_at = smp.t;
      break;
    }
  return stalled_at;
}

/// One panel on a signed log scale from lo to hi: frame, ticks, the zero line,
/// problem switches and the stall, then `curves` with the panel's y scale.
void draw_panel(cairo_t* cr, const BarrierFrame& f, const RunResult& r, double y0, double lo, double hi,
                const std::string& title, const std::function<void(std::function<double(double)>)>& curves) {
  const double left = f.left, right = f.right, panel = f.panel, t0 = f.t0, t1 = f.t1, stalled_at = f.stalled_at;
  const int width = f.width;
  const auto T = [&](double t) { return f.T(t); };
  const double slo = symlog(lo), shi = symlog(hi);
  auto Y = [&](double v) { return y0 + (shi - symlog(std::clamp(v, lo, hi))) / (shi - slo) * panel; };
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, left, y0, width - left - right, panel);
  cairo_stroke(cr);
  text(cr, left, y0 - 8, title, 13);
  text(cr, left - 50, Y(lo) + 4, fmt(lo), 11);
  text(cr, left - 50, Y(hi) + 4, fmt(hi), 11);
  for (double v : {-100.0, -10.0, -1.0, 0.0, 1.0})  // decades, unless they crowd the ends
    if (v > lo && v < hi && std::abs(Y(v) - Y(lo)) > 14 && std::abs(Y(v) - Y(hi)) > 14)
      text(cr, left - 50, Y(v) + 4, fmt(v), 11);
  for (double t : {t0, 0.25 * t1, 0.5 * t1, 0.75 * t1, t1}) text(cr, T(t), y0 + panel + 14, fmt(t), 10, true);
  cairo_set_dash(cr, (const double[]){2, 3}, 2, 0);
  cairo_move_to(cr, left, Y(0));
  cairo_line_to(cr, width - right, Y(0));
  cairo_stroke(cr);
  // Problem switches.
  cairo_set_source_rgba(cr, 0.4, 0.4, 0.4, 0.8);
  for (const auto& pr : r.problems)
    if (pr.start > 0) {
      cairo_move_to(cr, T(pr.start), y0);
      cairo_line_to(cr, T(pr.start), y0 + panel);
      cairo_stroke(cr);
    }
  cairo_set_dash(cr, nullptr, 0, 0);
  if (stalled_at >= 0) {
    cairo_set_source_rgb(cr, 0.85, 0, 0);
    cairo_set_line_width(cr, 2);
    cairo_move_to(cr, T(stalled_at), y0);
    cairo_line_to(cr, T(stalled_at), y0 + panel);
    cairo_stroke(cr);
    text(cr, T(stalled_at) + 4, y0 + 14, "stalled (" + fmt(stalled_at) + " s)", 11);
    cairo_set_line_width(cr, 1);
  }
  curves(Y);
}

/// h of each plotted proposition over time, constraints dashed, with its legend.
void draw_goal_curves(cairo_t* cr, const mission::Mission& m, const RunResult& r, const BarrierFrame& f,
                      const std::vector<std::size_t>& goals, std::size_t step, const std::function<double(double)>& Y) {
  const double top = f.top, right = f.right;
  const int width = f.width;
  const auto T = [&](double t) { return f.T(t); };
  for (std::size_t g = 0; g < goals.size(); ++g) {
    const Rgb c = color(g);
    const bool constraint = !m.propositions[goals[g]].is_region();
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_set_line_width(cr, constraint ? 2.0 : 1.4);
    const double dash[] = {6, 3};
    cairo_set_dash(cr, dash, constraint ? 2 : 0, 0);
    for (std::size_t k = 0; k < r.samples.size(); k += step) {
      const double x = T(r.samples[k].t), y = Y(r.samples[k].h[goals[g]]);
      if (k == 0)
        cairo_move_to(cr, x, y);
      else
        cairo_line_to(cr, x, y);
    }
    cairo_stroke(cr);
    const double ly = top + 14 + 18 * static_cast<double>(g);
    cairo_move_to(cr, width - right + 10, ly - 4);
    cairo_line_to(cr, width - right + 30, ly - 4);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, width - right + 36, ly, "h " + m.propositions[goals[g]].name, 11);
  }
}

/// Σα·h over the active problem's goals at each sample.
std::vector<double> composite_progress(const mission::Mission& m, const plan::Plan& plan, const RunResult& r) {
  std::vector<double> progress(r.samples.size(), 0);
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const auto& p = plan.problem(r.samples[k].problem);
    double sum = 0;
    for (const plan::Literal& l : p.goal.literals())
      sum += m.params.alpha *
             (l.positive ? r.samples[k].h[l.proposition] : -r.samples[k].h[l.proposition] - m.params.epsilon);
    progress[k] = sum;
  }
  return progress;
}

// Fig. 2.
void draw_barriers(cairo_t* cr, const mission::Mission& m, const plan::Plan& plan, const RunResult& r, int width,
                   int height) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  if (r.samples.empty()) return;
  const std::vector<std::size_t> goals = plotted_propositions(m, plan);
  BarrierFrame f;
  f.width = width;
  f.height = height;
  f.stalled_at = first_stall(r);
  f.t1 = std::max(r.samples.back().t, 1e-9);
  f.panel = (height - f.top - f.gap - 40) / 2;
  const std::size_t step = std::max<std::size_t>(1, r.samples.size() / 3000);
  // Top: h of each goal function, on a signed log scale.
  double hlo = -1;
  for (const auto& smp : r.samples)
    for (std::size_t g : goals) hlo = std::min(hlo, smp.h[g]);
  double hhi = 1.2;
  for (const auto& smp : r.samples)
    for (std::size_t g : goals) hhi = std::max(hhi, smp.h[g]);
  draw_panel(cr, f, r, f.top, hlo, hhi, "goal functions and constraints h(x(t)) (signed log scale; constraints dashed)",
             [&](std::function<double(double)> Y) { draw_goal_curves(cr, m, r, f, goals, step, Y); });
  // Bottom: composite progress Σα·h over the active problem's goals.
  const std::vector<double> progress = composite_progress(m, plan, r);
  double lo = 0, hi = 0;
  for (double v : progress) lo = std::min(lo, v), hi = std::max(hi, v);
  const auto T = [&](double t) { return f.T(t); };
  draw_panel(cr, f, r, f.top + f.panel + f.gap, std::min(lo, -1.0), std::max(hi, 0.5),
             "composite progress: sum of alpha * h over the active goals (signed log scale)",
             [&](std::function<double(double)> Y) {
               cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
               cairo_set_line_width(cr, 1.4);
               for (std::size_t k = 0; k < r.samples.size(); k += step) {
                 const double x = T(r.samples[k].t), y = Y(progress[k]);
                 if (k == 0 || r.samples[k].problem != r.samples[k - step].problem)
                   cairo_move_to(cr, x, y);
                 else
                   cairo_line_to(cr, x, y);
               }
               cairo_stroke(cr);
             });
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, (f.left + width - f.right) / 2, height - 12, "time (s); dashed verticals: problem switches", 12, true);
}

}  // namespace

std::vector<std::string> write_figures(const mission::Mission& m, const plan::Plan& plan, const RunResult& r,
                                       const std::string& prefix, Diagnostics& diagnostics) {
  std::vector<std::string> files;
  const int w1 = 760, h1 = 500, w2 = 900, h2 = 620;
  if (!render(
          prefix + "_trajectories", w1, h1, [&](cairo_t* cr) { draw_trajectories(cr, m, plan, r, w1, h1); }, files,
          diagnostics))
    return {};
  if (!render(
          prefix + "_barriers", w2, h2, [&](cairo_t* cr) { draw_barriers(cr, m, plan, r, w2, h2); }, files,
          diagnostics))
    return {};
  return files;
}

}  // namespace ltl2cbf::figures

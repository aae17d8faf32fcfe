#include "viewer_page.hpp"

namespace ltl2cbf::view {

// Everything inline: the page works offline and can be sent as one file.
const char* const kViewerPage = R"PAGE(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>@TITLE@ — ltl2cbf plan</title>
<style>
body { font: 14px/1.4 system-ui, sans-serif; margin: 16px; color: #222; background: #fff; }
h1 { font-size: 20px; margin: 0 0 4px; } h2 { font-size: 16px; margin: 18px 0 6px; }
code, .formula { font-family: ui-monospace, monospace; }
.formula { background: #f4f4f4; padding: 6px 8px; border-radius: 4px; white-space: pre-wrap; }
#top { display: flex; gap: 24px; flex-wrap: wrap; align-items: flex-start; }
#workspace svg { border: 1px solid #999; background: #fcfcfc; }
.region[data-role="goal"] { fill: #2ca02c; fill-opacity: 0.35; stroke: #1b6e1b; stroke-width: 0.01; }
.region[data-role="avoid"] { fill: url(#hatch); stroke: #b22222; stroke-width: 0.012; }
.region[data-role="free"] { fill: #9e9e9e; fill-opacity: 0.18; stroke: #777; stroke-width: 0.008; stroke-dasharray: 0.03 0.02; }
.region-label { font-size: 0.09px; fill: #333; paint-order: stroke; stroke: #fff; stroke-width: 0.02px; }
.route { fill: none; stroke-width: 0.012; stroke-dasharray: 0.04 0.025; opacity: 0.8; }
.trajectory { fill: none; stroke-width: 0.01; opacity: 0.7; }
.robot .body { fill-opacity: 0.45; stroke: #000; stroke-width: 0.006; }
.robot .point { stroke: #000; stroke-width: 0.004; }
.robot-label { font-size: 0.08px; paint-order: stroke; stroke: #fff; stroke-width: 0.02px; }
#legend span { display: inline-block; margin-right: 14px; }
.swatch { display: inline-block; width: 12px; height: 12px; vertical-align: middle; margin-right: 4px; border: 1px solid #555; }
table { border-collapse: collapse; } td, th { border: 1px solid #ccc; padding: 3px 6px; vertical-align: top; text-align: left; }
tr.problem.active { background: #fff4c2; } tr.problem:hover { background: #eef5ff; }
.lit { font-family: ui-monospace, monospace; margin-right: 6px; white-space: nowrap; }
.line { color: #888; font-size: 11px; }
#controls { margin: 8px 0; display: flex; gap: 10px; align-items: center; }
#time { width: 480px; }
.automaton { display: inline-block; border: 1px solid #ddd; margin: 4px; padding: 4px; max-width: 100%; overflow: auto; vertical-align: top; }
.automaton svg { max-width: 640px; height: auto; }
.automaton g.edge.linked path { stroke: #ff7f0e; stroke-width: 5; }
.automaton g.edge.linked text { fill: #c25400; font-weight: bold; }
.note { color: #666; }
.event { stroke: #000; stroke-width: 1; }
.event[data-status="stalled"] { fill: #d62728; } .event[data-status="reach_relaxed"] { fill: #ff7f0e; }
.event[data-status="safety_relaxed"], .event[data-status="safety_infeasible"], .event[data-status="invalid_input"] { fill: #9467bd; }
.cursor { stroke: #000; stroke-width: 1; stroke-dasharray: 3 2; }
.replan { stroke: #000; stroke-width: 2; } .replan[data-ok="false"] { stroke: #d62728; }
#replans li[data-ok="false"] { color: #a00; }
.axis { stroke: #555; stroke-width: 1; } .zero { stroke: #999; stroke-width: 1; stroke-dasharray: 4 3; }
.tick { font-size: 10px; fill: #555; }
</style>
</head>
<body>
<h1 id="title"></h1>
<div class="formula" id="formula"></div>
<div id="top">
  <div>
    <h2>Workspace</h2>
    <div id="workspace"></div>
    <div id="legend"></div>
    <div id="controls"></div>
  </div>
  <div style="flex: 1; min-width: 420px;">
    <h2>Problems R(Σ<sub>j</sub>, Γ<sub>j</sub>)</h2>
    <div id="problems"></div>
  </div>
</div>
<div id="runplots"></div>
<h2>Automata (the chosen lasso in bold red)</h2>
<div id="automata"></div>
<script type="application/json" id="data">@DATA@</script>
<script>
"use strict";
(function () {
  const D = JSON.parse(document.getElementById("data").textContent);
  const NS = "http://www.w3.org/2000/svg";
  const palette = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"];
  const color = (i) => palette[i % palette.length];
  function el(name, attrs, parent, ns) {
    const e = ns === false ? document.createElement(name) : document.createElementNS(NS, name);
    for (const k in attrs || {}) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  }
  function html(name, attrs, parent, text) {
    const e = el(name, attrs, parent, false);
    if (text !== undefined) e.textContent = text;
    return e;
  }
  const [xmin, xmax, ymin, ymax] = D.mission.workspace;
  const width = xmax - xmin, height = ymax - ymin;
  document.getElementById("title").textContent = "Mission " + D.mission.name;
  document.getElementById("formula").textContent = D.mission.formula +
      (D.mission.formula_line ? "    (line " + D.mission.formula_line + ")" : "");

  // --- Workspace: y up, in metres.
  const pixels = Math.min(640 / width, 460 / height);
  const ws = el("svg", {viewBox: [xmin, -ymax, width, height].join(" "), width: width * pixels, height: height * pixels});
  document.getElementById("workspace").appendChild(ws);
  const defs = el("defs", {}, ws);
  const hatch = el("pattern", {id: "hatch", patternUnits: "userSpaceOnUse", width: 0.05, height: 0.05,
                               patternTransform: "rotate(45)"}, defs);
  el("rect", {width: 0.05, height: 0.05, fill: "#d62728", "fill-opacity": 0.15}, hatch);
  el("line", {x1: 0, y1: 0, x2: 0, y2: 0.05, stroke: "#b22222", "stroke-width": 0.012}, hatch);
  el("rect", {x: xmin, y: -ymax, width: width, height: height, fill: "none", stroke: "#444", "stroke-width": 0.01}, ws);
  const P = (p) => p[0] + "," + (-p[1]);
  const regionLayer = el("g", {id: "regions"}, ws);
  const labels = [];
  for (const r of D.regions) {
    if (!r.outline.length) continue;
    const path = el("path", {class: "region", "data-role": r.role, "data-name": r.name,
                             d: "M" + r.outline.map(P).join("L") + "Z"}, regionLayer);
    el("title", {}, path).textContent = r.name + " (" + r.role + (r.line ? ", line " + r.line : "") + ")";
    let cx = 0, cy = 0;
    for (const p of r.outline) { cx += p[0]; cy += p[1]; }
    labels.push({text: r.name, x: cx / r.outline.length, y: cy / r.outline.length});
  }
  const routeLayer = el("g", {id: "routes"}, ws);
  D.problems.forEach((p, j) => {
    for (const r of p.routes)
      el("polyline", {class: "route", "data-problem": j, stroke: color(r.agent), points: r.points.map(P).join(" ")}, routeLayer);
  });
  const trajectoryLayer = el("g", {id: "trajectories"}, ws);
  const robotLayer = el("g", {id: "robots"}, ws);
  const markerRadius = 0.012 * Math.max(width, height);
  const robots = D.agents.map((a, i) => {
    const g = el("g", {class: "robot", "data-name": a.name}, robotLayer);
    const body = el("circle", {class: "body", r: Math.max(a.radius, markerRadius), fill: color(i)}, g);
    const point = el("circle", {class: "point", r: markerRadius * 0.45, fill: color(i)}, g);
    const label = el("text", {class: "robot-label", fill: color(i)}, g);
    label.textContent = a.name;
    return {a, g, body, point, label};
  });
  // Labels clear of the robots' start marks: nudged up when one is near.
  const regionLabels = el("g", {id: "region-labels"}, ws);
  for (const l of labels) {
    let y = l.y;
    for (const a of D.agents)
      if (Math.hypot(a.start[0] - l.x, a.start[1] - y) < 4 * markerRadius) y += 5 * markerRadius;
    const t = el("text", {class: "region-label", x: l.x, y: -y, "text-anchor": "middle"}, regionLabels);
    t.textContent = l.text;
  }
  function place(i, pose) {
    const {a, body, point, label} = robots[i];
    const x = pose[0], y = pose[1], th = a.unicycle ? pose[2] : 0;
    const bx = x + a.body_offset * Math.cos(th), by = y + a.body_offset * Math.sin(th);
    const px = x + a.projection * Math.cos(th), py = y + a.projection * Math.sin(th);
    body.setAttribute("cx", bx); body.setAttribute("cy", -by);
    point.setAttribute("cx", px); point.setAttribute("cy", -py);
    label.setAttribute("x", bx + Math.max(a.radius, markerRadius) * 1.2); label.setAttribute("y", -by);
  }
  D.agents.forEach((a, i) => place(i, [a.start[0], a.start[1], a.heading]));
  const legend = document.getElementById("legend");
  for (const [role, text] of [["goal", "goal (some Γ enters it)"], ["avoid", "must avoid (some Σ keeps out)"], ["free", "free"]]) {
    const s = html("span", {}, legend);
    const sw = html("span", {class: "swatch"}, s);
    sw.style.background = role === "goal" ? "rgba(44,160,44,0.35)" : role === "avoid" ? "repeating-linear-gradient(45deg,#f3c9c9,#f3c9c9 3px,#b22222 3px,#b22222 4px)" : "rgba(158,158,158,0.18)";
    s.appendChild(document.createTextNode(text));
  }

  // --- Problems.
  const table = html("table", {}, document.getElementById("problems"));
  const head = html("tr", {}, table);
  for (const h of ["", "phase", "goal Γ (mission line)", "safe Σ (mission line)", "bound (s)", "shortest (s)"]) html("th", {}, head, h);
  const rows = D.problems.map((p, j) => {
    const tr = html("tr", {class: "problem", "data-problem": j}, table);
    html("td", {}, tr, "R" + (j + 1));
    html("td", {}, tr, p.phase);
    for (const list of [p.goal, p.safe]) {
      const td = html("td", {}, tr);
      if (!list.length) td.textContent = "—";
      for (const l of list) {
        const s = html("span", {class: "lit"}, td, l.literal);
        if (l.line) html("span", {class: "line"}, s, " :" + l.line);
      }
    }
    html("td", {}, tr, p.bound === null ? "—" : p.bound.toFixed(1));
    html("td", {}, tr, p.shortest.toFixed(1));
    tr.addEventListener("mouseenter", () => { highlightRoutes(j); linkEdges(j); });
    tr.addEventListener("mouseleave", () => { highlightRoutes(-1); linkEdges(-1); });
    return tr;
  });
  function highlightRoutes(j) {
    for (const r of routeLayer.children) r.style.opacity = j < 0 || +r.dataset.problem === j ? "" : "0.15";
  }

  // --- Automata: hovering a problem lights up the lasso edges that read its target letter.
  const automata = document.getElementById("automata");
  const boxes = D.automata.map((a, k) => {
    const box = html("div", {class: "automaton", "data-states": a.states, "data-edges": a.edges}, automata);
    if (D.automata.length > 1) html("div", {class: "note"}, box, "part " + (k + 1) + " of " + D.automata.length);
    if (a.svg) box.insertAdjacentHTML("beforeend", a.svg);
    else html("div", {class: "note"}, box, a.states + " states, " + a.edges + " edges: too large to draw here (ltl2cbf compile --dot)");
    return box;
  });
  function linkEdges(j) {
    D.automata.forEach((a, k) => {
      const wanted = new Set(j < 0 ? [] : a.problem_edges[j].map(([s, t]) => s + "->" + t));
      for (const g of boxes[k].querySelectorAll("g.edge")) {
        const title = g.querySelector("title");
        g.classList.toggle("linked", !!title && wanted.has(title.textContent.trim()));
      }
    });
  }

  // --- A run: slider, play, timeline, barrier values.
  const run = D.run;
  let frame = 0;
  if (run) {
    const controls = document.getElementById("controls");
    const play = html("button", {id: "play"}, controls, "▶ play");
    const slider = html("input", {id: "time", type: "range", min: 0, max: run.t.length - 1, value: 0, step: 1}, controls);
    const clock = html("span", {id: "clock"}, controls);
    // Trajectories of the controlled points.
    robots.forEach(({a}, i) => {
      const pts = run.poses.map((q) => {
        const k = i * 2 + D.agents.slice(0, i).filter((b) => b.unicycle).length;
        const th = a.unicycle ? q[k + 2] : 0;
        return [q[k] + a.projection * Math.cos(th), q[k + 1] + a.projection * Math.sin(th)];
      });
      el("polyline", {class: "trajectory", stroke: color(i), points: pts.map(P).join(" ")}, trajectoryLayer);
    });
    const plots = document.getElementById("runplots");
    html("h2", {}, plots, "Run: " + run.steps + " steps, " + run.end.toFixed(2) + " s");
    const W = 900, left = 60, right = 20;
    const tx = (t) => left + (W - left - right) * t / Math.max(run.end, 1e-9);
    // Timeline of problem switches; a plan made while running numbers its
    // problems afresh ("R1 of plan 1"), and each replan is a mark on it.
    const name = (problem, plan) => "R" + (problem + 1) + (plan ? " of plan " + plan : "");
    const tl = el("svg", {id: "timeline", width: W, height: 46});
    plots.appendChild(tl);
    run.switches.forEach((s, k) => {
      const end = k + 1 < run.switches.length ? run.switches[k + 1].t : run.end;
      const rect = el("rect", {class: "phase", "data-problem": s.problem, "data-plan": s.plan, x: tx(s.t), y: 4, height: 22,
                               width: Math.max(tx(end) - tx(s.t), 0.5), fill: color(s.problem), "fill-opacity": s.plan ? 0.3 : 0.55}, tl);
      el("title", {}, rect).textContent = name(s.problem, s.plan) + " from " + s.t.toFixed(2) + " s";
      if (tx(end) - tx(s.t) > 22) {
        const t = el("text", {class: "tick", x: tx(s.t) + 3, y: 19}, tl);
        t.textContent = "R" + (s.problem + 1) + (s.plan ? "′".repeat(Math.min(s.plan, 3)) : "");
      }
    });
    el("text", {class: "tick", x: 4, y: 19}, tl).textContent = "problem";
    const describe = (r) => r.t.toFixed(2) + " s, " + r.event + ": " +
        (r.ok ? "replanned in " + r.milliseconds.toFixed(1) + " ms, " + r.from + " ⇒ " + r.to : "no plan from here (the team holds), " + r.from);
    for (const r of run.replans) {
      const mark = el("line", {class: "replan", "data-ok": r.ok, x1: tx(r.t), x2: tx(r.t), y1: 0, y2: 30}, tl);
      el("title", {}, mark).textContent = describe(r);
    }
    if (run.replans.length) {
      html("div", {class: "note"}, plots, "replans (marks on the timeline): the lasso before ⇒ the lasso after, by the problems' goals");
      const list = html("ol", {id: "replans"}, plots);
      for (const r of run.replans) html("li", {"data-ok": r.ok}, list, describe(r));
    }
    // Barrier values of every proposition (goals, safety literals, constraints).
    const H = 300, top = 10, bottom = 30;
    let lo = 0, hi = 0;
    for (const row of run.h) for (const v of row) { if (v !== null && isFinite(v)) { lo = Math.min(lo, v); hi = Math.max(hi, v); } }
    lo = Math.max(lo, -Math.max(4 * Math.abs(hi), 1));
    if (hi - lo < 1e-9) hi = lo + 1;
    const ty = (v) => top + (H - top - bottom) * (hi - Math.min(Math.max(v, lo), hi)) / (hi - lo);
    const bp = el("svg", {id: "barriers", width: W, height: H});
    plots.appendChild(bp);
    el("line", {class: "axis", x1: left, x2: left, y1: top, y2: H - bottom}, bp);
    el("line", {class: "axis", x1: left, x2: W - right, y1: H - bottom, y2: H - bottom}, bp);
    el("line", {class: "zero", x1: left, x2: W - right, y1: ty(0), y2: ty(0)}, bp);
    for (const v of [lo, 0, hi]) el("text", {class: "tick", x: 4, y: ty(v) + 4}, bp).textContent = v.toPrecision(3);
    for (let k = 0; k <= 4; ++k) {
      const t = run.end * k / 4;
      el("text", {class: "tick", x: tx(t) - 10, y: H - 12}, bp).textContent = t.toFixed(1) + " s";
    }
    D.propositions.forEach((p, i) => {
      const line = el("polyline", {class: "h", "data-proposition": p.name, fill: "none", stroke: color(i),
                                   "stroke-width": p.region ? 1.3 : 2.2, "stroke-dasharray": p.region ? "" : "6 3",
                                   points: run.h.map((row, f) => tx(run.t[f]) + "," + ty(row[i] === null ? lo : row[i])).join(" ")}, bp);
      el("title", {}, line).textContent = "h_" + p.name;
    });
    for (const e of run.events) {
      const c = el("circle", {class: "event", "data-status": e.status, cx: tx(e.t), cy: ty(0), r: 5}, bp);
      el("title", {}, c).textContent = e.status + " at " + e.t.toFixed(2) + " s (R" + (e.problem + 1) + ")";
    }
    const hl = html("div", {id: "h-legend"}, plots);
    D.propositions.forEach((p, i) => {
      const s = html("span", {class: "lit"}, hl);
      const sw = html("span", {class: "swatch"}, s);
      sw.style.background = color(i);
      s.appendChild(document.createTextNode("h_" + p.name + (p.region ? "" : " (constraint)")));
    });
    if (run.events.length) html("div", {class: "note"}, hl, run.events.length + " status events marked on the zero line (red: stalled, orange: reach relaxed, purple: safety relaxed)");
    const cursors = [el("line", {class: "cursor", y1: 0, y2: 46}, tl), el("line", {class: "cursor", y1: top, y2: H - bottom}, bp)];
    function show(f) {
      frame = Math.max(0, Math.min(run.t.length - 1, f | 0));
      const q = run.poses[frame];
      let k = 0;
      robots.forEach(({a}, i) => {
        place(i, a.unicycle ? [q[k], q[k + 1], q[k + 2]] : [q[k], q[k + 1]]);
        k += a.unicycle ? 3 : 2;
      });
      for (const c of cursors) { c.setAttribute("x1", tx(run.t[frame])); c.setAttribute("x2", tx(run.t[frame])); }
      rows.forEach((r, j) => r.classList.toggle("active", run.plan[frame] === 0 && j === run.problem[frame]));
      slider.value = frame;
      clock.textContent = run.t[frame].toFixed(2) + " s, " + name(run.problem[frame], run.plan[frame]) + ", " + run.status[frame];
      document.body.dataset.frame = frame;
    }
    slider.addEventListener("input", () => show(+slider.value));
    let timer = null;
    play.addEventListener("click", () => {
      if (timer) { clearInterval(timer); timer = null; play.textContent = "▶ play"; return; }
      if (frame >= run.t.length - 1) show(0);
      play.textContent = "❚❚ pause";
      const per = Math.max(1, Math.round(run.t.length / 600));  // the whole run in about 20 s
      timer = setInterval(() => {
        if (frame >= run.t.length - 1) { clearInterval(timer); timer = null; play.textContent = "▶ play"; return; }
        show(frame + per);
      }, 33);
    });
    // "#frame=K" opens at frame K through the slider's own handler; "#play"
    // presses play (for sharing a moment of a run, and for the browser tests).
    show(0);
    const m = /frame=(\d+)/.exec(location.hash);
    if (m) {
      slider.value = m[1];
      slider.dispatchEvent(new Event("input"));
    }
    if (/play/.test(location.hash)) play.click();
  } else {
    html("div", {class: "note"}, document.getElementById("controls"), "No run: ltl2cbf view plan.json --run run.csv (from ltl2cbf simulate --csv) animates one.");
  }
  const pm = /problem=(\d+)/.exec(location.hash);
  if (pm && +pm[1] < rows.length) { highlightRoutes(+pm[1]); linkEdges(+pm[1]); }
  document.body.dataset.regions = D.regions.length;
  document.body.dataset.robots = D.agents.length;
  document.body.dataset.rendered = "yes";
})();
</script>
</body>
</html>
)PAGE";

}  // namespace ltl2cbf::view

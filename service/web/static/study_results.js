// A study's results as elements, for its own page and for two studies side by
// side: the table over the beds with each mean's interval, the comparisons with
// their verdicts, a sweep's fitted slopes, and the charts the server draws.
import * as api from "./api.js";
import { el, num } from "./dom.js";
import { metric_label } from "./metrics.js";

const kCharts = [
  ["trajectory", "Trajectory of every run"], ["lateral_force", "Lateral snow force of every run"],
  ["attack_angle", "Attack angle of every run"], ["metrics", "Each board's mean with its interval"],
];

function level_of(view) { return Math.round(100 * (view.interval_level ?? 0.95)); }

function interval_text(ci, digits = 3) {
  return ci?.[0] === null || ci?.[0] === undefined ? "–" : `[${num(ci[0], digits)}, ${num(ci[1], digits)}]`;
}

/// The boards' metrics over the beds: {note, head, rows} for a <table>.
export function stats_table(view) {
  const rows = view.table || [];
  const metrics = rows.length ? Object.keys(rows[0]).filter((k) => rows[0][k] && typeof rows[0][k] === "object" && "mean" in rows[0][k]) : [];
  const note = `Each cell: the mean over the beds, with its ${level_of(view)} % interval below. ` +
    (view.complete ? "" : "Runs still going: the table grows as they finish.");
  const head = el("tr", {}, el("th", { scope: "col" }, "board"), ...metrics.map((m) => el("th", { scope: "col" }, metric_label(m))));
  const body = rows.map((r) => el("tr", {}, el("th", { scope: "row" }, r.board), ...metrics.map((m) => {
    const s = r[m];
    const ci = s.ci95 || s.interval || [];
    return el("td", {}, el("span", { class: "mean" }, num(s.mean)),
      el("span", { class: "ci" }, ci[0] === null || ci[0] === undefined ? `n = ${s.n}` : interval_text(ci)));
  })));
  return { note, parts: [el("caption", { class: "sr-only" }, "Each board's metrics over the beds"), el("thead", {}, head), el("tbody", {}, ...body)] };
}

/// Board a against board b on each metric: {note, parts} for a <table>.
export function comparisons_table(view) {
  const list = view.comparisons || [];
  const level = level_of(view);
  const note = list.length
    ? `a − b on the same beds, with the difference's ${level} % interval; the verdict says whether it clears the study's margin.`
    : "No comparison yet: it needs two boards with results.";
  const head = el("tr", {}, ...["a − b", "metric", "difference", `${level} % interval`, "verdict", "beds", "beds needed"]
    .map((h) => el("th", { scope: "col" }, h)));
  const rows = list.map((c) => el("tr", {},
    el("th", { scope: "row" }, `${c.a} − ${c.b}`), el("td", {}, metric_label(c.metric)), el("td", {}, num(c.difference)),
    el("td", {}, interval_text(c.ci95 || c.interval)),
    el("td", {}, el("span", { class: `verdict ${c.verdict}` }, c.verdict)),
    el("td", {}, String(c.n ?? "–")), el("td", {}, c.members === null || c.members === undefined ? "–" : String(c.members))));
  return { note, parts: [el("caption", { class: "sr-only" }, "Paired comparisons of the boards"), el("thead", {}, head), el("tbody", {}, ...rows)] };
}

/// A sweep's response of each metric: the fitted slope with its interval; nothing without a sweep.
export function sweep_table(view) {
  const sweep = view.sweep;
  if (!sweep || !sweep.metrics) return null;
  const x = sweep.fit === "inverse" ? `1/${sweep.field}` : sweep.field;
  const head = el("tr", {}, ...["metric", `slope against ${x}`, `${level_of(view)} % interval`, "R²", "points"]
    .map((h) => el("th", { scope: "col" }, h)));
  const rows = Object.entries(sweep.metrics).map(([key, m]) => el("tr", {},
    el("th", { scope: "row" }, metric_label(key)), el("td", {}, num(m.slope)), el("td", {}, interval_text(m.slope_ci95)),
    el("td", {}, num(m.r_squared, 3)), el("td", {}, String(m.n ?? "–"))));
  return {
    note: `The boards sweep ${sweep.field}; each metric's mean over the beds is fitted by a line against ${x}.`,
    parts: [el("caption", { class: "sr-only" }, "The sweep's fitted slopes"), el("thead", {}, head), el("tbody", {}, ...rows)],
  };
}

/// The charts of a study, the sweep's among them when it has one: figures
/// filled as each PNG arrives (fetched, so one the server cannot draw becomes a line of text).
export function chart_figures(view) {
  const charts = view.sweep ? [["sweep", `Response to ${view.sweep.field}: each mean with its interval, and the fit`], ...kCharts] : kCharts;
  return charts.map(([name, caption]) => {
    const pending = el("p", { class: "pending" }, "Drawing…");
    const fig = el("figure", { "aria-busy": "true", "data-chart": name }, pending, el("figcaption", {}, caption));
    api.blob(`/v1/studies/${view.id}/charts/${name}.png`).then((b) => {
      pending.replaceWith(el("img", { src: URL.createObjectURL(b), alt: caption }));
    }).catch((err) => pending.replaceWith(el("p", { class: "hint" }, `Not available: ${err.message}`)))
      .finally(() => fig.removeAttribute("aria-busy"));
    return fig;
  });
}

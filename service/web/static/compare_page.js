// Two studies side by side (#/compare/{a}/{b}): each one's table over the
// beds, its comparisons, its sweep and its charts, in two columns, one above
// the other on a narrow screen.
import * as api from "./api.js";
import { el } from "./dom.js";
import { chart_figures, comparisons_table, stats_table, sweep_table } from "./study_results.js";

function table_block(title, table, kind) {
  return [el("h4", {}, title), el("p", { class: "hint" }, table.note),
    el("div", { class: "scroll" }, el("table", { class: `data ${kind}` }, ...table.parts))];
}

function column_parts(view) {
  const parts = [
    el("h3", {}, el("a", { href: `#/studies/${view.id}` }, `Study ${view.id}: ${view.name}`)),
    el("p", { class: "study-status" }, el("span", { class: `badge ${view.status}` }, view.status),
      ` ${view.succeeded} of ${view.runs.length} runs succeeded, ${view.bed_count} bed${view.bed_count === 1 ? "" : "s"} a board`),
  ];
  if (!view.succeeded) return [...parts, el("p", { class: "hint" }, "No result yet.")];
  parts.push(...table_block("Boards over the beds", stats_table(view), "stats"));
  parts.push(...table_block("Comparisons", comparisons_table(view), "comparisons"));
  const sweep = sweep_table(view);
  if (sweep) parts.push(...table_block("Sweep", sweep, "sweep"));
  parts.push(el("h4", {}, "Charts"), el("div", { class: "charts single" }, ...chart_figures(view)));
  return parts;
}

export class ComparePage {
  constructor() { this.opened = 0; }

  async open(a, b) {
    const opened = ++this.opened;
    const ids = [a, b];
    const columns = ids.map((id) => el("article", { class: "study-column", "data-study": String(id), "aria-busy": "true" },
      el("h3", {}, `Study ${id}`), el("p", { class: "hint" }, "Loading…")));
    document.getElementById("compare-title").textContent = `Studies ${a} and ${b} side by side`;
    document.getElementById("compare-columns").replaceChildren(...columns);
    await Promise.all(ids.map(async (id, i) => {
      let parts;
      try {
        parts = column_parts(await api.json("GET", `/v1/studies/${id}`));
      } catch (err) {
        parts = [el("h3", {}, `Study ${id}`),
          el("p", { class: "field-error" }, err.status === 404 ? `Study ${id} does not exist.` : err.message)];
      }
      if (opened !== this.opened) return;
      columns[i].replaceChildren(...parts);
      columns[i].removeAttribute("aria-busy");
    }));
  }
}

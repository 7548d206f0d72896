// Two studies side by side (#/compare/{a}/{b}): each one's table over the
// beds, its comparisons, its sweep and its charts, in two columns, one above
// the other on a narrow screen; a study still running is followed as on its
// own page (study_follow.js) and its column redrawn as its runs succeed.
import { duration_text, el } from "./dom.js";
import { StudyFollower } from "./study_follow.js";
import { chart_figures, comparisons_table, stats_table, sweep_table } from "./study_results.js";

function table_block(title, table, kind) {
  return [el("h4", {}, title), el("p", { class: "hint" }, table.note),
    el("div", { class: "scroll" }, el("table", { class: `data ${kind}` }, ...table.parts))];
}

// "running · 3 of 8 runs succeeded, 4 beds a board · about 2 min left"
function status_line(view) {
  const eta = !view.complete && Number.isFinite(view.eta_s) ? ` · about ${duration_text(view.eta_s)} left` : "";
  return el("p", { class: "study-status" }, el("span", { class: `badge ${view.status}` }, view.status),
    ` ${view.succeeded} of ${view.runs.length} runs succeeded, ${view.bed_count} bed${view.bed_count === 1 ? "" : "s"} a board${eta}`);
}

// The column's parts; `charts`, the charts drawn before, are kept while the study runs
// (as on its own page: each chart is drawn by the server).
function column_parts(view, charts) {
  const parts = [el("h3", {}, el("a", { href: `#/studies/${view.id}` }, `Study ${view.id}: ${view.name}`)), status_line(view)];
  if (!view.succeeded) return [...parts, el("p", { class: "hint" }, view.complete ? "No result." : "No result yet.")];
  parts.push(...table_block("Boards over the beds", stats_table(view), "stats"));
  parts.push(...table_block("Comparisons", comparisons_table(view), "comparisons"));
  const sweep = sweep_table(view);
  if (sweep) parts.push(...table_block("Sweep", sweep, "sweep"));
  parts.push(el("h4", {}, "Charts"), charts && !view.complete ? charts : el("div", { class: "charts single" }, ...chart_figures(view)));
  return parts;
}

// One column, following its study while it runs: the status line at each
// event, the whole column when another run has succeeded and at the end.
class Column {
  constructor(id) {
    this.box = el("article", { class: "study-column", "data-study": String(id), "aria-busy": "true" },
      el("h3", {}, `Study ${id}`), el("p", { class: "hint" }, "Loading…"));
    this.drawn = null;  // [succeeded, complete] of the view drawn whole
    this.follower = new StudyFollower(id, {
      on_view: (view, how) => this.show(view, how),
      on_error: (err) => {
        this.box.replaceChildren(el("h3", {}, `Study ${id}`),
          el("p", { class: "field-error" }, err.status === 404 ? `Study ${id} does not exist.` : err.message));
        this.box.removeAttribute("aria-busy");
      },
    });
  }

  show(view, how) {
    this.box.dataset.status = view.status;
    if (how === "event" || (this.drawn && this.drawn[0] === view.succeeded && this.drawn[1] === view.complete)) {
      this.box.querySelector(".study-status")?.replaceWith(status_line(view));
      return;
    }
    this.box.replaceChildren(...column_parts(view, this.box.querySelector(".charts")));
    this.box.removeAttribute("aria-busy");
    this.drawn = [view.succeeded, view.complete];
  }
}

export class ComparePage {
  constructor() { this.columns = []; }

  open(a, b) {
    this.close();
    this.columns = [a, b].map((id) => new Column(id));
    document.getElementById("compare-title").textContent = `Studies ${a} and ${b} side by side`;
    document.getElementById("compare-columns").replaceChildren(...this.columns.map((c) => c.box));
    for (const c of this.columns) c.follower.start();
  }

  close() {
    for (const c of this.columns) c.follower.stop();
    this.columns = [];
  }
}

// One study: every run's progress (phase, ETA) while it runs, then the table
// over the beds, the comparisons with their intervals and verdicts, a sweep's
// slopes, the charts (study_results.js draws these),
// a frame player and the downloads. Cancel and delete where the server allows.
// It follows a study while it runs with a StudyFollower (study_follow.js).
import * as api from "./api.js";
import { duration_text, el, num, save_blob } from "./dom.js";
import { StudyFollower } from "./study_follow.js";
import { chart_figures, comparisons_table, stats_table, sweep_table } from "./study_results.js";

const kTerminal = new Set(["succeeded", "failed", "cancelled"]);

// The event stream's eta_s, else the run's elapsed time scaled by what is left.
function eta_text(run) {
  if (run.status === "queued") return "waiting";
  if (run.status !== "running") return "";
  if (Number.isFinite(run.eta_s)) return duration_text(run.eta_s);
  if (!(run.progress > 0.02) || !(run.elapsed_s > 0)) return "";
  return duration_text(run.elapsed_s * (1 - run.progress) / run.progress);
}

export class StudyPage {
  constructor({ notify, reuse }) {
    this.notify = notify;
    this.reuse = reuse;
    this.id = null;
    this.follower = null;    // follows the open study while it runs (study_follow.js)
    this.view = null;
    this.details = new Map();  // run id -> the full run view (phase, elapsed_s)
    this.results_drawn = false;
    this.player = { frames: [], timer: null };
    document.getElementById("study-cancel").addEventListener("click", () => this.cancel());
    document.getElementById("study-delete").addEventListener("click", () => this.remove());
    document.getElementById("study-reuse").addEventListener("click", () => this.view && this.reuse(this.view.scenario));
    document.getElementById("player-run").addEventListener("change", () => this.load_frames());
    document.getElementById("player-frame").addEventListener("input", () => this.show_frame());
    document.getElementById("player-play").addEventListener("click", () => this.toggle_play());
  }

  open(id) {
    this.close();
    this.id = id;
    this.view = null;
    this.details.clear();
    this.results_drawn = false;
    this.drawn_succeeded = 0;
    document.getElementById("study-title").textContent = `Study ${id}`;
    document.getElementById("study-status").textContent = "Loading…";
    document.querySelector("#runs-table tbody").replaceChildren();
    document.getElementById("results").hidden = true;
    const follower = new StudyFollower(id, {
      on_view: (view, how) => this.show(follower, view, how),
      on_error: (err) => {
        document.getElementById("study-status").textContent =
          err.status === 404 ? `Study ${id} does not exist.` : `Cannot read study ${id}: ${err.message}`;
      },
    });
    this.follower = follower;
    follower.start();
  }

  close() {
    this.follower?.stop();
    this.follower = null;
    this.stop_play();
    this.id = null;
  }

  // A whole read draws the results when more runs succeeded; an event the progress alone.
  async show(follower, view, how) {
    if (how === "read" && follower.polling) await this.load_running(view);
    if (follower !== this.follower) return;
    this.view = view;
    this.draw_progress(view);
    if (how === "read" && view.succeeded > 0 && (view.complete || view.succeeded !== this.drawn_succeeded || !this.results_drawn))
      this.draw_results(view);
  }

  // Phase and elapsed time of the running runs, for the ETA.
  async load_running(view) {
    const running = view.runs.filter((r) => r.status === "running" || (!kTerminal.has(r.status) && this.details.has(r.id)));
    await Promise.all(running.map(async (r) => {
      try { this.details.set(r.id, await api.json("GET", `/v1/runs/${r.id}`)); } catch { /* the next poll tries again */ }
    }));
  }

  draw_progress(view) {
    document.getElementById("study-title").textContent = `Study ${view.id}: ${view.name}`;
    const done = view.runs.filter((r) => kTerminal.has(r.status)).length;
    const eta = !view.complete && Number.isFinite(view.eta_s) ? ` · about ${duration_text(view.eta_s)} left` : "";
    document.getElementById("study-status").replaceChildren(
      el("span", { class: `badge ${view.status}` }, view.status),
      ` ${done} of ${view.runs.length} runs finished, ${view.succeeded} succeeded${eta} · created ${new Date(view.created_at).toLocaleString()}`);
    document.getElementById("study-cancel").disabled = view.complete;
    const body = document.querySelector("#runs-table tbody");
    body.replaceChildren(...view.runs.map((r) => {
      const d = { ...r, ...(this.details.get(r.id) || {}), status: r.status, progress: r.progress };
      const bar = el("progress", { max: 1, value: r.progress, "aria-label": `run ${r.id} progress` });
      return el("tr", {},
        el("td", {}, String(r.id)), el("td", {}, r.board), el("td", {}, String(r.bed_index)),
        el("td", {}, el("span", { class: `badge ${r.status}` }, r.status)),
        el("td", {}, el("span", { class: "progress-cell" }, bar, el("span", {}, `${Math.round(100 * r.progress)} %`))),
        el("td", {}, r.status === "running" ? d.phase ?? "" : ""),
        el("td", {}, eta_text(d)));
    }));
  }

  draw_results(view) {
    document.getElementById("results").hidden = false;
    this.draw_table(view);
    this.draw_comparisons(view);
    this.draw_sweep(view);
    if (!this.results_drawn || view.complete) this.draw_charts(view);
    this.draw_downloads(view);
    this.fill_player_runs(view);
    this.results_drawn = true;
    this.drawn_succeeded = view.succeeded;
  }

  draw_table(view) {
    const { note, parts } = stats_table(view);
    document.getElementById("table-note").textContent = note;
    document.getElementById("stats-table").replaceChildren(...parts);
  }

  draw_comparisons(view) {
    const { note, parts } = comparisons_table(view);
    document.getElementById("comparisons-note").textContent = note;
    document.getElementById("comparisons-table").replaceChildren(...parts);
  }

  draw_sweep(view) {
    const sweep = sweep_table(view);
    document.getElementById("sweep-block").hidden = !sweep;
    if (!sweep) return;
    document.getElementById("sweep-note").textContent = sweep.note;
    document.getElementById("sweep-table").replaceChildren(...sweep.parts);
  }

  draw_charts(view) { document.getElementById("charts").replaceChildren(...chart_figures(view)); }

  fill_player_runs(view) {
    const select = document.getElementById("player-run");
    const done = view.runs.filter((r) => r.status === "succeeded");
    if (select.options.length === done.length) return;
    const keep = select.value;
    select.replaceChildren(...done.map((r) => el("option", { value: String(r.id) }, `${r.board}, bed ${r.bed_index} (run ${r.id})`)));
    if (keep && done.some((r) => String(r.id) === keep)) select.value = keep;
    this.load_frames();
  }

  async load_frames() {
    this.stop_play();
    const run = document.getElementById("player-run").value;
    if (!run) return;
    try {
      const list = await api.json("GET", `/v1/runs/${run}/frames`);
      this.player.frames = list.frames || [];
    } catch { this.player.frames = []; }
    const slider = document.getElementById("player-frame");
    slider.max = Math.max(0, this.player.frames.length - 1);
    slider.value = 0;
    document.getElementById("player-empty").hidden = this.player.frames.length > 0;
    document.getElementById("player-image").hidden = this.player.frames.length === 0;
    document.getElementById("player-play").disabled = this.player.frames.length < 2;
    this.show_frame();
  }

  show_frame() {
    const i = Number(document.getElementById("player-frame").value);
    const f = this.player.frames[i];
    if (!f) { document.getElementById("player-time").textContent = ""; return; }
    const img = document.getElementById("player-image");
    img.src = f.href;
    img.alt = `Frame ${f.n} at t = ${num(f.t_s, 3)} s`;
    document.getElementById("player-time").textContent = `t = ${num(f.t_s, 3)} s (${i + 1} of ${this.player.frames.length})`;
  }

  toggle_play() {
    if (this.player.timer) { this.stop_play(); return; }
    const slider = document.getElementById("player-frame");
    document.getElementById("player-play").textContent = "Pause";
    this.player.timer = setInterval(() => {
      slider.value = (Number(slider.value) + 1) % this.player.frames.length;
      this.show_frame();
    }, 100);
  }

  stop_play() {
    clearInterval(this.player.timer);
    this.player.timer = null;
    document.getElementById("player-play").textContent = "Play";
  }

  draw_downloads(view) {
    const box = document.getElementById("downloads");
    const file = (label, path, name, accept, pick) => {
      const b = el("button", { type: "button", class: "link" }, label);
      b.addEventListener("click", async () => {
        try {
          if (pick) save_blob(new Blob([JSON.stringify(pick(await api.json("GET", path)), null, 2)], { type: "application/json" }), name);
          else save_blob(await api.blob(path, accept), name);
        } catch (err) { this.notify(`${label}: ${err.message}`); }
      });
      return b;
    };
    const study = el("li", {}, el("strong", {}, "Study "), file("study JSON", `/v1/studies/${view.id}`, `${view.name}.study.json`, null, (v) => v.scenario),
      " · ", file("results JSON", `/v1/studies/${view.id}`, `${view.name}.results.json`, null, (v) => ({ table: v.table, comparisons: v.comparisons, sweep: v.sweep })));
    const runs = view.runs.filter((r) => r.status === "succeeded").map((r) => {
      const base = `${r.board}-bed${r.bed_index}`;
      return el("li", {}, el("strong", {}, `${r.board}, bed ${r.bed_index} `),
        file("time series CSV", `/v1/runs/${r.id}/timeseries`, `${base}-timeseries.csv`, "text/csv"), " · ",
        file("averages CSV", `/v1/runs/${r.id}/averages`, `${base}-averages.csv`, "text/csv"), " · ",
        file("summary JSON", `/v1/runs/${r.id}`, `${base}-summary.json`, null, (v) => v.summary), " · ",
        el("a", { href: `/v1/runs/${r.id}/board.stl`, download: `${r.board}.stl` }, "board STL"), " · ",
        el("a", { href: `/v1/runs/${r.id}/animation`, download: `${base}.mp4` }, "animation MP4"));
    });
    box.replaceChildren(el("ul", { class: "downloads" }, study, ...runs));
  }

  async cancel() {
    if (!this.view) return;
    try {
      await api.json("POST", `/v1/studies/${this.id}:cancel`);
    } catch (err) {
      if (!api.unsupported(err)) { this.notify(`Cancel: ${err.message}`); return; }
      // a server without study cancel: cancel each unfinished run
      for (const r of this.view.runs.filter((r) => !kTerminal.has(r.status)))
        try { await api.json("POST", `/v1/runs/${r.id}:cancel`); } catch (e) { if (e.status !== 409) { this.notify(`Cancel run ${r.id}: ${e.message}`); return; } }
    }
    this.notify("Cancel requested: queued runs stop now, running ones at their next check.");
    this.follower?.nudge();
  }

  async remove() {
    if (!this.view || !confirm(`Delete study ${this.id} '${this.view.name}' and all its results?`)) return;
    try {
      await api.json("DELETE", `/v1/studies/${this.id}`);
      this.notify(`Study ${this.id} deleted.`);
      location.hash = "#/studies";
    } catch (err) {
      if (api.unsupported(err)) {
        document.getElementById("study-delete").hidden = true;
        this.notify("This server cannot delete studies.");
      } else this.notify(`Delete: ${err.message}`);
    }
  }
}

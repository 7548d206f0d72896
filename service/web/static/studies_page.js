// Past studies: GET /v1/studies, filtered, sorted (by a field or a metric's
// mean) and paged; two of them ticked open side by side. A server without
// that route gets the studies this tab submitted, and a box to open one by id.
import * as api from "./api.js";
import { el, num } from "./dom.js";
import { metric_label } from "./metrics.js";

const kRecentKey = "snowdem.recent_studies";
const kPageSize = 20;

export function remember_study(id, name) {
  const list = recent().filter((s) => s.id !== id);
  list.unshift({ id, name, created_at: new Date().toISOString() });
  localStorage.setItem(kRecentKey, JSON.stringify(list.slice(0, 50)));
}

function recent() {
  try { return JSON.parse(localStorage.getItem(kRecentKey) || "[]"); } catch { return []; }
}

function counts_text(runs) {
  if (!runs) return "";
  const parts = ["running", "queued", "succeeded", "failed", "cancelled"].filter((k) => runs[k]).map((k) => `${runs[k]} ${k}`);
  return `${runs.total} runs${parts.length ? `: ${parts.join(", ")}` : ""}`;
}

export class StudiesPage {
  constructor() {
    this.tokens = [""];  // page tokens of the pages seen, for Previous
    this.form = document.getElementById("studies-filter");
    this.form.addEventListener("submit", (e) => { e.preventDefault(); this.tokens = [""]; this.load(); });
    document.getElementById("studies-next").addEventListener("click", () => { this.tokens.push(this.next); this.load(); });
    document.getElementById("studies-prev").addEventListener("click", () => { this.tokens.pop(); this.load(); });
    this.ticked = [];  // ids ticked to compare, oldest tick first
    document.getElementById("compare-selected").addEventListener("click", () => {
      if (this.ticked.length === 2) location.hash = `#/compare/${this.ticked[0]}/${this.ticked[1]}`;
    });
    document.getElementById("open-study").addEventListener("submit", (e) => {
      e.preventDefault();
      const id = new FormData(e.target).get("id");
      if (id) location.hash = `#/studies/${id}`;
    });
  }

  open() { this.tokens = [""]; this.ticked = []; this.update_compare(); this.load(); }

  update_compare() {
    const button = document.getElementById("compare-selected");
    button.disabled = this.ticked.length !== 2;
  }

  tick(id, on) {
    this.ticked = this.ticked.filter((x) => x !== id);
    if (on) this.ticked.push(id);
    // a third tick replaces the oldest
    while (this.ticked.length > 2) {
      const out = this.ticked.shift();
      const box = document.querySelector(`#studies-list input[data-compare="${out}"]`);
      if (box) box.checked = false;
    }
    this.update_compare();
  }

  async load() {
    const f = new FormData(this.form);
    const q = new URLSearchParams({ page_size: String(kPageSize), sort: f.get("sort") });
    if (f.get("status")) q.set("status", f.get("status"));
    if (f.get("name")) q.set("name", f.get("name"));
    if (this.tokens.at(-1)) q.set("page_token", this.tokens.at(-1));
    const box = document.getElementById("studies-list");
    box.replaceChildren(el("p", { class: "hint" }, "Loading…"));
    try {
      const page = await api.json("GET", `/v1/studies?${q}`);
      this.next = page.next_page_token;
      this.draw(page.studies, "No study matches.");
    } catch (err) {
      this.next = null;
      if (!api.unsupported(err)) { box.replaceChildren(el("p", { class: "field-error" }, err.message)); return; }
      const name = (f.get("name") || "").toLowerCase();
      const mine = recent().filter((s) => !name || s.name.toLowerCase().includes(name));
      this.draw(mine, "No study submitted from this browser yet.",
        "This server does not list its studies; these are the ones submitted from this browser.");
    }
    document.getElementById("studies-next").hidden = !this.next;
    document.getElementById("studies-prev").hidden = this.tokens.length <= 1;
  }

  draw(studies, empty, note) {
    const box = document.getElementById("studies-list");
    box.replaceChildren();
    if (note) box.append(el("p", { class: "hint" }, note));
    if (!studies.length) { box.append(el("p", {}, empty)); return; }
    const metric = studies.find((s) => s.metric)?.metric?.name;
    const heads = ["id", "name", "status", "created", "runs", ...(metric ? [`${metric_label(metric)}, mean`] : []), "compare"];
    const head = el("tr", {}, ...heads.map((h) => el("th", { scope: "col" }, h)));
    const rows = studies.map((s) => {
      const box = el("input", { type: "checkbox", "data-compare": String(s.id), "aria-label": `compare study ${s.id} ${s.name}` });
      box.checked = this.ticked.includes(s.id);
      box.addEventListener("change", () => this.tick(s.id, box.checked));
      return el("tr", {},
        el("td", {}, String(s.id)),
        el("td", {}, el("a", { href: `#/studies/${s.id}` }, s.name || `study ${s.id}`)),
        el("td", {}, s.status ? el("span", { class: `badge ${s.status}` }, s.status) : ""),
        el("td", {}, s.created_at ? new Date(s.created_at).toLocaleString() : ""),
        el("td", {}, counts_text(s.runs)),
        ...(metric ? [el("td", { class: "metric" }, num(s.metric?.mean))] : []),
        el("td", {}, box));
    });
    box.append(el("div", { class: "scroll" }, el("table", { class: "data" },
      el("caption", { class: "sr-only" }, "Past studies"), el("thead", {}, head), el("tbody", {}, ...rows))));
  }
}

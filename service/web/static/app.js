// The page: #/design (the study form), #/studies (past studies), #/studies/{id}
// (one study), #/compare/{a}/{b} (two studies side by side).
import * as api from "./api.js";
import { BoardLibrary } from "./board_library.js";
import { ComparePage } from "./compare_page.js";
import { el } from "./dom.js";
import { show_field_errors } from "./field_errors.js";
import { SchemaForm } from "./schema_form.js";
import { StudiesPage, remember_study } from "./studies_page.js";
import { StudyPage } from "./study_page.js";
import { SweepForm, form_pointer, split_sweep, study_with_sweep } from "./sweep_form.js";

const kDraftKey = "snowdem.draft";

function notify(text) {
  const n = document.getElementById("notice");
  n.textContent = text;
  n.hidden = !text;
}

// The token dialog: resolves true when a token was saved.
function ask_token() {
  const dialog = document.getElementById("token-dialog");
  const input = document.getElementById("token-input");
  input.value = api.token();
  return new Promise((resolve) => {
    dialog.addEventListener("close", () => {
      if (dialog.returnValue === "save") api.set_token(input.value.trim());
      resolve(dialog.returnValue === "save" && !!input.value.trim());
    }, { once: true });
    dialog.showModal();
    input.focus();
  });
}

function show_view(name) {
  for (const v of ["design", "studies", "study", "compare"]) document.getElementById(`view-${v}`).hidden = v !== name;
  for (const a of document.querySelectorAll("[data-nav]"))
    if (a.dataset.nav === (name === "study" || name === "compare" ? "studies" : name)) a.setAttribute("aria-current", "page");
    else a.removeAttribute("aria-current");
}

class DesignPage {
  constructor(schema) {
    this.form = new SchemaForm(schema, document.getElementById("form-fields"));
    this.form.on_change = () => this.preview();
    this.sweep = new SweepForm(schema, document.getElementById("sweep-fields"));
    this.sweep.on_change = () => this.preview();
    this.library = new BoardLibrary({ add_board: (b) => this.add_board(b), show_errors: (e, t) => this.show_errors(e, t) });
    this.form.on_save_board = (board, pointer) => this.library.save(board, pointer);
    let draft = null;
    try { draft = JSON.parse(sessionStorage.getItem(kDraftKey) || "null"); } catch { /* a fresh form */ }
    this.render(draft ?? { name: "my-study" });
    document.getElementById("study-form").addEventListener("submit", (e) => { e.preventDefault(); this.submit(); });
    document.getElementById("reset-form").addEventListener("click", () => this.load({ name: "my-study" }));
    this.preview();
  }

  // the form's document apart from its sweep, each into its own form
  render(doc) {
    const parts = split_sweep(doc);
    this.form.render(parts.doc);
    this.sweep.render(parts.sweep);
  }

  load(doc) {
    this.render(doc);
    this.show_errors([]);
    this.preview();
  }

  /// The study as it is sent: the form's fields with the sweep's.
  value() { return study_with_sweep(this.form.value(), this.sweep.value()); }

  /// Adds a board to the study (in place of the untouched first board), renamed when its name is taken.
  add_board(board) {
    const doc = this.form.value();
    let boards = doc.boards ?? [];
    const untouched = (b) => Object.keys(b).length <= 1 && /^board-\d+$/.test(b.name ?? "board-1");
    if (boards.length === 1 && untouched(boards[0])) boards = [];
    const names = new Set(boards.map((b) => b.name));
    const base = board.name || "board";
    let name = base;
    for (let k = 2; names.has(name); ++k) name = `${base}-${k}`;
    this.form.render({ ...doc, boards: [...boards, { ...board, name }] });  // the sweep stays as it is
    this.show_errors([]);
    this.preview();
  }

  preview() {
    const doc = this.value();
    document.getElementById("study-json").textContent = JSON.stringify(doc, null, 2);
    sessionStorage.setItem(kDraftKey, JSON.stringify(doc));
  }

  show_errors(errors, title) {
    const summary = document.getElementById("form-errors");
    // the sweep's board is the form's first board
    const at = this.value().sweep?.board ? (p) => form_pointer(p) : (p) => p;
    const placed = show_field_errors(document.getElementById("study-form"), errors.map((e) => ({ ...e, pointer: at(e.pointer) })));
    if (!errors.length && !title) { summary.hidden = true; summary.replaceChildren(); return; }
    const items = placed.map(({ pointer, message, control }) => {
      const text = `${pointer || "the study"}: ${message}`;
      if (!control) return el("li", {}, text);
      const a = el("a", { href: `#${control.id}` }, text);
      a.addEventListener("click", (e) => {
        e.preventDefault();
        (control.matches("input,select,textarea") ? control : control.querySelector("input,select,textarea,summary"))?.focus();
      });
      return el("li", {}, a);
    });
    summary.replaceChildren(el("p", {}, el("strong", {}, title || "The server refused the study.")), el("ul", {}, ...items));
    summary.hidden = false;
    summary.focus();
  }

  async submit() {
    const button = document.getElementById("submit-study");
    button.disabled = true;
    notify("");
    try {
      const doc = this.value();
      const accepted = await api.json("POST", "/v1/studies", doc);
      this.show_errors([]);
      remember_study(accepted.id, doc.name || "study");
      location.hash = `#/studies/${accepted.id}`;
    } catch (err) {
      const p = err.problem || {};
      if (Array.isArray(p.errors) && p.errors.length)
        this.show_errors(p.errors.map((e) => ({ pointer: e.pointer ?? "", message: e.message ?? "" })), p.title);
      else this.show_errors([], err.status === 401 ? "The server needs its token to queue a study." : `${p.title || "Not queued"}: ${err.message}`);
    } finally {
      button.disabled = false;
    }
  }
}

async function main() {
  api.on_token_needed(ask_token);
  // the skip link focuses the content without touching the hash, which names the view
  document.querySelector(".skip").addEventListener("click", (e) => {
    e.preventDefault();
    document.getElementById("main").focus();
  });
  document.getElementById("token-button").addEventListener("click", () => ask_token());
  const schema = await (await fetch("/web/scenario.schema.json")).json();
  const design = new DesignPage(schema);
  const studies = new StudiesPage();
  const compare = new ComparePage();
  const study = new StudyPage({
    notify,
    reuse: (scenario) => { design.load(scenario); location.hash = "#/design"; },
  });
  const route = () => {
    const hash = location.hash || "#/design";
    const m = hash.match(/^#\/studies\/(\d+)$/);
    notify("");
    compare.close();
    if (m) { show_view("study"); study.open(Number(m[1])); return; }
    study.close();
    const pair = hash.match(/^#\/compare\/(\d+)\/(\d+)$/);
    if (pair) { show_view("compare"); compare.open(Number(pair[1]), Number(pair[2])); return; }
    if (hash === "#/studies") { show_view("studies"); studies.open(); return; }
    show_view("design");
  };
  window.addEventListener("hashchange", route);
  route();
  document.body.dataset.ready = "true";
}

main().catch((err) => notify(`The page could not start: ${err.message}`));

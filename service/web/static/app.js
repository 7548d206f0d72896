// The page: #/design (the study form), #/studies (past studies), #/studies/{id} (one study).
import * as api from "./api.js";
import { el } from "./dom.js";
import { SchemaForm } from "./schema_form.js";
import { StudiesPage, remember_study } from "./studies_page.js";
import { StudyPage } from "./study_page.js";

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
  for (const v of ["design", "studies", "study"]) document.getElementById(`view-${v}`).hidden = v !== name;
  for (const a of document.querySelectorAll("[data-nav]"))
    if (a.dataset.nav === (name === "study" ? "studies" : name)) a.setAttribute("aria-current", "page");
    else a.removeAttribute("aria-current");
}

class DesignPage {
  constructor(schema) {
    this.form = new SchemaForm(schema, document.getElementById("form-fields"));
    this.form.on_change = () => this.preview();
    let draft = null;
    try { draft = JSON.parse(sessionStorage.getItem(kDraftKey) || "null"); } catch { /* a fresh form */ }
    this.form.render(draft ?? { name: "my-study" });
    document.getElementById("study-form").addEventListener("submit", (e) => { e.preventDefault(); this.submit(); });
    document.getElementById("reset-form").addEventListener("click", () => this.load({ name: "my-study" }));
    this.preview();
  }

  load(doc) {
    this.form.render(doc);
    this.show_errors([]);
    this.preview();
  }

  preview() {
    const doc = this.form.value();
    document.getElementById("study-json").textContent = JSON.stringify(doc, null, 2);
    sessionStorage.setItem(kDraftKey, JSON.stringify(doc));
  }

  show_errors(errors, title) {
    const summary = document.getElementById("form-errors");
    const placed = this.form.show_errors(errors);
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
      const doc = this.form.value();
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
  const study = new StudyPage({
    notify,
    reuse: (scenario) => { design.load(scenario); location.hash = "#/design"; },
  });
  const route = () => {
    const hash = location.hash || "#/design";
    const m = hash.match(/^#\/studies\/(\d+)$/);
    notify("");
    if (m) { show_view("study"); study.open(Number(m[1])); return; }
    study.close();
    if (hash === "#/studies") { show_view("studies"); studies.open(); return; }
    show_view("design");
  };
  window.addEventListener("hashchange", route);
  route();
  document.body.dataset.ready = "true";
}

main().catch((err) => notify(`The page could not start: ${err.message}`));

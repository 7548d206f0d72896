// Boards kept apart from any study: saved on the server by name (/v1/boards)
// from the form's "Save board" buttons (a name saved already is overwritten
// once confirmed), renamed, deleted, and added back to a design; or the
// boards of a past study, added to a design the same way.
import * as api from "./api.js";
import { el } from "./dom.js";

const kPageSize = 100;
const kMaxListed = 500;

export class BoardLibrary {
  /// add_board(board): puts a board in the form; show_errors(errors, title): the form's error display.
  constructor({ add_board, show_errors }) {
    this.add_board = add_board;
    this.show_errors = show_errors;
    this.saved = [];
    this.past = [];
    document.getElementById("board-library").addEventListener("toggle", (e) => { if (e.target.open) this.refresh(); });
    document.getElementById("add-saved-board").addEventListener("click", () => this.add_saved());
    document.getElementById("rename-saved-board").addEventListener("click", () => this.rename_saved());
    document.getElementById("delete-saved-board").addEventListener("click", () => this.delete_saved());
    document.getElementById("past-study-form").addEventListener("submit", (e) => { e.preventDefault(); this.list_past(); });
    document.getElementById("add-past-board").addEventListener("click", () => this.add_past());
  }

  say(text) { document.getElementById("library-status").textContent = text; }

  /// The saved boards by name, those whose name holds `name` where given.
  async list(name = "") {
    const boards = [];
    let token = "";
    do {
      const q = new URLSearchParams({ page_size: String(kPageSize) });
      if (name) q.set("name", name);
      if (token) q.set("page_token", token);
      const page = await api.json("GET", `/v1/boards?${q}`);
      boards.push(...page.boards);
      token = page.next_page_token;
    } while (token && boards.length < kMaxListed);
    return boards;
  }

  /// Reads the saved boards (by name) into their list.
  async refresh() {
    let boards = [];
    try {
      boards = await this.list();
    } catch (err) {
      this.say(api.unsupported(err) ? "This server keeps no boards." : `Saved boards: ${err.message}`);
    }
    this.saved = boards;
    const select = document.getElementById("saved-boards");
    const keep = select.value;
    select.replaceChildren(...boards.map((b) => el("option", { value: String(b.id) }, b.name)));
    if (!boards.length) select.append(el("option", { value: "" }, "none saved yet"));
    else if (boards.some((b) => String(b.id) === keep)) select.value = keep;
    for (const id of ["add-saved-board", "rename-saved-board", "delete-saved-board"])
      document.getElementById(id).disabled = !boards.length;
  }

  /// Saves one board of the form, over the saved board of its name once
  /// confirmed; the server's errors go beside its fields (`pointer` is the board's).
  async save(board, pointer) {
    try {
      let saved = null, verb = "saved";
      try {
        saved = await api.json("POST", "/v1/boards", board);
      } catch (err) {
        if (err.status !== 409) throw err;
        const same = (await this.list(board.name)).find((b) => b.name === board.name);
        if (!same || !confirm(`A board named '${board.name}' is saved already. Overwrite it with this one?`)) throw err;
        saved = await api.json("PUT", `/v1/boards/${same.id}`, board);
        verb = "overwritten";
      }
      this.show_errors([]);
      await this.refresh();
      document.getElementById("saved-boards").value = String(saved.id);
      this.say(`Board '${saved.name}' ${verb}.`);
    } catch (err) {
      const p = err.problem || {};
      const errors = (p.errors || []).map((e) => ({ pointer: `${pointer}${e.pointer ?? ""}`, message: e.message ?? "" }));
      const title = err.status === 401 ? "The server needs its token to save a board." : `The board was not saved: ${err.message}`;
      this.show_errors(errors, title);
      this.say(title);
    }
  }

  selected_saved() {
    const id = document.getElementById("saved-boards").value;
    return this.saved.find((b) => String(b.id) === id);
  }

  add_saved() {
    const b = this.selected_saved();
    if (!b) return;
    this.add_board(b.board);
    this.say(`Board '${b.name}' added to the study.`);
  }

  /// Renames the selected saved board: its board under the new name, in its place.
  async rename_saved() {
    const b = this.selected_saved();
    const name = b && prompt(`A new name for the saved board '${b.name}'`, b.name)?.trim();
    if (!name || name === b.name) return;
    try {
      const saved = await api.json("PUT", `/v1/boards/${b.id}`, { ...b.board, name });
      await this.refresh();
      document.getElementById("saved-boards").value = String(saved.id);
      this.say(`Board '${b.name}' renamed '${saved.name}'.`);
    } catch (err) {
      this.say(`Rename: ${err.message}`);
    }
  }

  async delete_saved() {
    const b = this.selected_saved();
    if (!b || !confirm(`Delete the saved board '${b.name}'? Studies that used it keep their copy.`)) return;
    try {
      await api.json("DELETE", `/v1/boards/${b.id}`);
      this.say(`Board '${b.name}' deleted.`);
    } catch (err) {
      this.say(`Delete: ${err.message}`);
    }
    await this.refresh();
  }

  /// The boards of the past study whose id is given, into their list.
  async list_past() {
    const id = document.getElementById("past-study-id").value;
    const select = document.getElementById("past-boards");
    try {
      const view = await api.json("GET", `/v1/studies/${id}`);
      this.past = view.scenario?.boards ?? [];
      select.replaceChildren(...this.past.map((b, i) => el("option", { value: String(i) }, b.name)));
      this.say(`Study ${id} '${view.name}': ${this.past.length} board${this.past.length === 1 ? "" : "s"}.`);
    } catch (err) {
      this.past = [];
      select.replaceChildren();
      this.say(err.status === 404 ? `Study ${id} does not exist.` : `Study ${id}: ${err.message}`);
    }
    select.disabled = !this.past.length;
    document.getElementById("add-past-board").disabled = !this.past.length;
  }

  add_past() {
    const b = this.past[Number(document.getElementById("past-boards").value)];
    if (!b) return;
    this.add_board(b);
    this.say(`Board '${b.name}' added to the study.`);
  }
}

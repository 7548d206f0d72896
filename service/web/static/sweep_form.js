// The study form's sweep: a field (sweep_fields.js), its values as a range
// (from, to, steps) or a list, and the fit against the value or 1 / value;
// read back as the study's `sweep` object as the API takes it. With one
// board in the form, that board is the sweep's `board` and the server makes
// the study's boards from it (a run field's sweep needs it so); with several,
// the boards go as they are and must hold a board field's values in order.
import { el, field_id } from "./dom.js";
import { default_text, labelled_field, range_text } from "./schema_form.js";
import { sweep_fields } from "./sweep_fields.js";

/// "6, 8 10;12" -> [6, 8, 10, 12]; a word that is no number stays a string for the server to name.
export function parse_values(text) {
  return text.split(/[\s,;]+/).filter(Boolean).map((t) => (Number.isFinite(Number(t)) ? Number(t) : t));
}

/// The study to send: the form's document with the sweep's (the one board moved into it).
export function study_with_sweep(doc, sweep) {
  if (!sweep) return doc;
  const boards = doc.boards ?? [];
  if (boards.length > 1) return { ...doc, sweep };
  const { boards: _, ...rest } = doc;
  return { ...rest, sweep: { board: boards[0] ?? {}, ...sweep } };
}

/// The other way, for a study loaded into the form: its boards (the sweep's
/// board where it has one) and its sweep without the board.
export function split_sweep(doc) {
  if (!doc?.sweep || typeof doc.sweep !== "object") return { doc, sweep: null };
  const { board, ...sweep } = doc.sweep;
  const { sweep: _, ...rest } = doc;
  return { doc: rest.boards || !board ? rest : { ...rest, boards: [board] }, sweep };
}

/// The form's pointer for a server's: the sweep's board is the form's first board.
export function form_pointer(pointer) { return pointer.replace(/^\/sweep\/board(?=\/|$)/, "/boards/0"); }

export class SweepForm {
  constructor(schema, container) {
    this.fields = sweep_fields(schema);
    this.schema = schema.$defs?.sweep ?? {};
    this.container = container;
    this.on_change = () => {};
    this.controls = null;
  }

  /// Draws the sweep group holding `sweep` ({field, values | from, to, steps, fit}; null: none).
  render(sweep) {
    const s = sweep ?? {};
    const props = this.schema.properties ?? {};
    const details = el("details", { class: "group", id: field_id("/sweep") });
    details.open = !!sweep;
    details.append(el("summary", {}, "Sweep"),
      el("p", { class: "hint" }, "One field over several values, one board each: the study fits each metric against the value. " +
        "One board in the form makes the boards from it, named by its name and the value; " +
        "with several, each board must hold its value of a board field."));
    const body = el("div", { class: "fields" });
    details.append(body, el("p", { class: "field-error", id: `${field_id("/sweep")}-err`, hidden: true }));

    const field = el("select", { id: field_id("/sweep/field"), "data-pointer": "/sweep/field" });
    field.append(el("option", { value: "" }, "no sweep"));
    const groups = new Map();
    for (const f of this.fields) {
      if (!groups.has(f.group)) groups.set(f.group, el("optgroup", { label: `${f.group} fields` }));
      groups.get(f.group).append(el("option", { value: f.name }, f.unit ? `${f.label} (${f.unit})` : f.label));
    }
    field.append(...groups.values());
    if (s.field && !this.fields.some((f) => f.name === s.field)) field.append(el("option", { value: s.field }, s.field));
    field.value = s.field ?? "";

    const mode = el("select", { id: field_id("/sweep/mode") });
    mode.append(el("option", { value: "range" }, "evenly from … to …"), el("option", { value: "list" }, "a list"));
    mode.value = Array.isArray(s.values) ? "list" : "range";

    const number = (key, step) => {
      const input = el("input", { type: "number", step, inputMode: "decimal", id: field_id(`/sweep/${key}`), "data-pointer": `/sweep/${key}` });
      if (s[key] !== undefined) input.value = String(s[key]);
      return input;
    };
    const from = number("from", "any"), to = number("to", "any"), steps = number("steps", "1");
    steps.min = props.steps?.minimum ?? 2;
    steps.max = props.steps?.maximum ?? 64;
    const values = el("input", { type: "text", id: field_id("/sweep/values"), "data-pointer": "/sweep/values",
                                 autocomplete: "off", spellcheck: false, placeholder: "6, 8, 10, 12" });
    if (Array.isArray(s.values)) values.value = s.values.join(", ");
    const fit = el("input", { type: "checkbox", id: field_id("/sweep/fit"), "data-pointer": "/sweep/fit" });
    fit.checked = s.fit === "inverse";

    const box = (pointer, label, control, hint = "", description = props[pointer.split("/").pop()]?.description) =>
      labelled_field({ pointer, label, hint, description, control });
    const boxes = {
      field: box("/sweep/field", "swept field", field),
      mode: box("/sweep/mode", "values given as", mode, "", "The values as an even range or as a list."),
      from: box("/sweep/from", "from", from),
      to: box("/sweep/to", "to", to),
      steps: box("/sweep/steps", "steps", steps, `${range_text(props.steps ?? {})}, the ends included`),
      values: box("/sweep/values", "values", values, "separated by commas or spaces"),
      fit: box("/sweep/fit", "fit against 1 / value", fit, "off: against the value"),
    };
    boxes.fit.classList.add("check");
    body.append(...Object.values(boxes));
    this.container.replaceChildren(details);
    this.controls = { field, mode, from, to, steps, values, fit, boxes };
    const update = () => { this.update(); this.on_change(); };
    for (const c of [field, mode, fit]) c.addEventListener("change", update);
    for (const c of [from, to, steps, values]) c.addEventListener("input", () => this.on_change());
    this.update();
  }

  /// The swept field's entry, if any.
  selected() { return this.fields.find((f) => f.name === this.controls?.field.value) ?? null; }

  // Shows the boxes the mode needs, with the swept field's unit and range.
  update() {
    const { field, mode, boxes } = this.controls;
    const on = field.value !== "";
    const f = this.selected();
    for (const k of ["mode", "from", "to", "steps", "values", "fit"]) boxes[k].hidden = !on;
    boxes.from.hidden = boxes.to.hidden = boxes.steps.hidden = !on || mode.value !== "range";
    boxes.values.hidden = !on || mode.value !== "list";
    for (const k of ["from", "to", "values"]) {
      const label = boxes[k].querySelector("label");
      label.querySelector(".unit")?.remove();
      if (f?.unit) label.append(el("span", { class: "unit" }, ` (${f.unit})`));
    }
    const range = f ? range_text(f.schema) : "";
    const d = f ? default_text(f.schema) : "";
    const about = [range && `range ${range}`, d && `default ${d}`].filter(Boolean).join(" · ");
    boxes.from.querySelector(".hint").textContent = about;
    boxes.to.querySelector(".hint").textContent = about;
  }

  /// The sweep as the API takes it, without its board; undefined for none.
  value() {
    if (!this.controls || this.controls.field.value === "") return undefined;
    const { field, mode, from, to, steps, values, fit } = this.controls;
    const out = { field: field.value };
    const num = (input) => {
      const t = input.value.trim();
      if (t === "") return undefined;
      return Number.isFinite(Number(t)) ? Number(t) : t;
    };
    if (mode.value === "list") out.values = parse_values(values.value);
    else for (const [k, input] of [["from", from], ["to", to], ["steps", steps]]) {
      const x = num(input);
      if (x !== undefined) out[k] = x;
    }
    if (fit.checked) out.fit = "inverse";
    return out;
  }
}

// A study form built from the scenario schema: one labelled control a field,
// with its unit, default and range; the values read back as the study JSON
// (empty fields left out, so they take their defaults); the server's errors
// shown beside the field their JSON pointer names.
import { el, field_id } from "./dom.js";
import { show_field_errors } from "./field_errors.js";

const kUnits = [  // key suffix -> unit, longest first
  ["_kg_m2", "kg m²"], ["_kg_m3", "kg/m³"], ["_Nm2", "N m²"], ["_N_m", "N/m"], ["_m_s", "m/s"],
  ["_Nm", "N m"], ["_deg", "°"], ["_kg", "kg"], ["_N", "N"], ["_J", "J"], ["_m", "m"], ["_s", "s"],
];
const kLabels = { bed_count: "beds", sidecut_radius_m: "sidecut radius" };
const kOpenGroups = new Set(["", "/boards"]);

export function unit_of(key) {
  for (const [suffix, unit] of kUnits) if (key.endsWith(suffix)) return unit;
  return "";
}

export function label_of(key) {
  if (kLabels[key]) return kLabels[key];
  const unit = unit_of(key);
  const bare = unit ? key.slice(0, key.length - kUnits.find(([s]) => key.endsWith(s))[0].length) : key;
  return bare.replaceAll("_", " ");
}

export function range_text(s) {
  const lo = s.exclusiveMinimum ?? s.minimum, hi = s.exclusiveMaximum ?? s.maximum;
  if (lo === undefined && hi === undefined) return "";
  return `${s.exclusiveMinimum !== undefined ? "(" : "["}${lo ?? "−∞"}, ${hi ?? "∞"}${s.exclusiveMaximum !== undefined ? ")" : "]"}`;
}

export function default_text(s) {
  if (!("default" in s)) return "";
  if (s.default === null) return "none";
  if (typeof s.default === "number") return String(Number(s.default.toPrecision(6)));
  return typeof s.default === "object" ? JSON.stringify(s.default) : String(s.default);
}

function types_of(s) { return Array.isArray(s.type) ? s.type : s.type ? [s.type] : []; }

/// A field's box: its label (name and unit), the control, a hint line and an
/// error line, with ids from the JSON pointer so the server's errors find it.
export function labelled_field({ pointer, label, unit = "", hint = "", description = "", control }) {
  const id = field_id(pointer);
  const hint_line = el("span", { class: "hint", id: `${id}-hint` }, hint);
  const err = el("span", { class: "field-error", id: `${id}-err`, hidden: true });
  const name = el("label", { for: control.id || id, title: description || "" },
    el("span", { class: "name" }, label), unit ? el("span", { class: "unit" }, ` (${unit})`) : "");
  const wrap = el("div", { class: "field", "data-pointer": pointer }, name, control, hint_line, err);
  if (description) wrap.append(el("span", { class: "sr-only", id: `${id}-desc` }, description));
  for (const c of control.matches?.("input,select,textarea") ? [control] : control.querySelectorAll("input"))
    c.setAttribute("aria-describedby", `${id}-hint ${id}-err${description ? ` ${id}-desc` : ""}`);
  return wrap;
}

export class SchemaForm {
  constructor(schema, container) {
    this.schema = schema;
    this.container = container;
    this.root = null;
    this.on_change = () => {};
    this.on_save_board = null;  // (board) => ...: each board gets a "Save board" button when set
  }

  resolve(s) {
    while (s && s.$ref) s = s.$ref.split("/").slice(1).reduce((o, k) => o[k], this.schema);
    return s;
  }

  /// The study's fields: the settings, then boards and compare (the sweep has its own form, sweep_form.js).
  study_schema() {
    const settings = this.resolve({ $ref: this.schema.$ref });
    const p = { ...settings.properties, boards: this.schema.properties.boards, compare: this.schema.properties.compare };
    return { type: "object", properties: p, description: this.schema.description };
  }

  render(doc) {
    this.container.replaceChildren();
    this.root = this.build(this.study_schema(), "", "", doc ?? {}, this.container, true);
  }

  value() { return this.root?.get() ?? {}; }

  build(schema, key, pointer, value, parent, top = false) {
    const s = this.resolve(schema);
    const types = types_of(s);
    if (s.properties) return this.build_object(s, key, pointer, value, parent, top);
    if (types.includes("array") && this.resolve(s.items)?.properties) return this.build_list(s, key, pointer, value, parent);
    if (types.includes("array")) return this.build_vector(s, key, pointer, value, parent);
    if (types.includes("object")) return this.build_json(s, key, pointer, value, parent);
    if (types.includes("boolean")) return this.build_boolean(s, key, pointer, value, parent);
    if (s.enum) return this.build_enum(s, key, pointer, value, parent);
    return this.build_input(s, key, pointer, value, parent);
  }

  build_object(s, key, pointer, value, parent, top) {
    const v = value && typeof value === "object" ? value : {};
    let body = parent;
    if (!top) {
      const details = el("details", { class: "group", id: field_id(pointer) });
      if (kOpenGroups.has(pointer.replace(/\/\d+$/, "")) || Object.keys(v).length) details.open = true;
      details.append(el("summary", {}, label_of(key)));
      if (s.description) details.append(el("p", { class: "hint" }, s.description));
      body = el("div", { class: "fields" });
      details.append(body, el("p", { class: "field-error", id: field_id(pointer) + "-err", hidden: true }));
      parent.append(details);
    } else {
      body = el("div", { class: "fields" });
      parent.append(body);
    }
    const children = [];
    // scalars first, then groups, so a group's fields stay together
    const keys = Object.keys(s.properties);
    const is_group = (k) => { const c = this.resolve(s.properties[k]); return c.properties || (types_of(c).includes("array") && this.resolve(c.items)?.properties); };
    for (const k of [...keys.filter((k) => !is_group(k)), ...keys.filter(is_group)])
      children.push([k, this.build(s.properties[k], k, `${pointer}/${k}`, v[k], body)]);
    return {
      get: () => {
        const out = {};
        for (const [k, node] of children) {
          const x = node.get();
          if (x !== undefined) out[k] = x;
        }
        return Object.keys(out).length || top ? out : undefined;
      },
    };
  }

  field(key, pointer, s, control, extra_hint = "") {
    const hint_parts = [];
    const d = default_text(s);
    if (d !== "") hint_parts.push(`default ${d}`);
    const r = range_text(s.items ? this.resolve(s.items) : s);
    if (r) hint_parts.push(`range ${r}`);
    if (extra_hint) hint_parts.push(extra_hint);
    return labelled_field({ pointer, label: label_of(key), unit: unit_of(key), hint: hint_parts.join(" · "),
                            description: s.description, control });
  }

  build_input(s, key, pointer, value, parent) {
    const types = types_of(s);
    const numeric = types.includes("number") || types.includes("integer");
    const input = el("input", { id: field_id(pointer), name: pointer, "data-pointer": pointer });
    if (numeric) {
      Object.assign(input, { type: "number", step: types.includes("integer") ? "1" : "any", inputMode: "decimal" });
      if (s.minimum !== undefined) input.min = s.minimum;
      if (s.maximum !== undefined) input.max = s.maximum;
    } else {
      input.type = "text";
      input.autocomplete = "off";
      input.spellcheck = false;
      if (s.maxLength) input.maxLength = s.maxLength;
    }
    if (value !== undefined && value !== null) input.value = String(value);
    if (s.default !== undefined && s.default !== null) input.placeholder = String(s.default);
    input.addEventListener("input", () => this.on_change());
    const nullable = types.includes("null");
    parent.append(this.field(key, pointer, s, input, nullable && s.default === null && key === "sidecut_radius_m" ? "empty: straight" : ""));
    return {
      get: () => {
        const t = input.value.trim();
        if (t === "") return undefined;
        if (!numeric) return t;
        const n = Number(t);
        return Number.isFinite(n) ? n : t;  // the server names what is wrong
      },
    };
  }

  build_boolean(s, key, pointer, value, parent) {
    const input = el("input", { type: "checkbox", id: field_id(pointer), name: pointer, "data-pointer": pointer });
    input.checked = value ?? s.default ?? false;
    input.addEventListener("change", () => this.on_change());
    const f = this.field(key, pointer, { ...s, default: s.default ? "on" : "off" }, input);
    f.classList.add("check");
    parent.append(f);
    return { get: () => (input.checked === (s.default ?? false) && value === undefined ? undefined : input.checked) };
  }

  build_enum(s, key, pointer, value, parent) {
    const select = el("select", { id: field_id(pointer), name: pointer, "data-pointer": pointer });
    select.append(el("option", { value: "" }, `default (${default_text(s) || "none"})`));
    for (const e of s.enum) select.append(el("option", { value: String(e) }, String(e)));
    if (value !== undefined) select.value = String(value);
    select.addEventListener("change", () => this.on_change());
    parent.append(this.field(key, pointer, s, select));
    return { get: () => (select.value === "" ? undefined : select.value) };
  }

  // A fixed-length vector such as [x, y, z]: one input a component.
  build_vector(s, key, pointer, value, parent) {
    const n = s.maxItems ?? 3;
    const item = this.resolve(s.items) || {};
    const box = el("div", { class: "vector", id: field_id(pointer) });
    const inputs = [];
    const names = n === 3 ? ["x", "y", "z"] : [...Array(n).keys()].map(String);
    for (let i = 0; i < n; ++i) {
      const input = el("input", { type: "number", step: "any", id: field_id(`${pointer}/${i}`), "data-pointer": `${pointer}/${i}`,
                                  "aria-label": `${label_of(key)} ${names[i]}` });
      if (item.minimum !== undefined) input.min = item.minimum;
      if (item.maximum !== undefined) input.max = item.maximum;
      if (Array.isArray(s.default)) input.placeholder = String(s.default[i]);
      if (Array.isArray(value) && value[i] !== undefined) input.value = String(value[i]);
      input.addEventListener("input", () => this.on_change());
      inputs.push(input);
      box.append(el("span", { class: "component" }, el("span", { class: "axis", "aria-hidden": "true" }, names[i]), input));
    }
    const f = this.field(key, pointer, s, box);
    f.querySelector("label").htmlFor = inputs[0].id;
    parent.append(f);
    return {
      get: () => {
        const t = inputs.map((i) => i.value.trim());
        if (t.every((x) => x === "")) return undefined;
        return t.map((x) => (x === "" ? null : Number(x)));
      },
    };
  }

  // An object or null the form does not break down (a profile along the board): JSON text.
  build_json(s, key, pointer, value, parent) {
    const area = el("textarea", { id: field_id(pointer), rows: 2, "data-pointer": pointer, spellcheck: false,
                                   placeholder: '{"x_m": [...], "value": [...]}' });
    if (value !== undefined && value !== null) area.value = JSON.stringify(value);
    area.addEventListener("input", () => this.on_change());
    parent.append(this.field(key, pointer, s, area, "JSON; empty: derived"));
    return {
      get: () => {
        const t = area.value.trim();
        if (t === "") return undefined;
        try { return JSON.parse(t); } catch { return t; }
      },
    };
  }

  // A list of objects (boards, torques, pairs): add, duplicate and remove items.
  build_list(s, key, pointer, value, parent) {
    const item_schema = this.resolve(s.items);
    const details = el("details", { class: "group list", id: field_id(pointer) });
    details.open = kOpenGroups.has(pointer) || (Array.isArray(value) && value.length > 0);
    const noun = key === "boards" ? "board" : key === "torques" ? "torque" : key.replace(/s$/, "");
    details.append(el("summary", {}, label_of(key)));
    const hint = [s.description, s.minItems ? `at least ${s.minItems}` : "", s.maxItems ? `at most ${s.maxItems}` : "",
                  "default" in s ? `none listed: default ${default_text(s)}` : ""].filter(Boolean).join(" · ");
    details.append(el("p", { class: "hint" }, hint));
    const items_box = el("div", { class: "items" });
    const err = el("p", { class: "field-error", id: field_id(pointer) + "-err", hidden: true });
    const add = el("button", { type: "button", class: "quiet" }, `Add a ${noun}`);
    details.append(items_box, err, add);
    parent.append(details);
    let values = Array.isArray(value) ? value.slice() : key === "boards" ? [{ name: "board-1" }] : [];
    let nodes = [];
    const collect = () => nodes.map((n) => n.get() ?? {});
    const draw = () => {
      items_box.replaceChildren();
      nodes = values.map((v, i) => {
        const p = `${pointer}/${i}`;
        const box = el("fieldset", { class: "item", id: field_id(p) });
        const title = `${noun[0].toUpperCase()}${noun.slice(1)} ${i + 1}`;
        const legend = el("legend", {}, key === "boards" && v?.name ? `${title}: ${v.name}` : title);
        box.append(legend);
        const node = this.build_object_fields(item_schema, p, v, box);
        const name = box.querySelector(`#${CSS.escape(field_id(`${p}/name`))}`);
        name?.addEventListener("input", () => { legend.textContent = name.value.trim() ? `${title}: ${name.value.trim()}` : title; });
        const tools = el("div", { class: "item-tools" });
        if (key === "boards") {
          const dup = el("button", { type: "button", class: "quiet" }, "Duplicate");
          dup.setAttribute("aria-label", `Duplicate ${title}`);
          dup.addEventListener("click", () => { values = collect(); values.splice(i + 1, 0, { ...values[i], name: `${values[i].name || noun}-copy` }); draw(); });
          tools.append(dup);
          if (this.on_save_board) {
            const save = el("button", { type: "button", class: "quiet", "data-save-board": String(i) }, "Save board");
            save.setAttribute("aria-label", `Save ${title} as a board to start from later`);
            save.addEventListener("click", () => this.on_save_board(nodes[i].get() ?? {}, p));
            tools.append(save);
          }
        }
        const rm = el("button", { type: "button", class: "quiet" }, "Remove");
        rm.setAttribute("aria-label", `Remove ${title}`);
        rm.disabled = values.length <= (s.minItems ?? 0);
        rm.addEventListener("click", () => { values = collect(); values.splice(i, 1); draw(); add.focus(); });
        tools.append(rm);
        box.append(el("p", { class: "field-error", id: field_id(p) + "-err", hidden: true }), tools);
        items_box.append(box);
        return node;
      });
      add.disabled = values.length >= (s.maxItems ?? Infinity);
      this.on_change();
    };
    add.addEventListener("click", () => {
      values = collect();
      values.push(key === "boards" ? { ...(values.at(-1) ?? {}), name: `board-${values.length + 1}` } : {});
      draw();
      items_box.lastElementChild?.querySelector("input,select,textarea")?.focus();
    });
    draw();
    return { get: () => (nodes.length ? collect() : undefined) };
  }

  build_object_fields(s, pointer, value, box) {
    const body = el("div", { class: "fields" });
    box.append(body);
    const children = Object.keys(s.properties).map((k) => [k, this.build(s.properties[k], k, `${pointer}/${k}`, value?.[k], body)]);
    return {
      get: () => {
        const out = {};
        for (const [k, node] of children) { const x = node.get(); if (x !== undefined) out[k] = x; }
        return out;
      },
    };
  }

  /// Shows each {pointer, message} beside its field (field_errors.js).
  show_errors(errors) { return show_field_errors(this.container, errors); }
}

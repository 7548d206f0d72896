// Small DOM helpers: elements from a tag, attributes and children; ids from JSON pointers.

/// el("a", {href: "#"}, "text", child): attributes set as properties where the
/// element has one (hidden, open, value), otherwise as attributes.
export function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k === "class") e.className = v;
    else if (k in e && !k.includes("-") && k !== "list") e[k] = v;
    else e.setAttribute(k, v === true ? "" : String(v));
  }
  for (const c of children) if (c !== undefined && c !== null && c !== "") e.append(c);
  return e;
}

/// A DOM id for the field at a JSON pointer: "/boards/0/length_m" -> "f-boards-0-length_m".
export function field_id(pointer) { return "f" + pointer.replace(/[^A-Za-z0-9_]/g, "-"); }

/// A number for a table: 4 significant digits, "–" for none.
export function num(x, digits = 4) {
  if (x === null || x === undefined || !Number.isFinite(x)) return "–";
  return Number(x.toPrecision(digits)).toString();
}

/// A time left, rounded up: "40 s", "3 min".
export function duration_text(s) { return s < 60 ? `${Math.ceil(s)} s` : `${Math.ceil(s / 60)} min`; }

/// Saves a Blob under a file name through a temporary link.
export function save_blob(blob, name) {
  const url = URL.createObjectURL(blob);
  const a = el("a", { href: url, download: name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}

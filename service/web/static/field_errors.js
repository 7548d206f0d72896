// The server's validation errors beside the fields they point at: each
// {pointer, message} goes to the error line of the field its JSON pointer
// names, or of the nearest enclosing one that is shown.
import { field_id } from "./dom.js";

/// Hides every error line under `scope` and unmarks its fields.
export function clear_field_errors(scope) {
  for (const e of scope.querySelectorAll(".field-error")) { e.hidden = true; e.textContent = ""; }
  for (const e of scope.querySelectorAll("[aria-invalid]")) e.removeAttribute("aria-invalid");
}

/// Shows each error under `scope` (a field left hidden passes it to the one
/// around it); answers {pointer, message, control} in order, control null
/// where no field holds it, for a summary to link to.
export function show_field_errors(scope, errors) {
  clear_field_errors(scope);
  const placed = [];
  for (const { pointer, message } of errors) {
    let p = pointer || "";
    let target = null;
    while (true) {
      target = scope.querySelector(`#${CSS.escape(field_id(p))}-err`);
      if (target && target.closest("[hidden]:not(.field-error)")) target = null;
      if (target || p === "") break;
      p = p.slice(0, p.lastIndexOf("/"));
    }
    const control = target ? scope.querySelector(`#${CSS.escape(field_id(p))}`) : null;
    if (!target) { placed.push({ pointer, message, control: null }); continue; }
    target.hidden = false;
    target.textContent = target.textContent ? `${target.textContent}; ${message}` : message;
    if (control) {
      control.setAttribute("aria-invalid", "true");
      for (let d = control.closest("details"); d; d = d.parentElement.closest("details")) d.open = true;
    }
    placed.push({ pointer, message, control });
  }
  return placed;
}

// The fields a study may sweep, with what the form shows of each: the
// scenario schema's list where it gives one (the sweep's `field` as an enum),
// else every numeric field of the schema sections kSweepSources names.
import { label_of, unit_of } from "./schema_form.js";

/// Where sweepable fields come from: the sweep's spelling of a field is
/// `prefix + key` for each numeric key of `$defs[def]`. A section the API
/// sweeps is one line here (a run setting: {prefix: "run.", def: "run", group: "run"}).
const kSweepSources = [
  { prefix: "", def: "board", group: "board" },
];

function types_of(s) { return Array.isArray(s?.type) ? s.type : s?.type ? [s.type] : []; }
function numeric(s) { return types_of(s).some((t) => t === "number" || t === "integer"); }

// The names an enum-like schema allows: enum, const, or any/oneOf of those.
function listed(s) {
  if (!s) return null;
  if (Array.isArray(s.enum)) return s.enum.filter((x) => typeof x === "string");
  if (typeof s.const === "string") return [s.const];
  const parts = s.anyOf ?? s.oneOf;
  if (!Array.isArray(parts)) return null;
  const names = parts.map(listed);
  return names.every(Boolean) ? names.flat() : null;
}

/// [{name, label, unit, group, schema}]: `name` as the sweep spells it,
/// `schema` the field's own (its range and default).
export function sweep_fields(schema) {
  const defs = schema.$defs ?? {};
  // "run.initial_speed_m_s": the run section's key; a bare key: a board's
  const entry = (name) => {
    const dot = name.indexOf(".");
    const source = kSweepSources.find((s) => (dot < 0 ? !s.prefix : s.prefix === name.slice(0, dot + 1)));
    const def = source?.def ?? (dot < 0 ? "board" : name.slice(0, dot));
    const key = dot < 0 ? name : name.slice(dot + 1);
    const group = source?.group ?? def;
    return { name, label: label_of(key), unit: unit_of(key), group, schema: defs[def]?.properties?.[key] ?? {} };
  };
  const names = listed(defs.sweep?.properties?.field);
  if (names) return names.map(entry);
  const out = [];
  for (const source of kSweepSources)
    for (const [key, s] of Object.entries(defs[source.def]?.properties ?? {}))
      if (numeric(s)) out.push(entry(source.prefix + key));
  return out;
}

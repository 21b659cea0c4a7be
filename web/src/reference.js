// A reference table (docs/cli.md, `sinew compare --reference`: `case,inputs,element,model1_N,
// model2_N,pct_change`, `#` comments, blank where undefined) beside two solved run JSONs. The
// rules are `sinew compare`'s (apps/sinew/compare_table.cpp, compare_run.cpp): `AC/BC` is AC in
// model A and BC in model B; a name is looked up as itself, then on the side of a mirrored pair
// (`radial.AF`, `AF.radial`, `AF_radial`, `AF[radial]`). The studio layer may not include
// apps/ (test/layering), so this is the page's reading of the same file; the browser test
// holds it to `sinew compare --format json`.
const COLUMNS = ["case", "inputs", "element", "model1_N", "model2_N", "pct_change"];

const number = (text) => (text.trim() === "" ? null : Number(text));

// {rows: [{case, element, model1, model2, pct}], error}: the first malformed line is the error.
export function parseReference(text) {
  const lines = text.split("\n").map((l) => l.replace(/\r$/, ""));
  let header = null;
  const rows = [];
  for (let i = 0; i < lines.length; ++i) {
    const line = lines[i];
    if (line.trim() === "" || line.trimStart().startsWith("#")) continue;
    const cells = line.split(",").map((c) => c.trim());
    if (!header) {
      header = cells;
      const absent = COLUMNS.filter((c) => !header.includes(c));
      if (absent.length) return { rows: [], error: `line ${i + 1}: no column ${absent.join(", ")}` };
      continue;
    }
    const at = (name) => cells[header.indexOf(name)] ?? "";
    const row = { case: at("case"), element: at("element"), model1: number(at("model1_N")), model2: number(at("model2_N")), pct: number(at("pct_change")) };
    if ([row.model1, row.model2, row.pct].some((x) => Number.isNaN(x))) return { rows: [], error: `line ${i + 1}: not a number` };
    rows.push(row);
  }
  return { rows, error: header ? "" : "no header line" };
}

// "AC/BC" -> ["AC", "BC"]; "CD" -> ["CD", "CD"].
export function elementNames(element) {
  const slash = element.indexOf("/");
  return slash < 0 ? [element, element] : [element.slice(0, slash), element.slice(slash + 1)];
}

const spellings = (name, side) => [name, `${side}.${name}`, `${name}.${side}`, `${name}_${side}`, `${name}[${side}]`];

// The tension (N) of reference name `name` in a solved case (run JSON), or null.
export function tensionOf(solved, name, side = "radial") {
  if (!solved || !solved.converged) return null;
  for (const s of spellings(name, side)) {
    const e = solved.elements.find((x) => x.name === s);
    if (e) return { name: s, tension_N: e.tension_N };
  }
  return null;
}

const mean = (xs) => (xs.length ? xs.reduce((a, b) => a + b, 0) / xs.length : null);

// The rows of case `caseName` with both models' tensions, and each model's mean |sinew - paper|.
export function joinReference(rows, caseName, a, b) {
  const out = rows.filter((r) => r.case === caseName).map((r) => {
    const [nameA, nameB] = elementNames(r.element);
    const ta = tensionOf(a, nameA), tb = tensionOf(b, nameB);
    const sa = ta ? ta.tension_N : null, sb = tb ? tb.tension_N : null;
    return { ...r, sinewA: sa, sinewB: sb,
      diffA: sa !== null && r.model1 !== null ? sa - r.model1 : null,
      diffB: sb !== null && r.model2 !== null ? sb - r.model2 : null };
  });
  const maeA = mean(out.filter((r) => r.diffA !== null).map((r) => Math.abs(r.diffA)));
  const maeB = mean(out.filter((r) => r.diffB !== null).map((r) => Math.abs(r.diffB)));
  return { rows: out, maeA, maeB };
}

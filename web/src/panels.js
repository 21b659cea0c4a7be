// The panels around the editor and the view: the diagnostics list, the controls generated
// from the model (case, variants, params in their units, solver) and the results table.
// Contract for tests: rows carry data-element and data-tension-n; diagnostics data-code and
// data-line (docs/studio.md).
const $ = (id) => document.getElementById(id);

function element(tag, attrs = {}, text = "") {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text) e.textContent = text;
  return e;
}

export function primaryLine(d, path) {
  const span = (d.spans || []).find((s) => s.is_primary && s.file === path);
  return span ? span.line_start : 0;
}

export function showDiagnosticList(diagnostics, path, onPick) {
  const list = $("diagnostics");
  list.replaceChildren();
  for (const d of diagnostics) {
    const line = primaryLine(d, path);
    const li = element("li", { class: d.level, "data-code": d.code, "data-line": String(line) });
    li.append(`${d.code} ${line ? `line ${line}: ` : ""}${d.message}`);
    for (const c of d.children || []) li.append(element("div", { class: "help" }, `${c.level}: ${c.message}`));
    li.addEventListener("click", () => line && onPick(line));
    list.append(li);
  }
}

function fillSelect(select, choices, chosen) {
  select.replaceChildren(...choices.map((c) => element("option", { value: c }, c)));
  if (choices.includes(chosen)) select.value = chosen;
}

// Cases and variants from the IR; the current choices are kept when they still exist.
export function showModelControls(ir, state, onChange) {
  const cases = ir.cases.length ? ir.cases.map((c) => c.name) : ["default"];
  fillSelect($("case"), cases, state.case);
  state.case = $("case").value;
  const box = $("variants");
  box.replaceChildren();
  for (const v of ir.variants) {
    const select = element("select", { "data-variant": v.name, id: `variant-${v.name}` });
    fillSelect(select, v.choices, state.variants[v.name] ?? v.chosen);
    select.addEventListener("change", () => { state.variants[v.name] = select.value; onChange(); });
    const label = element("label", {}, `${v.name} `);
    label.append(select);
    box.append(label);
  }
}

function sliderRange(value) {
  if (value === 0) return [-10, 10, 0.1];
  const span = Math.abs(value);
  return [value - span, value + span, span / 100];
}

// One field and slider per param, in its declared unit. A changed value becomes a --set.
export function showParams(params, state, onChange) {
  const box = $("params");
  const known = new Set(params.map((p) => p.name));
  for (const name of Object.keys(state.sets)) if (!known.has(name)) delete state.sets[name];
  box.replaceChildren();
  for (const p of params) {
    // 12 digits: a value that went through a unit (60 deg as radians and back) shows as written.
    const current = state.sets[p.name] !== undefined ? Number(state.sets[p.name].split(" ")[0]) : Number(p.value.toPrecision(12));
    const field = element("input", { type: "number", id: `param-${p.name}`, "data-param": p.name, step: "any" });
    field.value = String(current);
    const [lo, hi, step] = sliderRange(p.value);
    const slider = element("input", { type: "range", min: lo, max: hi, step, "data-param-slider": p.name });
    slider.value = String(current);
    const set = (text) => {
      state.sets[p.name] = p.unit ? `${text} ${p.unit}` : text;
      onChange();
    };
    field.addEventListener("change", () => { slider.value = field.value; set(field.value); });
    slider.addEventListener("input", () => { field.value = slider.value; set(slider.value); });
    const label = element("label", { title: p.used ? "" : "unused" }, `${p.name} `);
    label.append(field, slider, p.unit ? ` ${p.unit}` : "");
    box.append(label);
  }
}

const fmt = (x) => (typeof x === "number" ? String(Number(x.toPrecision(6))) : "");

export function showReport(result) {
  const c = result && result.cases[0];
  $("report").textContent = c
    ? `case ${c.name}: ${c.solver}, ${c.status}, strategy ${c.strategy ?? "-"}, ` +
      `${c.iterations} iterations, residual ${c.residual_N.toExponential(3)} N`
    : "not solved";
}

// The total angle (deg) over which element `name` wraps its surfaces, or "" when none.
function wrapDegrees(c, name) {
  const rad = c.wraps.filter((w) => w.element === name && w.in_contact).reduce((a, w) => a + w.wrap_angle_rad, 0);
  return rad ? fmt((rad * 180) / Math.PI) : "";
}

function fillTable(id, rows) {
  const body = document.querySelector(`#${id} tbody`);
  body.replaceChildren(...rows);
}

function row(attrs, values) {
  const tr = element("tr", attrs);
  for (const v of values) tr.append(element("td", {}, String(v)));
  return tr;
}

// The joints (flexion and its change) and nodes (solved position, reaction) of the case.
function showNodesAndJoints(c, onPickNode) {
  fillTable("joints", c ? c.joints.map((j) => row({ "data-joint": j.name }, [j.name, fmt(j.flexion_deg), fmt(j.change_deg)])) : []);
  fillTable("nodes", c ? c.nodes.map((n) => row({ "data-node": n.name },
    [n.name, n.kind, ...n.position_mm.map(fmt), n.reaction_N ? fmt(Math.hypot(...n.reaction_N)) : ""])) : []);
  for (const tr of document.querySelectorAll("#nodes tbody tr"))
    tr.addEventListener("click", () => onPickNode(tr.dataset.node));
}

export function showElements(result, onPick, onPickNode) {
  const body = document.querySelector("#elements tbody");
  body.replaceChildren();
  const c = result && result.cases[0];
  showNodesAndJoints(c, onPickNode);
  if (!c) return;
  for (const e of c.elements) {
    const tr = row({ "data-element": e.name, "data-tension-n": String(e.tension_N) },
      [e.name, e.kind, fmt(e.tension_N), fmt(e.length_mm), fmt(e.rest_length_mm), e.slack ? "slack" : "", wrapDegrees(c, e.name)]);
    tr.addEventListener("click", () => onPick(e.name));
    body.append(tr);
  }
}

export function selectRow(name) {
  selectRows([name], []);
}

// The rows of these elements and nodes selected (the statement under the editor's cursor).
export function selectRows(elements, nodes) {
  for (const tr of document.querySelectorAll("#elements tbody tr"))
    tr.classList.toggle("selected", elements.includes(tr.dataset.element));
  for (const tr of document.querySelectorAll("#nodes tbody tr"))
    tr.classList.toggle("selected", nodes.includes(tr.dataset.node));
}

// The studio's page: the editor's text is the one source of truth. Every change is checked
// (debounced 150 ms) and, when it compiles, solved with the chosen case, variants, params
// and solver; the view, the table and the report show that one solve.
import * as api from "./api.js";
import { createEditor, showDiagnostics, goToLine } from "./editor.js";
import * as panels from "./panels.js";
import { View } from "./view3d.js";
import * as construct from "./construct.js";
import { Compare } from "./compare.js";
import { entitiesAt } from "./cursor.js";
import { undo, redo } from "@codemirror/commands";

const $ = (id) => document.getElementById(id);
const state = { path: "", case: "", variants: {}, sets: {}, solver: "newton", checkIr: null, solveIr: null };
let editor = null;
let view = null;
let checkSeq = 0;
let solveSeq = 0;
let timer = 0;
let checkDiagnostics = [];
let compare = null;

function setState(s, message = "") {
  document.body.dataset.state = s;
  $("status").textContent = message || s;
}

const text = () => editor.state.doc.toString();

// The source line of element `name`'s statement (its provenance span, when in this file).
function elementLine(ir, name) {
  const e = ir && ir.elements.find((x) => x.name === name);
  const p = e && ir.provenance[e.prov];
  return p && p.span && p.span.file === state.path ? p.span.line : 0;
}

// The entities made by the statement under the editor's cursor, selected in the tables and the
// view (cursor.js); kept over the next solves until the cursor moves again.
function cursorMoved(pos) {
  state.selected = entitiesAt(modelIr(), editor.state.doc, state.path, pos);
  showSelection();
}

function showSelection() {
  const sel = state.selected || { elements: [], nodes: [] };
  window.studio.selected = sel;
  panels.selectRows(sel.elements, sel.nodes);
  if (view) view.selectMany(sel.elements, sel.nodes);
}

function showArrowScale() {
  const n = view && view.mmPerN ? 10 / view.mmPerN : 0;
  $("arrow-scale").textContent = n && $("show-arrows").checked ? `10 mm = ${Number(n.toPrecision(3))} N` : "";
}

function pick(name) {
  state.selected = { elements: [name], nodes: [] };
  panels.selectRow(name);
  if (view) view.select(name);
  const line = elementLine(state.solveIr, name);
  if (line) goToLine(editor, line);
}

// The toolbar: `+ strand` picks two nodes; `+ node` and `+ surface` take the next click in the
// view as a point on the plane through the orbit centre facing the camera. Each becomes one
// statement in the text (construct.js), an ordinary edit: checked, solved, undone.
let picking = null;

function notice(message) {
  $("notice").textContent = message;
  $("notice").title = message;  // the header may cut it short
}

const modelIr = () => state.solveIr || state.checkIr;

function startAddStrand() {
  picking = [];
  $("status").textContent = "+ strand: pick two nodes (in the view or the node table)";
}

function startPlace(what, statement) {
  if (!view || !view.renderer) return notice(`${what}: the 3D view is unavailable`);
  $("status").textContent = `${what}: click in the view to place it`;
  view.onPlace = (p) => construct.insertStatement(editor, statement(modelIr(), p));
}

function insertStrand(a, b) {
  construct.insertStatement(editor, construct.strandStatement(modelIr(), a, b));
}

// A node dragged by `delta` (mm, in its view plane): the server finds the literal (or the
// param default) that writes its start position and returns the edits, or why there are none.
async function dragNode(name, delta) {
  const ir = modelIr();
  const node = ir && ir.nodes.find((n) => n.name === name);
  if (!node) return;
  const sent = text();
  const position_mm = node.position_mm.map((x, i) => x + delta[i]);
  let reply;
  try {
    reply = await api.move({ path: state.path, text: sent, node: name, position_mm, variants: state.variants, sets: state.sets });
  } catch (e) {
    reply = { edits: [], refusal: e.message };
  }
  if (text() !== sent) return;  // edited meanwhile: the answer is for an older text
  if (reply.refusal || !reply.edits.length) {
    notice(reply.refusal || `${name}: nothing to change`);
    view.show(state.solveIr, state.result);  // the sphere goes back where the text has it
    return;
  }
  for (const e of reply.edits) if (e.param) delete state.sets[e.param];  // the new default holds
  notice(`moved ${name} to (${position_mm.map(construct.mm).join(", ")}) mm` +
    reply.edits.filter((e) => e.param).map((e) => `, param ${e.param} = ${e.replacement}`).join(""));
  construct.applyEdits(editor, reply.edits);
}

function pickNode(name) {
  if (!picking) return;
  if (picking.length === 1 && picking[0] === name) return;
  picking.push(name);
  if (picking.length === 1) {
    $("status").textContent = `+ strand from ${name}: pick the second node`;
    return;
  }
  const [a, b] = picking;
  picking = null;
  insertStrand(a, b);
}

function showAllDiagnostics(extra = []) {
  const all = [...checkDiagnostics, ...extra];
  showDiagnostics(editor, state.path, all);
  panels.showDiagnosticList(all, state.path, (line) => goToLine(editor, line));
}

async function solveNow() {
  const seq = ++solveSeq;
  setState("busy", "solving");
  const request = { path: state.path, text: text(), case: state.case, solver: state.solver, variants: state.variants, sets: state.sets };
  let reply;
  try {
    reply = await api.solve(request);
  } catch (e) {
    if (seq === solveSeq) setState("failed", e.message);
    return;
  }
  if (seq !== solveSeq) return;
  window.studio.solves += 1;  // tests wait for the next finished solve
  state.solveIr = reply.ir;
  state.result = reply.result;
  const runtime = reply.diagnostics.diagnostics.filter((d) => !checkDiagnostics.some((c) => c.rendered === d.rendered));
  showAllDiagnostics(runtime);
  const c = reply.result && reply.result.cases[0];
  panels.showReport(reply.result);
  panels.showElements(c && c.converged ? reply.result : null, pick, pickNode);
  if (view) view.show(reply.ir, reply.result);
  showSelection();
  showArrowScale();
  setState(c && c.converged ? "solved" : "failed", c ? `${c.name}: ${c.status}` : "no result: see the diagnostics");
  if (compare && compare.isOpen()) compare.run();  // the editor's text is one of the models
}

async function checkNow() {
  const seq = ++checkSeq;
  ++solveSeq;  // a solve under way is for an older text
  setState("busy", "checking");
  const timing = { changed_ms: lastChange, check_sent_ms: performance.now() };
  let reply;
  try {
    reply = await api.check(state.path, text());
  } catch (e) {
    if (seq === checkSeq) setState("failed", e.message);
    return;
  }
  if (seq !== checkSeq) return;
  timing.check_replied_ms = performance.now();
  checkDiagnostics = reply.diagnostics.diagnostics;
  showAllDiagnostics();
  timing.diagnostics_shown_ms = performance.now();
  window.studio.timings.push(timing);  // read by the browser test (docs/studio.md, latency)
  if (!reply.ir) {
    window.studio.solves += 1;  // no solve will come: this check is the last word
    setState("failed", "the model does not compile: see the diagnostics");
    return;
  }
  state.checkIr = reply.ir;
  panels.showModelControls(reply.ir, state, solveNow);
  panels.showParams(reply.params, state, solveNow);
  await solveNow();
}

let lastChange = 0;
function changed() {
  lastChange = performance.now();
  setState("busy", "editing");
  clearTimeout(timer);
  timer = setTimeout(checkNow, 150);
}

async function open(path) {
  const file = await api.readFile(path);
  state.path = file.path;
  state.sets = {};
  state.variants = {};
  if (editor) editor.destroy();
  state.selected = null;
  editor = createEditor($("editor"), file.text, changed, cursorMoved);
  window.studio.editor = editor;
  await checkNow();
  if (compare && compare.sides.a && compare.sides.a.path !== state.path) compare.reset();
}

async function saveNow() {
  try {
    const reply = await api.save(state.path, text());
    $("status").textContent = `saved ${reply.saved}`;
  } catch (e) {
    $("status").textContent = `not saved: ${e.message}`;
  }
}

function wire() {
  $("case").addEventListener("change", () => { state.case = $("case").value; solveNow(); });
  $("solver").addEventListener("change", () => { state.solver = $("solver").value; solveNow(); });
  $("save").addEventListener("click", saveNow);
  $("add-strand").addEventListener("click", startAddStrand);
  $("add-node").addEventListener("click", () =>
    startPlace("+ node", (ir, p) => construct.nodeStatement(ir, p, $("node-kind").value)));
  $("add-surface").addEventListener("click", () =>
    startPlace("+ surface", (ir, p) => construct.surfaceStatement(ir, p, $("surface-kind").value)));
  $("undo").addEventListener("click", () => undo(editor));
  $("redo").addEventListener("click", () => redo(editor));
  $("file").addEventListener("change", () => open($("file").value));
  $("view-dorsal").addEventListener("click", () => view && view.look("dorsal"));
  $("view-lateral").addEventListener("click", () => view && view.look("lateral"));
  $("show-arrows").addEventListener("change", () => {
    if (view) view.setArrows($("show-arrows").checked);
    if (compare) compare.setArrows($("show-arrows").checked);
    showArrowScale();
  });
}

async function main() {
  window.studio = { state, solves: 0, timings: [] };
  wire();
  view = new View($("view"), pick, pickNode, dragNode);
  window.studio.view = view;
  const { files: given } = await api.listFiles();
  const paths = given.map((f) => f.path);
  const files = paths.filter((p) => !p.endsWith(".csv"));  // a .csv is a reference table
  $("file").replaceChildren(...files.map((p) => Object.assign(document.createElement("option"), { value: p, textContent: p })));
  compare = new Compare({ files: paths, path: () => state.path, text, ir: () => state.checkIr, state });
  compare.wire();
  window.studio.compare = compare;
  if (!files.length) return setState("failed", "no model file given: run `sinew studio FILE`");
  await open(files[0]);
}

main().catch((e) => setState("failed", e.message));

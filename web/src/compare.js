// The compare view: model A and model B — the two choices of a variant, two sets of variants,
// or two given files — each solved by POST /api/solve (so each is `sinew run --format json`
// of its text, case and --variant/--set), drawn side by side with every strand coloured by
// its tension in B minus A, listed in a table (element, A, B, B - A, %), and set beside a
// given reference table (a `.csv` FILE given to `sinew studio`) for the case.
import * as api from "./api.js";
import { View } from "./view3d.js";
import * as tables from "./compare_tables.js";
import { parseReference } from "./reference.js";

const $ = (id) => document.getElementById(id);
const isReference = (path) => path.endsWith(".csv");

function option(value, text = value) {
  return Object.assign(document.createElement("option"), { value, textContent: text });
}

function fillSelect(select, values, chosen) {
  select.replaceChildren(...values.map((v) => option(v)));
  if (values.includes(chosen)) select.value = chosen;
}

export class Compare {
  // host: {files: [paths], path(), text(), ir() (the editor's check IR), state (the page's)}.
  constructor(host) {
    this.host = host;
    this.sides = { a: null, b: null };  // {path, variants: {NAME: CHOICE}}
    this.irs = new Map();  // another file's path -> {text, ir}
    this.views = null;
    this.seq = 0;
    this.reference = null;  // {path, rows, error}
    window.studio.compares = 0;
  }

  models() { return this.host.files.filter((p) => !isReference(p)); }

  // Another file in the editor: A follows it, and other files are read again.
  reset() {
    this.sides = { a: null, b: null };
    this.irs.clear();
    if (this.isOpen()) this.open().catch((e) => this.failed(e));
  }

  setArrows(on) {
    for (const v of Object.values(this.views || {})) v.setArrows(on);
  }
  isOpen() { return $("compare-box").open; }

  async sideModel(path) {
    if (path === this.host.path()) return { text: this.host.text(), ir: this.host.ir() };
    if (!this.irs.has(path)) {
      const { text } = await api.readFile(path);
      const { ir } = await api.check(path, text);
      this.irs.set(path, { text, ir });
    }
    return this.irs.get(path);
  }

  // A: the editor's file as the page has it; B: the same file with its first variant at its
  // next choice, or (a file without variants) the second model file given.
  async defaults() {
    const path = this.host.path();
    const { ir } = await this.sideModel(path);
    const variants = Object.fromEntries((ir ? ir.variants : []).map((v) => [v.name, this.host.state.variants[v.name] ?? v.chosen]));
    this.sides.a = { path, variants };
    const first = ir && ir.variants[0];
    const other = this.models().find((p) => p !== path);
    if (!first && other) return (this.sides.b = { path: other, variants: {} });
    const b = { ...variants };
    if (first) b[first.name] = first.choices[(first.choices.indexOf(variants[first.name]) + 1) % first.choices.length];
    this.sides.b = { path, variants: b };
  }

  async open() {
    if (!this.views) {
      const pick = (name) => this.pick(name);
      const none = () => {};
      this.views = { a: new View($("compare-view-a"), pick, none, none, { draggable: false }),
        b: new View($("compare-view-b"), pick, none, none, { draggable: false }) };
      window.studio.compareViews = this.views;
      this.setArrows($("show-arrows").checked);
    }
    if (!this.sides.a) await this.defaults();
    await this.showControls();
    await this.run();
  }

  async showControls() {
    for (const key of ["a", "b"]) await this.showSide(key);
    const { ir } = await this.sideModel(this.sides.a.path);
    const cases = ir && ir.cases.length ? ir.cases.map((c) => c.name) : ["default"];
    fillSelect($("compare-case"), cases, $("compare-case").value || this.host.state.case);
    const refs = this.host.files.filter(isReference);
    $("compare-reference").replaceChildren(option("", "none"), ...refs.map((p) => option(p)));
    $("compare-reference").value = this.reference ? this.reference.path : refs[0] || "";
    await this.loadReference($("compare-reference").value);
  }

  // One side's file and variant choices (from that file's IR).
  async showSide(key) {
    const side = this.sides[key];
    fillSelect($(`compare-${key}-file`), this.models(), side.path);
    const { ir } = await this.sideModel(side.path);
    const box = $(`compare-${key}-variants`);
    box.replaceChildren();
    for (const v of ir ? ir.variants : []) {
      const select = Object.assign(document.createElement("select"), { id: `compare-${key}-variant-${v.name}` });
      fillSelect(select, v.choices, side.variants[v.name] ?? v.chosen);
      side.variants[v.name] = select.value;
      select.addEventListener("change", () => { side.variants[v.name] = select.value; this.run(); });
      const label = document.createElement("label");
      label.append(`${v.name} `, select);
      box.append(label);
    }
  }

  async loadReference(path) {
    if (!path) return (this.reference = null);
    const { text } = await api.readFile(path);
    this.reference = { path, ...parseReference(text) };
  }

  wire() {
    $("compare-box").addEventListener("toggle", () => this.isOpen() && this.open().catch((e) => this.failed(e)));
    for (const key of ["a", "b"]) {
      $(`compare-${key}-file`).addEventListener("change", async () => {
        this.sides[key] = { path: $(`compare-${key}-file`).value, variants: {} };
        await this.showSide(key);
        await this.run();
      });
    }
    $("compare-case").addEventListener("change", () => this.run());
    $("compare-reference").addEventListener("change", async () => {
      await this.loadReference($("compare-reference").value);
      await this.run();
    });
  }

  async request(side) {
    const { text } = await this.sideModel(side.path);
    const mine = side.path === this.host.path();
    const s = this.host.state;
    return { path: side.path, text, case: $("compare-case").value, solver: s.solver, variants: side.variants, sets: mine ? s.sets : {} };
  }

  label(side) {
    return `${side.path.split("/").pop()} ${Object.entries(side.variants).map(([k, v]) => `${k}=${v}`).join(" ")}`;
  }

  // Both sides solved (the page's text for the editor's file), then the views and tables.
  async run() {
    if (!this.sides.a) return;
    const seq = ++this.seq;
    $("compare-box").dataset.state = "busy";
    try {
      const [a, b] = await Promise.all([this.request(this.sides.a), this.request(this.sides.b)].map(async (r) => api.solve(await r)));
      if (seq !== this.seq) return;
      this.show(a, b);
      $("compare-box").dataset.state = "done";
    } catch (e) {
      if (seq === this.seq) this.failed(e);
      return;
    }
    window.studio.compares += 1;  // tests wait for the next finished comparison
  }

  failed(e) {
    $("compare-status").textContent = `not compared: ${e.message}`;
    $("compare-box").dataset.state = "failed";
    window.studio.compares += 1;
  }

  show(a, b) {
    const rows = tables.differences(a.result, b.result);
    const colorOf = tables.differenceColors(rows);
    tables.showCompareTable(rows, colorOf, (name) => this.pick(name));
    tables.showReferenceTable(this.reference, $("compare-case").value, a.result, b.result);
    for (const [key, reply] of [["a", a], ["b", b]]) {
      this.views[key].colorOf = colorOf;
      this.views[key].show(reply.ir, reply.result);
    }
    const status = (r) => (r.result && r.result.cases[0] ? r.result.cases[0].status : "not solved");
    $("compare-label-a").textContent = `A: ${this.label(this.sides.a)} (${status(a)})`;
    $("compare-label-b").textContent = `B: ${this.label(this.sides.b)} (${status(b)})`;
    $("compare-status").textContent = "";
  }

  pick(name) {
    tables.selectCompareRow(name);
    for (const v of Object.values(this.views)) v.select(name);
  }
}

// The browser test's steps for the arrows, the selection from the editor's cursor and the
// compare view (studio_browser_test.mjs runs them). Each holds the page to the CLI: `sinew
// run --format json`, `sinew ir --format json`, `sinew compare --format json`.
import { execFileSync } from "node:child_process";
import { writeFileSync } from "node:fs";
import { join } from "node:path";

// The JSON that `sinew ARGS` prints on stdout (also when it exits non-zero).
function cliJson(sinew, args) {
  let out;
  try {
    out = execFileSync(sinew, args, { encoding: "utf8", stdio: ["ignore", "pipe", "ignore"], maxBuffer: 64 << 20 });
  } catch (e) {
    out = e.stdout;
  }
  return JSON.parse(out);
}

const textFile = (ctx, name, text) => {
  const file = join(ctx.work, name);
  writeFileSync(file, text);
  return file;
};

// ---- reactions and loads as arrows ------------------------------------------------------------

// The forces the CLI says the view must draw: each node's reaction and each load of the case.
function cliForces(ctx, file, args, caseName) {
  const run = cliJson(ctx.sinew, ["run", file, "--format", "json", "--case", caseName, ...args]).cases[0];
  const ir = cliJson(ctx.sinew, ["ir", file, "--format", "json", ...args]);
  const loads = ir.cases.find((c) => c.name === caseName).loads;
  return {
    reactions: run.nodes.filter((n) => n.reaction_N && Math.hypot(...n.reaction_N) > 0).map((n) => ({ node: n.name, force_N: n.reaction_N })),
    loads: loads.filter((l) => Math.hypot(...l.force_N) > 0).map((l) => ({ node: ir.nodes[l.node].name, force_N: l.force_N })),
  };
}

// Every arrow at its node with exactly the CLI's force, one per force, and one scale for all.
function checkArrows(ctx, what, shown, want) {
  const same = (kind, forces) => {
    const arrows = shown.filter((a) => a.kind === kind);
    return arrows.length === forces.length &&
      forces.every((f) => arrows.some((a) => a.node === f.node && a.force_N.every((x, i) => x === f.force_N[i])));
  };
  const n = want.reactions.length + want.loads.length;
  ctx.expect(`${what}: ${shown.length} arrows = ${want.reactions.length} reactions + ${want.loads.length} loads, each at its node with sinew run's force`,
    shown.length === n && same("reaction", want.reactions) && same("load", want.loads));
  const scales = shown.filter((a) => a.length_mm > a.floor_mm).map((a) => a.length_mm / Math.hypot(...a.force_N));
  const spread = scales.length ? Math.max(...scales) / Math.min(...scales) - 1 : 0;
  ctx.expect(`${what}: the arrows' lengths are proportional to the forces (spread ${spread.toExponential(1)})`, scales.length > 0 && spread < 1e-9);
}

const shownArrows = (page) => page.evaluate(() => window.studio.view.arrows());

export async function arrows(ctx) {
  const { page } = ctx;
  const before = await ctx.currentText(page);
  checkArrows(ctx, "case I", await shownArrows(page), cliForces(ctx, ctx.model, [], "I"));
  // A point load on a free node of case I: an orange arrow ending at it.
  const ir = cliJson(ctx.sinew, ["ir", ctx.model, "--format", "json"]);
  const free = ir.nodes.find((n) => n.kind === "free").name;
  await ctx.settle(() => page.evaluate((name) => {
    const editor = window.studio.editor;
    const doc = editor.state.doc.toString();
    const at = doc.indexOf("case I {\n") + "case I {\n".length;
    editor.dispatch({ changes: { from: at, insert: `  load ${name} (0, 0, 20) N\n` } });
  }, free));
  const file = textFile(ctx, "load.sinew", await ctx.currentText(page));
  const want = cliForces(ctx, file, [], "I");
  ctx.expect(`the load on ${free} is in the CLI's IR`, want.loads.length === 1 && want.loads[0].node === free);
  checkArrows(ctx, `case I with a load on ${free}`, await shownArrows(page), want);
  await ctx.compareText(page, `case I with a load on ${free}`, ["--case", "I"]);
  await ctx.showView(page);
  await ctx.shot("10-arrows");
  await page.click("#show-arrows");
  const hidden = await shownArrows(page);
  ctx.expect(`arrows toggled off: ${hidden.filter((a) => a.visible).length} of ${hidden.length} visible`, hidden.length > 0 && hidden.every((a) => !a.visible));
  await page.click("#show-arrows");
  ctx.expect("arrows toggled on again", (await shownArrows(page)).every((a) => a.visible));
  await ctx.settle(() => page.click("#undo"));
  ctx.expect("undo removed the load", (await ctx.currentText(page)) === before);
}

// ---- selection from the editor's cursor -------------------------------------------------------

const sameSet = (a, b) => a.length === b.length && a.every((x) => b.includes(x));

async function selection(page) {
  return page.evaluate(() => ({
    elements: [...document.querySelectorAll("#elements tbody tr.selected")].map((tr) => tr.dataset.element),
    nodes: [...document.querySelectorAll("#nodes tbody tr.selected")].map((tr) => tr.dataset.node),
    lit: window.studio.view.highlighted(),
  }));
}

// Waits (up to 5 s) for the tables' and the view's selection to be `want`, returns what it is.
async function waitSelection(page, want) {
  try {
    await page.waitForFunction((w) => {
      const rows = (sel, key) => [...document.querySelectorAll(sel)].map((tr) => tr.dataset[key]);
      const same = (a, b) => a.length === b.length && a.every((x) => b.includes(x));
      return same(rows("#elements tbody tr.selected", "element"), w.elements) && same(rows("#nodes tbody tr.selected", "node"), w.nodes);
    }, { timeout: 5000 }, want);
  } catch {
    // reported by the caller with what is selected
  }
  return selection(page);
}

// The entities the CLI's IR says a line made: own span on it, or (`frames`) a frame's.
function madeAt(ir, line, frames) {
  const on = (x) => {
    const p = ir.provenance[x.prov];
    return frames ? p.span.line !== line && p.frames.some((f) => f.span.line === line) : p.span.line === line;
  };
  return { elements: ir.elements.filter(on).map((e) => e.name), nodes: ir.nodes.filter(on).map((n) => n.name) };
}

// The cursor moved to `line` by the keyboard (ArrowDown from the line above) or the mouse.
// (The page's own placing of the cursor, a dispatch without a user event, selects nothing.)
async function moveCursor(page, line, how) {
  await page.evaluate((ln, key) => {
    const v = window.studio.editor;
    v.dispatch({ selection: { anchor: v.state.doc.line(key ? ln - 1 : ln).from }, scrollIntoView: true });
    v.focus();
  }, line, how === "key");
  if (how === "key") return page.keyboard.press("ArrowDown");
  await new Promise((r) => setTimeout(r, 200));  // the editor's scroll measured
  const at = await page.evaluate((ln) => {
    const v = window.studio.editor;
    const l = v.state.doc.line(ln);
    const c = v.coordsAtPos(l.from + Math.floor(l.text.length / 2));
    return { x: c.left, y: (c.top + c.bottom) / 2 };
  }, line);
  await page.mouse.click(at.x, at.y);
}

export async function cursor(ctx) {
  const { page } = ctx;
  const text = await ctx.currentText(page);
  const lines = text.split("\n");
  const lineOf = (prefix) => lines.findIndex((l) => l.startsWith(prefix)) + 1;
  const ir = cliJson(ctx.sinew, ["ir", textFile(ctx, "cursor.sinew", text), "--format", "json"]);
  const steps = [
    ["CD's statement", lineOf("CD = TENDON"), "key", false],
    ["FE's statement in the submodel Side (both sides' FE)", lineOf("  FE = TENDON"), "key", false],
    ["MC0's statement (a node)", lineOf("MC0 = JOINT"), "mouse", false],
    ["the MIRROR statement (everything it made)", lineOf("ulnar = MIRROR"), "mouse", true],
  ];
  for (const [what, line, how, frames] of steps) {
    const want = madeAt(ir, line, frames);
    await moveCursor(page, line, how);
    const got = await waitSelection(page, want);
    const lit = got.lit.elements.length + got.lit.nodes.length;
    ctx.expect(`cursor on line ${line} (${what}, by ${how === "key" ? "ArrowDown" : "a click"}) selects ` +
      `${[...want.elements, ...want.nodes].join(", ")} in the tables and the view`,
    want.elements.length + want.nodes.length > 0 && sameSet(got.elements, want.elements) && sameSet(got.nodes, want.nodes) &&
      sameSet(got.lit.elements, want.elements) && sameSet(got.lit.nodes, want.nodes),
    `tables ${got.elements.join(",")} / ${got.nodes.join(",")}, view ${lit}`);
    if (line === lineOf("  FE = TENDON")) await ctx.shot("12-cursor-selection");
  }
}

// ---- the compare view -------------------------------------------------------------------------

async function compared(page, action) {
  const before = await page.evaluate(() => window.studio.compares || 0);
  await action();
  await page.waitForFunction((n) => window.studio.compares > n && document.getElementById("compare-box").dataset.state !== "busy",
    { timeout: 60000 }, before);
  return page.$eval("#compare-box", (e) => e.dataset.state);
}

const tensions = (ctx, file, args) => {
  const c = cliJson(ctx.sinew, ["run", file, "--format", "json", ...args]).cases[0];
  return new Map(c.elements.map((e) => [e.name, e.tension_N]));
};

// Every row's A and B equal to the CLI's to the last bit (0 N), and B - A shown.
async function checkCompare(ctx, what, wantA, wantB) {
  const rows = await ctx.page.$$eval("#compare tbody tr", (trs) => trs.map((tr) => ({ ...tr.dataset })));
  const num = (s) => (s === "" ? undefined : Number(s));
  let worst = 0, bad = [];
  for (const r of rows) {
    const [a, b] = [num(r.tensionAN), num(r.tensionBN)];
    if (a !== wantA.get(r.element) || b !== wantB.get(r.element)) bad.push(r.element);
    if (a !== undefined && b !== undefined) worst = Math.max(worst, Math.abs(num(r.differenceN) - (b - a)));
  }
  const names = new Set([...wantA.keys(), ...wantB.keys()]);
  ctx.expect(`compare, ${what}: ${rows.length} rows, tension A and B equal sinew run's (0 N), B - A shown (worst ${worst.toExponential(1)} N)`,
    rows.length === names.size && bad.length === 0 && worst === 0 && rows.some((r) => r.differenceN !== "" && Number(r.differenceN) !== 0),
    `rows ${rows.length} vs ${names.size}; differ: ${bad.join(",")}`);
}

// The reference rows of `caseName` against `sinew compare --format json` (1e-9 N).
async function checkReference(ctx, what, caseName, compareArgs) {
  const json = cliJson(ctx.sinew, ["compare", ...compareArgs, "--reference", ctx.reference, "--format", "json"]);
  const want = json.rows.filter((r) => r.case === caseName);
  const rows = await ctx.page.$$eval("#reference tbody tr", (trs) => trs.map((tr) => ({ ...tr.dataset })));
  const close = (s, x) => (x === undefined || x === null ? s === "" : s !== "" && Math.abs(Number(s) - x) <= 1e-9);
  let bad = [];
  want.forEach((w, i) => {
    const r = rows[i] || {};
    const ok = r.refElement === w.element && close(r.paper1N, w.paper_model1_N) && close(r.paper2N, w.paper_model2_N) &&
      close(r.sinewAN, w.model1_N) && close(r.sinewBN, w.model2_N);
    if (!ok) bad.push(w.element);
  });
  const mae = await ctx.page.$eval("#reference tfoot tr", (tr) => ({ ...tr.dataset }));
  const summary = json.cases.find((c) => c.case === caseName);
  ctx.expect(`reference table, ${what}: ${rows.length} rows of case ${caseName} equal sinew compare's (paper and sinew, 1e-9 N), ` +
    `mean |sinew - paper| ${Number(mae.maeAN).toFixed(2)} / ${Number(mae.maeBN).toFixed(2)} N as sinew compare's`,
  want.length > 0 && rows.length === want.length && bad.length === 0 && close(mae.maeAN, summary.mae_model1_N) && close(mae.maeBN, summary.mae_model2_N),
  `rows ${rows.length} vs ${want.length}; differ: ${bad.join(",")}`);
}

export async function compareView(ctx) {
  const { page, model } = ctx;
  const winslow = ["--variant", "topology=winslow"], garcia = ["--variant", "topology=garcia_elias"];
  let state = await compared(page, () => page.click("#compare-box summary"));
  ctx.expect(`compare opened: ${state}`, state === "done");
  const labels = await page.$$eval(".compare-label", (ls) => ls.map((l) => l.textContent));
  ctx.expect(`compare defaults: ${labels.join(" | ")}`, /topology=winslow/.test(labels[0]) && /topology=garcia_elias/.test(labels[1]));
  await checkCompare(ctx, "case I, topology winslow vs garcia_elias",
    tensions(ctx, model, ["--case", "I", ...winslow]), tensions(ctx, model, ["--case", "I", ...garcia]));
  const models = [model, "--model1", "topology=winslow", "--model2", "topology=garcia_elias"];
  await checkReference(ctx, "the paper's table", "I", models);
  await page.$eval("#compare-box", (e) => e.scrollIntoView({ block: "start" }));
  await ctx.shot("11-compare");
  await page.$eval("#reference-box", (e) => e.scrollIntoView({ block: "end" }));
  await ctx.shot("11b-compare-reference");

  const started = Date.now();
  state = await compared(page, () => page.select("#compare-case", "II"));
  console.log(`measured: a comparison (two solves, the views and tables) ${Date.now() - started} ms after the case select`);
  await checkCompare(ctx, "case II", tensions(ctx, model, ["--case", "II", ...winslow]), tensions(ctx, model, ["--case", "II", ...garcia]));
  await checkReference(ctx, "case II", "II", models);

  // Two given files: B is the second model file (case I's EC at 20 N), as the CLI solves it.
  const b = await page.$$eval("#compare-b-file option", (os) => os.map((o) => o.value).find((v) => v.endsWith("finger-b.sinew")));
  state = await compared(page, () => page.select("#compare-b-file", b));
  await compared(page, () => page.select("#compare-case", "I"));
  await checkCompare(ctx, "case I, finger.sinew vs finger-b.sinew (two files)",
    tensions(ctx, model, ["--case", "I", ...winslow]), tensions(ctx, ctx.modelB, ["--case", "I"]));
  await checkReference(ctx, "two files", "I", [model, ctx.modelB]);
  await page.click("#compare-box summary");  // closed: the next steps solve one model
}

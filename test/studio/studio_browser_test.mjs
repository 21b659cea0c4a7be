// The studio in a real browser (Debian's chromium, headless, driven by puppeteer-core from
// web/node_modules): open a copy of studies/extensor/finger.sinew, wait for `solved`, and
// hold every number and diagnostic on the page to what the CLI says of the same text.
// Screenshots of each step go to WORKDIR/*.png (docs/studio.md uses copies of them).
// usage: node studio_browser_test.mjs SINEW SOURCE_ROOT WORKDIR   (exit 77: skipped)
import { execFileSync, spawn } from "node:child_process";
import { copyFileSync, existsSync, mkdirSync, readFileSync, rmSync, writeFileSync } from "node:fs";
import { createRequire } from "node:module";
import { join } from "node:path";
import * as steps from "./studio_browser_steps.mjs";

const [sinew, root, work] = process.argv.slice(2);
const CHROMIUM = process.env.SINEW_CHROMIUM || "/usr/bin/chromium";
const skip = (why) => { console.log(`SKIPPED: ${why}`); process.exit(77); };
if (!existsSync(CHROMIUM)) skip(`no ${CHROMIUM} (scripts/install-deps installs chromium)`);
if (!existsSync(join(root, "web/node_modules/puppeteer-core"))) skip("web/node_modules has no puppeteer-core (run npm ci in web/)");
const puppeteer = createRequire(join(root, "web/package.json"))("puppeteer-core");

rmSync(work, { recursive: true, force: true });
mkdirSync(work, { recursive: true });
const model = join(work, "finger.sinew");
copyFileSync(join(root, "studies/extensor/finger.sinew"), model);
// For the compare view: a second model (case I with EC at 20 N) and the paper's table.
const modelB = join(work, "finger-b.sinew");
writeFileSync(modelB, readFileSync(model, "utf8").replace("case I {\n  force EC 25 N", "case I {\n  force EC 20 N"));
const reference = join(work, "paper_table.csv");
copyFileSync(join(root, "studies/extensor/paper_table.csv"), reference);
let failures = 0;
const expect = (what, ok, detail = "") => {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}${ok || !detail ? "" : `: ${detail}`}`);
  if (!ok) failures += 1;
};

// `sinew run --format json` of the file, case first (or the one named), with extra options.
function cliTensions(file, args) {
  let out;
  try {
    out = execFileSync(sinew, ["run", file, "--format", "json", ...args], { encoding: "utf8", stdio: ["ignore", "pipe", "ignore"] });
  } catch (e) {
    out = e.stdout;
  }
  const c = JSON.parse(out).cases[0];
  return new Map(c.elements.map((e) => [e.name, e.tension_N]));
}

function cliDiagnostics(text) {
  const file = join(work, "typo.sinew");
  writeFileSync(file, text);
  let out;
  try {
    out = execFileSync(sinew, ["check", file, "--diagnostics-format", "json"], { encoding: "utf8", stdio: ["ignore", "ignore", "pipe"] });
  } catch (e) {
    out = e.stderr;
  }
  return JSON.parse(out).diagnostics.filter((d) => d.level === "error");
}

async function pageTensions(page) {
  const rows = await page.$$eval("#elements tbody tr", (trs) => trs.map((tr) => [tr.dataset.element, tr.dataset.tensionN]));
  return new Map(rows.map(([name, t]) => [name, Number(t)]));
}

function compare(what, shown, expected) {
  let worst = 0;
  let missing = [];
  for (const [name, t] of expected) {
    if (!shown.has(name)) missing.push(name);
    else worst = Math.max(worst, Math.abs(shown.get(name) - t));
  }
  const ok = missing.length === 0 && shown.size === expected.size && worst <= 1e-9;
  expect(`${what}: ${shown.size} tensions match sinew run (worst |diff| ${worst.toExponential(1)} N)`, ok,
    `missing ${missing.join(",")}, rows ${shown.size} vs ${expected.size}`);
}

// The next solve (or failed check) after `action`, in state `want`.
async function settle(page, action, want = "solved") {
  const before = await page.evaluate(() => window.studio.solves);
  await action();
  await page.waitForFunction((n) => window.studio.solves > n && document.body.dataset.state !== "busy", { timeout: 60000 }, before);
  const state = await page.evaluate(() => document.body.dataset.state);
  expect(`state is ${want}`, state === want, `it is ${state}`);
}

const currentText = (page) => page.evaluate(() => window.studio.editor.state.doc.toString());
const lineOf = (text, prefix) => text.split("\n").find((l) => l.startsWith(prefix)) || "";

// The editor's text solved by the CLI with `args`, compared with the page's tensions.
async function compareText(page, what, args) {
  const file = join(work, "construct.sinew");
  writeFileSync(file, await currentText(page));
  const expected = cliTensions(file, args);
  compare(what, await pageTensions(page), expected);
  return expected;
}

// Drags node `name`'s sphere in the view by (dx, dy) pixels with the mouse.
async function dragNode(page, name, dx, dy) {
  await showView(page);
  const at = await page.evaluate((n) => window.studio.view.screenOf(n), name);
  await page.mouse.move(at.x, at.y);
  await page.mouse.down();
  await page.mouse.move(at.x + dx / 2, at.y + dy / 2, { steps: 4 });
  await page.mouse.move(at.x + dx, at.y + dy, { steps: 4 });
  await page.mouse.up();
}

// Picking rows of the tables below may have scrolled the view away: bring it back.
const showView = (page) => page.evaluate(() => document.getElementById("view").scrollIntoView({ block: "nearest" }));

// The point at fractions (fx, fy) of the view, in client pixels, the view scrolled into sight.
async function viewPoint(page, fx, fy) {
  await showView(page);
  return page.$eval("#view", (e, fx, fy) => {
    const r = e.getBoundingClientRect();
    return { x: r.left + r.width * fx, y: r.top + r.height * fy };
  }, fx, fy);
}

const differs = (a, b) => [...a].some(([name, t]) => Math.abs(t - b.get(name)) > 1e-6);

// Interactive construction: a computed node refuses to move; + node, + strand to it, a drag
// of it rewrites its literal coordinates; undo and redo; + surface. Each step's text is
// solved by the CLI and compared with the page.
async function construction(page, shot, args) {
  const before = await currentText(page);
  await page.evaluate(() => { document.getElementById("notice").textContent = ""; });
  await dragNode(page, "MC0", 40, -30);
  await page.waitForFunction(() => /cannot be moved/.test(document.getElementById("notice").textContent), { timeout: 30000 });
  const refusal = await page.$eval("#notice", (e) => e.textContent);
  expect(`drag of MC0 (at p_base, a let) refused in the page: ${refusal}`,
    /`MC0` cannot be moved in the text: its position is computed/.test(refusal));
  expect("the refused drag left the text alone", (await currentText(page)) === before);
  await shot("7-drag-refused");

  await page.click("#add-node");
  const box = await viewPoint(page, 0.3, 0.3);
  await settle(page, () => page.mouse.click(box.x, box.y));
  const node = lineOf(await currentText(page), "N1 = ");
  expect(`+ node added \`${node}\``, /^N1 = JOINT \(-?[0-9.]+, -?[0-9.]+, -?[0-9.]+\) mm 1 mm \/GROUNDED/.test(node));
  const withNode = await compareText(page, "with N1", args);

  await page.click("#add-strand");
  await page.click('#nodes tr[data-node="N1"]');
  await settle(page, () => page.click('#nodes tr[data-node="radial.F"]'));
  const strand = lineOf(await currentText(page), "S2 = ");
  expect(`+ strand added \`${strand}\``, /^S2 = TENDON N1 radial\.F [0-9.]+ mm 1 GPa 0\.5 mm/.test(strand));
  const withStrand = await compareText(page, "with S2 = N1 -> radial.F", args);

  // The drag: in the lateral view (along -y) the node moves in x and z, its y is kept.
  // Away from radial.F on the screen, so that S2 is stretched rather than slack.
  const beforeDrag = await currentText(page);
  const [n1, f] = await page.evaluate(() => ["N1", "radial.F"].map((n) => window.studio.view.screenOf(n)));
  const away = Math.hypot(n1.x - f.x, n1.y - f.y) || 1;
  await settle(page, () => dragNode(page, "N1", (60 * (n1.x - f.x)) / away, (60 * (n1.y - f.y)) / away));
  const dragged = lineOf(await currentText(page), "N1 = ");
  const xyz = (l) => (/\(([^)]*)\)/.exec(l) || ["", ""])[1].split(",").map(Number);
  const [p0, p1] = [xyz(node), xyz(dragged)];
  expect(`drag of N1 rewrote its literal: \`${dragged}\``, dragged.endsWith(" mm 1 mm /GROUNDED  % added in the studio") &&
    p1.length === 3 && p1[0] !== p0[0] && p1[2] !== p0[2] && p1[1] === p0[1]);
  const notice = await page.$eval("#notice", (e) => e.textContent);
  expect(`the page says what moved: ${notice}`, notice.startsWith("moved N1 to ("));
  const afterDrag = await compareText(page, "N1 dragged", args);
  expect("the drag changed the tensions (S2 stretched)", differs(afterDrag, withStrand));
  await shot("8-dragged-node");

  await settle(page, () => page.click("#undo"));
  expect("undo restored the text before the drag", (await currentText(page)) === beforeDrag);
  compare("undone", await pageTensions(page), withStrand);
  await settle(page, () => page.click("#redo"));
  expect("redo brought the drag back", lineOf(await currentText(page), "N1 = ") === dragged);

  // A coordinate that names a param: the drag rewrites the param's default instead.
  await settle(page, () => page.evaluate(() => {
    const editor = window.studio.editor;
    const doc = editor.state.doc.toString();
    const line = doc.indexOf("N1 = JOINT (");
    const from = line + "N1 = JOINT (".length;
    const to = doc.indexOf(",", from);
    editor.dispatch({ changes: [{ from: line, insert: `param n1_x = ${doc.slice(from, to)}\n` }, { from, to, insert: "n1_x" }] });
  }));
  const paramBefore = lineOf(await currentText(page), "param n1_x = ");
  const [n1p, fp] = await page.evaluate(() => ["N1", "radial.F"].map((n) => window.studio.view.screenOf(n)));
  const awayp = Math.hypot(n1p.x - fp.x, n1p.y - fp.y) || 1;
  await settle(page, () => dragNode(page, "N1", (40 * (n1p.x - fp.x)) / awayp, (40 * (n1p.y - fp.y)) / awayp));
  const paramAfter = lineOf(await currentText(page), "param n1_x = ");
  const nodeAfter = lineOf(await currentText(page), "N1 = ");
  expect(`drag of N1 at (n1_x, ...) rewrote the param's default: \`${paramBefore}\` -> \`${paramAfter}\`, \`${nodeAfter}\``,
    /^param n1_x = [0-9.]+$/.test(paramAfter) && paramAfter !== paramBefore && nodeAfter.startsWith("N1 = JOINT (n1_x, 0, "));
  expect("the page names the param it rewrote", (await page.$eval("#notice", (e) => e.textContent)).includes("param n1_x = "));
  await compareText(page, "N1 dragged through param n1_x", args);

  await page.select("#surface-kind", "sphere");
  await page.click("#add-surface");
  const at = await viewPoint(page, 0.4, 0.4);
  await settle(page, () => page.mouse.click(at.x, at.y));
  const sphere = lineOf(await currentText(page), "SP1 = ");
  expect(`+ surface added \`${sphere}\``, /^SP1 = SPHERE \(-?[0-9.]+, -?[0-9.]+, -?[0-9.]+\) mm 3 mm/.test(sphere));
  await compareText(page, "with SP1", args);
  await shot("9-added-surface");
  expect("N1 alone changes nothing it is not tied to", !differs(withNode, cliTensions(addedFileOf(before), args)));
}

function addedFileOf(text) {
  const file = join(work, "before-construction.sinew");
  writeFileSync(file, text);
  return file;
}

function startStudio() {
  const proc = spawn(sinew, ["studio", model, modelB, reference, "--port", "0", "--no-open"], { stdio: ["ignore", "pipe", "inherit"] });
  return new Promise((resolve, reject) => {
    let out = "";
    proc.stdout.on("data", (d) => {
      out += d;
      const m = /http:\/\/127\.0\.0\.1:\d+\/\?token=[0-9a-f]+/.exec(out);
      if (m) resolve({ proc, url: m[0] });
    });
    proc.on("exit", (code) => reject(new Error(`sinew studio exited ${code}: ${out}`)));
  });
}

async function run(page, url) {
  const shot = (name) => page.screenshot({ path: join(work, `${name}.png`) });
  await page.goto(url);
  await page.waitForFunction(() => document.body.dataset.state === "solved", { timeout: 60000 });
  compare("open, case I", await pageTensions(page), cliTensions(model, ["--case", "I"]));
  await shot("1-solved");

  const ctx = { page, sinew, work, model, modelB, reference, expect, shot, currentText, compareText, showView,
    settle: (action, want) => settle(page, action, want) };
  await steps.arrows(ctx);
  await steps.cursor(ctx);
  await steps.compareView(ctx);
  compare("after the compare view, case I", await pageTensions(page), cliTensions(model, ["--case", "I"]));

  // A misspelled name: the diagnostic the CLI gives for the same text, at its line.
  const text = readFileSync(model, "utf8");
  const line = text.split("\n").findIndex((l) => l.trim() === "force EC 25 N") + 1;
  const typo = text.split("\n").map((l, i) => (i + 1 === line ? l.replace("force EC", "force ECX") : l)).join("\n");
  const want = cliDiagnostics(typo)[0];
  await page.evaluate((ln) => {
    const view = window.studio.editor;
    const l = view.state.doc.line(ln);
    view.dispatch({ selection: { anchor: l.from + l.text.indexOf("EC") + 2 } });
    view.focus();
  }, line);
  const typed = Date.now();
  await page.keyboard.type("X");
  const selector = `#diagnostics li[data-code="${want.code}"][data-line="${want.spans[0].line_start}"]`;
  await page.waitForSelector(selector, { timeout: 30000 });
  const latency = Date.now() - typed;
  expect(`typo: ${want.code} at line ${want.spans[0].line_start} shown (${latency} ms after the keystroke)`, want.spans[0].line_start === line);
  const t = await page.evaluate(() => window.studio.timings[window.studio.timings.length - 1]);
  console.log(`measured: keystroke-to-diagnostic ${latency} ms seen by the test; in the page: ` +
    `debounce ${(t.check_sent_ms - t.changed_ms).toFixed(0)} ms, check request ` +
    `${(t.check_replied_ms - t.check_sent_ms).toFixed(0)} ms, showing ` +
    `${(t.diagnostics_shown_ms - t.check_replied_ms).toFixed(0)} ms, keystroke to shown ` +
    `${(t.diagnostics_shown_ms - t.changed_ms).toFixed(0)} ms`);
  await page.waitForFunction(() => document.body.dataset.state === "failed", { timeout: 30000 });
  await shot("2-diagnostic");
  // The engine's fix (the diagnostic's `fixes`), applied from the editor's lint panel as a
  // user would: it puts `EC` back, and the model solves as before.
  const fix = want.fixes && want.fixes[0];
  expect(`typo: the CLI's diagnostic carries a fix (${fix && fix.replacement})`, fix && fix.replacement === "EC");
  await page.evaluate(() => window.studio.editor.focus());
  await page.keyboard.down("Control");
  await page.keyboard.down("Shift");
  await page.keyboard.press("KeyM");
  await page.keyboard.up("Shift");
  await page.keyboard.up("Control");
  await page.waitForSelector(".cm-panel.cm-panel-lint .cm-diagnosticAction", { timeout: 10000 });
  await settle(page, () => page.click(".cm-panel.cm-panel-lint .cm-diagnosticAction"));
  const fixedLine = await page.evaluate((ln) => window.studio.editor.state.doc.line(ln).text, line);
  expect(`typo: the fix restored the line (${fixedLine.trim()})`, fixedLine.trim() === "force EC 25 N");
  compare("typo fixed, case I", await pageTensions(page), cliTensions(model, ["--case", "I"]));

  await settle(page, () => page.select("#case", "II"));
  compare("case II", await pageTensions(page), cliTensions(model, ["--case", "II"]));
  await shot("3-case-II");

  await settle(page, () => page.select("#variant-topology", "garcia_elias"));
  compare("variant topology=garcia_elias, case II", await pageTensions(page),
    cliTensions(model, ["--case", "II", "--variant", "topology=garcia_elias"]));
  await shot("4-variant");
  await settle(page, () => page.select("#variant-topology", "winslow"));

  await page.click("#param-shift_F", { clickCount: 3 });
  await settle(page, async () => { await page.keyboard.type("1.5"); await page.keyboard.press("Tab"); });
  compare("param shift_F = 1.5 mm, case II", await pageTensions(page),
    cliTensions(model, ["--case", "II", "--variant", "topology=winslow", "--set", "shift_F=1.5 mm"]));
  await shot("5-param");

  // The toolbar: + strand, then two nodes picked in the node table, is a TENDON statement in
  // the text, solved as the CLI solves that text.
  await page.click("#add-strand");
  await page.click('#nodes tr[data-node="A"]');
  await settle(page, () => page.click('#nodes tr[data-node="radial.F"]'));
  const added = await page.evaluate(() => window.studio.editor.state.doc.toString());
  expect("+ strand added `S1 = TENDON A radial.F ...` before the cases",
    /\nS1 = TENDON A radial\.F [0-9.]+ mm 1 GPa 0\.5 mm.*\ncase I \{/.test(added));
  const addedFile = join(work, "added.sinew");
  writeFileSync(addedFile, added);
  compare("with S1, case II", await pageTensions(page),
    cliTensions(addedFile, ["--case", "II", "--variant", "topology=winslow", "--set", "shift_F=1.5 mm"]));
  await shot("5b-added-strand");

  await construction(page, shot, ["--case", "II", "--variant", "topology=winslow", "--set", "shift_F=1.5 mm"]);

  // Save: the text on disk is the editor's, and a reload gets the same model back.
  await settle(page, async () => {
    await page.evaluate(() => {
      const view = window.studio.editor;
      view.dispatch({ selection: { anchor: view.state.doc.length } });
      view.focus();
    });
    await page.keyboard.type("\n% saved by the studio test\n");
  });
  const editorText = await page.evaluate(() => window.studio.editor.state.doc.toString());
  await page.click("#save");
  await page.waitForFunction(() => /^saved /.test(document.getElementById("status").textContent), { timeout: 30000 });
  const onDisk = readFileSync(model, "utf8");
  expect("save wrote the editor's text to the file", onDisk === editorText && onDisk.includes("% saved by the studio test"));
  await page.goto(url.replace(/\?token=.*/, ""));  // the cookie is enough now
  await page.waitForFunction(() => document.body.dataset.state === "solved", { timeout: 60000 });
  const reloaded = await page.evaluate(() => window.studio.editor.state.doc.toString());
  expect("reload shows the saved text", reloaded === onDisk);
  compare("reloaded, case I", await pageTensions(page), cliTensions(model, ["--case", "I"]));
  await page.click("#view-dorsal");
  await shot("6-reloaded-dorsal");
}

const { proc, url } = await startStudio();
let browser = null;
try {
  browser = await puppeteer.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--window-size=1400,900"],
    defaultViewport: { width: 1400, height: 900 },
  });
  const page = await browser.newPage();
  page.on("pageerror", (e) => expect(`no error on the page (${e.message})`, false));
  await run(page, url);
} catch (e) {
  expect(`the test ran to its end (${e.message})`, false);
} finally {
  if (browser) await browser.close();
  proc.kill("SIGINT");  // the studio never outlives the test
}
console.log(`${failures} failures`);
process.exit(failures ? 1 : 0);

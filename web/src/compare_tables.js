// The compare view's tables and colours. Contract for tests (docs/studio.md): each row of
// #compare carries data-element, data-tension-a-n, data-tension-b-n (the run JSONs'
// tension_N as String(number), "" where that model has no such element); each row of
// #reference data-ref-element, data-paper1-n, data-paper2-n, data-sinew-a-n, data-sinew-b-n.
import * as THREE from "three";
import { joinReference } from "./reference.js";

const fmt = (x) => (x === null || x === undefined ? "" : String(Number(x.toPrecision(6))));
const raw = (x) => (x === null || x === undefined ? "" : String(x));

function element(tag, attrs = {}, text = "") {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text) e.textContent = text;
  return e;
}

function row(attrs, values) {
  const tr = element("tr", attrs);
  for (const v of values) tr.append(element("td", {}, v));
  return tr;
}

const solvedCase = (result) => {
  const c = result && result.cases[0];
  return c && c.converged ? c : null;
};

// Both models' elements (A's order, then B's others): {name, kind, a, b, diff} (N, null: absent).
export function differences(resultA, resultB) {
  const a = solvedCase(resultA), b = solvedCase(resultB);
  const ta = new Map(a ? a.elements.map((e) => [e.name, e]) : []);
  const tb = new Map(b ? b.elements.map((e) => [e.name, e]) : []);
  const names = [...ta.keys(), ...[...tb.keys()].filter((n) => !ta.has(n))];
  return names.map((name) => {
    const ea = ta.get(name), eb = tb.get(name);
    const va = ea ? ea.tension_N : null, vb = eb ? eb.tension_N : null;
    return { name, kind: (ea || eb).kind, a: va, b: vb, diff: va !== null && vb !== null ? vb - va : null };
  });
}

const GREY = new THREE.Color(0x9aa4ae), RED = new THREE.Color(0xe8321e), BLUE = new THREE.Color(0x2a6ee8);

// An element's colour by B - A: grey for none, red for more tension in B, blue for less; its
// thickness by |B - A| over the largest |B - A| of the strands.
export function differenceColors(rows) {
  const diffs = new Map(rows.filter((r) => r.diff !== null).map((r) => [r.name, r.diff]));
  const max = Math.max(1e-9, ...rows.filter((r) => r.diff !== null && r.kind !== "bone").map((r) => Math.abs(r.diff)));
  return (name) => {
    if (!diffs.has(name)) return { color: GREY.clone(), t: 0.1 };
    const s = diffs.get(name) / max;
    return { color: GREY.clone().lerp(s > 0 ? RED : BLUE, Math.min(1, Math.abs(s))), t: Math.min(1, Math.abs(s)) };
  };
}

export function showCompareTable(rows, colorOf, onPick) {
  const body = document.querySelector("#compare tbody");
  body.replaceChildren(...rows.map((r) => {
    const pct = r.diff !== null && Math.abs(r.a) >= 0.05 ? fmt((r.diff / r.a) * 100) : "";
    const tr = row({ "data-element": r.name, "data-tension-a-n": raw(r.a), "data-tension-b-n": raw(r.b), "data-difference-n": raw(r.diff) },
      [r.name, r.kind, fmt(r.a), fmt(r.b), fmt(r.diff), pct]);
    if (r.diff !== null && r.kind !== "bone") tr.cells[4].style.background = `#${colorOf(r.name).color.getHexString()}`;
    tr.addEventListener("click", () => onPick(r.name));
    return tr;
  }));
}

export function selectCompareRow(name) {
  for (const tr of document.querySelectorAll("#compare tbody tr")) tr.classList.toggle("selected", tr.dataset.element === name);
}

// The reference's rows of case `caseName` beside A's and B's tensions (or why there are none).
export function showReferenceTable(reference, caseName, resultA, resultB) {
  const box = document.getElementById("reference-box");
  box.hidden = !reference;
  if (!reference) return;
  const caption = document.querySelector("#reference caption");
  const body = document.querySelector("#reference tbody");
  const foot = document.querySelector("#reference tfoot");
  const joined = joinReference(reference.rows, caseName, solvedCase(resultA), solvedCase(resultB));
  caption.textContent = reference.error ? `${reference.path}: ${reference.error}` :
    `${reference.path}, case ${caseName}${joined.rows.length ? "" : ": no rows for this case"}`;
  body.replaceChildren(...joined.rows.map((r) => row(
    { "data-ref-element": r.element, "data-paper1-n": raw(r.model1), "data-paper2-n": raw(r.model2), "data-sinew-a-n": raw(r.sinewA), "data-sinew-b-n": raw(r.sinewB) },
    [r.element, fmt(r.model1), fmt(r.sinewA), fmt(r.diffA), fmt(r.model2), fmt(r.sinewB), fmt(r.diffB)])));
  foot.replaceChildren(row({ "data-mae-a-n": raw(joined.maeA), "data-mae-b-n": raw(joined.maeB) },
    ["mean |sinew - paper|", "", "", fmt(joined.maeA), "", "", fmt(joined.maeB)]));
}

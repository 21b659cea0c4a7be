// Interactive construction: the toolbar's statements and a dragged node's rewrite, each as
// one edit of the text (one undo step: isolateHistory keeps CodeMirror from merging two
// quick edits). The text stays the one source of truth; these only write into it.
import { isolateHistory } from "@codemirror/commands";
import { offsetOf } from "./editor.js";

// A length as a literal: 0.001 mm, trailing zeros dropped (as the server writes a drag).
export function mm(x) {
  const s = (Math.round(x * 1000) / 1000).toFixed(3).replace(/\.?0+$/, "");
  return s === "-0" ? "0" : s;
}

const vec = (p) => `(${p.map(mm).join(", ")}) mm`;

// `prefix` + the first k whose name no node, element or surface of the model has.
export function freshName(ir, prefix) {
  const names = new Set([...ir.nodes, ...ir.elements, ...ir.surfaces].map((x) => x.name));
  let k = 1;
  while (names.has(`${prefix}${k}`)) ++k;
  return `${prefix}${k}`;
}

// The statement before the first top-level `case` (or at the end), as one undoable edit.
export function insertStatement(editor, statement) {
  const doc = editor.state.doc;
  let from = doc.length;
  let insert = `${doc.length && !doc.toString().endsWith("\n") ? "\n" : ""}${statement}\n`;
  for (let i = 1; i <= doc.lines; ++i) {
    if (/^case\s/.test(doc.line(i).text)) {
      from = doc.line(i).from;
      insert = `${statement}\n`;
      break;
    }
  }
  editor.dispatch({
    changes: { from, insert },
    selection: { anchor: from },
    scrollIntoView: true,
    annotations: isolateHistory.of("full"),
  });
}

// A TENDON between two nodes, its rest length their start distance (mm), the finger model's
// string (1 GPa, r 0.5 mm).
export function strandStatement(ir, a, b) {
  const at = (name) => ir.nodes.find((n) => n.name === name).position_mm;
  const length = Math.hypot(...at(a).map((x, i) => x - at(b)[i]));
  return `${freshName(ir, "S")} = TENDON ${a} ${b} ${length.toFixed(3)} mm 1 GPa 0.5 mm  % added in the studio`;
}

// A joint of radius 1 mm at `p` (mm), grounded unless `kind` is "free".
export function nodeStatement(ir, p, kind) {
  const flag = kind === "free" ? "" : " /GROUNDED";
  return `${freshName(ir, "N")} = JOINT ${vec(p)} 1 mm${flag}  % added in the studio`;
}

// A fixed sphere, or a cylinder along y (the finger's joint axes), of radius 3 mm at `p`.
export function surfaceStatement(ir, p, kind) {
  if (kind === "cylinder") return `${freshName(ir, "CY")} = CYLINDER ${vec(p)} (0, 1, 0) 3 mm  % added in the studio`;
  return `${freshName(ir, "SP")} = SPHERE ${vec(p)} 3 mm  % added in the studio`;
}

// The server's edits for a dragged node (POST /api/move), applied together as one step.
export function applyEdits(editor, edits) {
  const doc = editor.state.doc;
  const changes = edits.map((e) => ({
    from: offsetOf(doc, e.line_start, e.column_start),
    to: offsetOf(doc, e.line_end, e.column_end),
    insert: e.replacement,
  }));
  editor.dispatch({ changes, annotations: isolateHistory.of("full") });
}

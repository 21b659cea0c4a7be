// The model's text: a CodeMirror 6 editor with sinew highlighting and the engine's
// diagnostics as underlines (pushed with setDiagnostics, not computed here).
import { EditorView, basicSetup } from "codemirror";
import { setDiagnostics } from "@codemirror/lint";
import { sinewLanguage } from "./language.js";

// 1-based line and column in code points (docs/cli.md) -> a document offset (UTF-16).
export function offsetOf(doc, line, column) {
  if (line < 1 || line > doc.lines) return doc.length;
  const l = doc.line(line);
  let offset = l.from;
  for (let c = 1; c < column && offset < l.to; ++c) {
    const code = doc.sliceString(offset, offset + 2).codePointAt(0);
    offset += code > 0xffff ? 2 : 1;
  }
  return offset;
}

// onCursor(pos): the user moved the cursor (a click, the keys; not a jump made by the page).
export function createEditor(parent, text, onChange, onCursor = () => {}) {
  const moved = (u) => u.selectionSet && u.transactions.some((tr) => tr.isUserEvent("select"));
  return new EditorView({
    doc: text,
    parent,
    extensions: [
      basicSetup,
      sinewLanguage,
      EditorView.updateListener.of((u) => {
        if (u.docChanged) onChange();
        if (moved(u)) onCursor(u.state.selection.main.head);
      }),
    ],
  });
}

// The engine's machine-applicable fixes (the diagnostic's `fixes`, docs/cli.md) in this file,
// each a replacement of its own span. A did-you-mean without a fix (a name reached through
// `J[i]`, which the span does not spell) offers none rather than a guess.
function fixesOf(d, path, doc) {
  const actions = [];
  for (const f of d.fixes || []) {
    if (f.span.file !== path) continue;
    const from = offsetOf(doc, f.span.line_start, f.span.column_start);
    const to = offsetOf(doc, f.span.line_end, f.span.column_end);
    actions.push({
      name: `use ${f.replacement}`,
      apply: (view) => view.dispatch({ changes: { from, to, insert: f.replacement } }),
    });
  }
  return actions;
}

// Underlines for the diagnostics whose primary span is in `path`.
export function showDiagnostics(view, path, diagnostics) {
  const doc = view.state.doc;
  const marks = [];
  for (const d of diagnostics) {
    const span = (d.spans || []).find((s) => s.is_primary && s.file === path);
    if (!span) continue;
    const from = offsetOf(doc, span.line_start, span.column_start);
    let to = offsetOf(doc, span.line_end, span.column_end);
    if (to <= from) to = Math.min(doc.length, from + 1);
    const help = (d.children || []).map((c) => `${c.level}: ${c.message}`).join("\n");
    marks.push({
      from, to,
      severity: d.level === "error" ? "error" : d.level === "warning" ? "warning" : "info",
      source: d.code,
      message: d.message + (help ? "\n" + help : ""),
      actions: fixesOf(d, path, doc),
    });
  }
  view.dispatch(setDiagnostics(view.state, marks));
}

export function goToLine(view, line) {
  if (line < 1 || line > view.state.doc.lines) return;
  const pos = view.state.doc.line(line).from;
  view.dispatch({ selection: { anchor: pos }, scrollIntoView: true });
  view.focus();
}

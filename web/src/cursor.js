// Selection from the editor's cursor: the nodes and elements whose statement holds the
// cursor, through the provenance spans of the IR JSON (sinew ir --format json). The
// innermost span that contains the cursor wins: a statement's own span (`FE = TENDON ...` in
// a submodel: every instance's FE), else a frame's (the loop, instance or mirror statement
// that made them: all of theirs).
import { offsetOf } from "./editor.js";

// The document offset `bytes` UTF-8 bytes after `from` (spans count bytes, the editor UTF-16).
function advanceBytes(doc, from, bytes) {
  let pos = from;
  while (bytes > 0 && pos < doc.length) {
    const code = doc.sliceString(pos, pos + 2).codePointAt(0);
    bytes -= code < 0x80 ? 1 : code < 0x800 ? 2 : code < 0x10000 ? 3 : 4;
    pos += code > 0xffff ? 2 : 1;
  }
  return pos;
}

// A span of `path` as a document range {from, to, key}, or null (another file, no position).
function rangeOf(doc, span, path, cache) {
  if (!span || span.file !== path || !span.line) return null;
  const key = `${span.byte_start}:${span.byte_end}`;
  if (!cache.has(key)) {
    const from = offsetOf(doc, span.line, span.column);
    cache.set(key, { from, to: advanceBytes(doc, from, span.byte_end - span.byte_start), key });
  }
  return cache.get(key);
}

// Every (entity, range) pair whose range holds `pos` (from <= pos <= to), or, when none does,
// whose range meets the cursor's line (the cursor in an indentation or after a comment).
function hitsAt(ir, doc, path, pos) {
  const all = rangesOf(ir, doc, path);
  const inside = all.filter((h) => h.r.from <= pos && pos <= h.r.to);
  if (inside.length) return inside;
  const line = doc.lineAt(pos);
  return all.filter((h) => h.r.from <= line.to && line.from <= h.r.to);
}

// Every (entity, range) pair of the IR's nodes and elements in `path`.
function rangesOf(ir, doc, path) {
  const cache = new Map();
  const hits = [];
  for (const [kind, list] of [["elements", ir.elements], ["nodes", ir.nodes]]) {
    for (const x of list) {
      const p = ir.provenance[x.prov];
      if (!p) continue;
      for (const span of [p.span, ...(p.frames || []).map((f) => f.span)]) {
        const r = rangeOf(doc, span, path, cache);
        if (r) hits.push({ kind, name: x.name, r });
      }
    }
  }
  return hits;
}

// {elements: [names], nodes: [names]} made by the innermost statement at `pos` of `path`.
export function entitiesAt(ir, doc, path, pos) {
  const out = { elements: [], nodes: [] };
  if (!ir) return out;
  const hits = hitsAt(ir, doc, path, pos);
  if (!hits.length) return out;
  const inner = hits.reduce((a, h) => (h.r.to - h.r.from < a.r.to - a.r.from ? h : a));
  for (const h of hits) {
    if (h.r.key === inner.r.key && !out[h.kind].includes(h.name)) out[h.kind].push(h.name);
  }
  return out;
}

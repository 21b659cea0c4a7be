// The sinew language's highlighting: the same token classes as the VS Code grammar
// (editors/vscode/syntaxes/sinew.tmLanguage.json), as a CodeMirror stream language.
import { StreamLanguage } from "@codemirror/language";

const keywords = new Set(["for", "in", "if", "else", "case", "let", "param", "variant",
  "submodel", "import", "report", "mode", "force", "length", "activation", "load", "posture",
  "forces", "true", "false", "pi"]);
const kinds = /^(JOINT|NODE|BONE|MUSCLE|TENDON|PULLEY|LIGAMENT|SPHERE|CYLINDER|MIRROR|GROUNDED|SLIDER)$/i;
const units = /^(N\/mm\^2|N\/mm2|N\/mm|kN|N|mm|cm|m|GPa|MPa|kPa|Pa|deg|rad)\b/;

export const sinewLanguage = StreamLanguage.define({
  name: "sinew",
  token(stream) {
    if (stream.eatSpace()) return null;
    if (stream.peek() === "%") { stream.skipToEnd(); return "comment"; }
    if (stream.match(/^"(?:[^"\\]|\\.)*"?/)) return "string";
    if (stream.match(/^(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?/)) {
      stream.eatSpace();
      stream.match(units);
      return "number";
    }
    if (stream.match(/^[A-Za-z_][A-Za-z0-9_]*/)) {
      const word = stream.current();
      if (keywords.has(word)) return "keyword";
      if (kinds.test(word)) return "typeName";
      return "variableName";
    }
    stream.next();
    return null;
  },
  languageData: { commentTokens: { line: "%" } },
});

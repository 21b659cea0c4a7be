// Bundles the studio's page into OUT (default: dist/): studio.js (esbuild, every npm
// dependency inlined, so the binary serves it offline), index.html and studio.css copied.
// usage: node build.mjs OUT
import { build } from "esbuild";
import { copyFileSync, mkdirSync } from "node:fs";
import { dirname, join } from "node:path";
import { fileURLToPath } from "node:url";

const here = dirname(fileURLToPath(import.meta.url));
const out = process.argv[2] || join(here, "dist");
mkdirSync(out, { recursive: true });
await build({
  entryPoints: [join(here, "src", "main.js")],
  bundle: true,
  format: "esm",
  minify: true,
  sourcemap: false,
  target: "es2020",
  outfile: join(out, "studio.js"),
  logLevel: "warning",
});
for (const file of ["index.html", "studio.css"]) copyFileSync(join(here, "src", file), join(out, file));

// Bundle the dashboard (three.js included) into static files the gateway serves:
//   node build.mjs [OUTDIR]     (default ../services/api/dashboard)
// The same sources give the same bytes, so the committed build can be checked for staleness.
import { copyFileSync, mkdirSync } from "node:fs";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";
import * as esbuild from "esbuild";

const here = dirname(fileURLToPath(import.meta.url));
const outdir = resolve(process.argv[2] ?? join(here, "..", "services", "api", "dashboard"));
mkdirSync(outdir, { recursive: true });
await esbuild.build({
  entryPoints: [join(here, "src", "main.js")],
  outfile: join(outdir, "app.js"),
  bundle: true,
  minify: true,
  format: "esm",
  target: "es2020",
  legalComments: "eof",
  logLevel: "warning",
});
for (const name of ["index.html", "style.css"]) {
  copyFileSync(join(here, "src", name), join(outdir, name));
}

#!/usr/bin/env node
// Validate glTF/GLB files with the Khronos glTF-Validator and print one JSON report per file
// (a JSON array, in argument order; at most 200 issues each). Exit code: 0 when no file has errors, 1 otherwise,
// 2 on bad usage or an unreadable file.
"use strict";
const fs = require("fs");
const path = require("path");
const validator = require("gltf-validator");

async function main(files) {
  if (files.length === 0) {
    console.error("usage: node validate.js FILE.glb [FILE.glb ...]");
    return 2;
  }
  const reports = [];
  for (const file of files) {
    const bytes = new Uint8Array(fs.readFileSync(file));
    const report = await validator.validateBytes(bytes, {
      uri: path.basename(file),
      maxIssues: 200,
      externalResourceFunction: (uri) =>
        Promise.resolve(new Uint8Array(
          fs.readFileSync(path.resolve(path.dirname(file), decodeURIComponent(uri))))),
    });
    reports.push(report);
  }
  console.log(JSON.stringify(reports));
  return reports.some((r) => r.issues.numErrors > 0) ? 1 : 0;
}

// exitCode (not exit()) so that a long report on a pipe is flushed before node ends
main(process.argv.slice(2)).then(
  (code) => { process.exitCode = code; },
  (err) => { console.error(String(err)); process.exitCode = 2; });

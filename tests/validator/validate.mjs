#!/usr/bin/env node
// Validates GLB files with the Khronos glTF-Validator (npm gltf-validator, no CLI of its own).
//
//   node tests/validator/validate.mjs FILE.glb...
//
// Prints one JSON line per file:
//   {"file":..., "errors":N, "warnings":N, "infos":N, "hints":N, "messages":["CODE at POINTER: message", ...],
//    "warningMessages": [...]}
// ("messages" lists the first few errors, "warningMessages" the first few warnings). Exit code: 0 if every file has 0 errors,
// 1 if any has errors, 2 on usage or I/O error (unreadable file, validator missing,
// input not recognised as glTF/GLB).
// Install the validator with scripts/setup.sh (npm ci in tests/validator).
import { readFile } from 'node:fs/promises';
import { createRequire } from 'node:module';
import path from 'node:path';

const MAX_MESSAGES = 5;

const files = process.argv.slice(2);
if (files.length === 0 || files.includes('-h') || files.includes('--help')) {
  process.stderr.write('usage: node tests/validator/validate.mjs FILE.glb...\n');
  process.exit(2);
}

let validator;
try {
  validator = createRequire(import.meta.url)('gltf-validator');
} catch (e) {
  process.stderr.write(`cannot load gltf-validator (run scripts/setup.sh): ${e.message}\n`);
  process.exit(2);
}

function describe(m) {
  return `${m.code}${m.pointer ? ' at ' + m.pointer : ''}${m.offset !== undefined ? ' (offset ' + m.offset + ')' : ''}: ${m.message}`;
}

let worst = 0;
for (const file of files) {
  let buf;
  try {
    buf = await readFile(file);
  } catch (e) {
    process.stdout.write(JSON.stringify({ file, error: `cannot read: ${e.message}` }) + '\n');
    worst = 2;
    continue;
  }
  let report;
  try {
    report = await validator.validateBytes(new Uint8Array(buf), {
      uri: path.basename(file),
      format: 'glb',
      maxIssues: 0,
      writeTimestamp: false,
    });
  } catch (e) {
    process.stdout.write(JSON.stringify({ file, error: `validator rejected input: ${String(e)}` }) + '\n');
    worst = 2;
    continue;
  }
  const issues = report.issues || {};
  const errors = (issues.messages || []).filter((m) => m.severity === 0);
  const warnings = (issues.messages || []).filter((m) => m.severity === 1);
  const line = {
    file,
    errors: issues.numErrors ?? errors.length,
    warnings: issues.numWarnings ?? 0,
    infos: issues.numInfos ?? 0,
    hints: issues.numHints ?? 0,
    messages: errors.slice(0, MAX_MESSAGES).map(describe),
    warningMessages: warnings.slice(0, MAX_MESSAGES).map(describe),
  };
  process.stdout.write(JSON.stringify(line) + '\n');
  if (line.errors > 0 && worst === 0) worst = 1;
}
process.exit(worst);

#!/usr/bin/env node
// Runs the Khronos glTF Validator on one .gltf/.glb file and prints one JSON line:
//   {"file": ..., "errors": N, "warnings": N, "triangles": N, "codes": [...error codes...]}
// Used by Easel's tests (tests/unit/test_gltf_*.cpp). Install with: npm install --prefix tests/tools
'use strict';
const fs = require('fs');
const path = require('path');
const validator = require('gltf-validator');

const file = process.argv[2];
if (!file) {
    console.error('usage: node validate.js FILE.gltf|FILE.glb');
    process.exit(2);
}
let bytes;
try {
    bytes = new Uint8Array(fs.readFileSync(file));
} catch (e) {
    console.log(JSON.stringify({file, fatal: String(e)}));
    process.exit(1);
}
validator
    .validateBytes(bytes, {
        uri: path.basename(file),
        maxIssues: 0,
        writeTimestamp: false,
        externalResourceFunction: (uri) =>
            new Promise((resolve, reject) => {
                fs.readFile(path.resolve(path.dirname(file), decodeURIComponent(uri)), (err, data) =>
                    err ? reject(err.toString()) : resolve(new Uint8Array(data)));
            }),
    })
    .then((report) => {
        const codes = report.issues.messages.filter((m) => m.severity === 0).map((m) => m.code + ' ' + m.pointer);
        console.log(JSON.stringify({
            file,
            errors: report.issues.numErrors,
            warnings: report.issues.numWarnings,
            triangles: report.info && report.info.totalTriangleCount !== undefined ? report.info.totalTriangleCount : -1,
            codes,
        }));
    })
    .catch((e) => {
        console.log(JSON.stringify({file, fatal: String(e)}));
        process.exit(1);
    });

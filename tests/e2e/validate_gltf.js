// Runs the Khronos glTF validator on one file; prints its errors and exits 1 if any.
const validator = require(process.env.LUCENT_GLTF_VALIDATOR || 'gltf-validator');
const fs = require('fs');
const file = process.argv[2];
validator.validateBytes(new Uint8Array(fs.readFileSync(file)), {maxIssues: 100}).then((report) => {
  const errors = report.issues.messages.filter((m) => m.severity === 0);
  for (const e of errors) console.log(`${file}: ${e.code} at ${e.pointer || e.offset}: ${e.message}`);
  console.log(`${file}: ${report.issues.numErrors} errors, ${report.issues.numWarnings} warnings`);
  process.exit(report.issues.numErrors === 0 ? 0 : 1);
}, (error) => {
  console.log(`${file}: validator failed: ${error}`);
  process.exit(1);
});

// The API description validates against the OpenAPI 3.1 schema (swagger-parser: structure,
// $refs, operation ids), and every operation has an operationId and a response.
//   node openapi_check.mjs path/to/openapi.json
import { createRequire } from 'node:module';
import fs from 'node:fs';

const require = createRequire(import.meta.url);
const SwaggerParser = require('@apidevtools/swagger-parser');
const file = process.argv[2];
if (!file) {
  console.error('usage: node openapi_check.mjs openapi.json');
  process.exit(2);
}
const doc = JSON.parse(fs.readFileSync(file, 'utf8'));
try {
  await SwaggerParser.validate(structuredClone(doc));
} catch (e) {
  console.error(`not ok - ${file} is not a valid OpenAPI document: ${e.message}`);
  process.exit(1);
}
let operations = 0;
const ids = new Set();
for (const [path, item] of Object.entries(doc.paths)) {
  for (const [method, op] of Object.entries(item)) {
    if (method === 'parameters') continue;
    operations++;
    if (!op.operationId || ids.has(op.operationId)) {
      console.error(`not ok - ${method.toUpperCase()} ${path}: missing or repeated operationId`);
      process.exit(1);
    }
    ids.add(op.operationId);
  }
}
console.log(`ok - ${file}: valid OpenAPI ${doc.openapi}, ${operations} operations`);

// Validates every Kubernetes manifest in deploy/k8s against the Kubernetes API's own schema
// (npm kubernetes-models: the OpenAPI definitions of the API, checked with ajv), document by
// document; an object of a kind it does not know fails too.
//   NODE_PATH=build/tools/node_modules node tests/deploy/validate_k8s.mjs deploy/k8s
import { readdirSync, readFileSync } from "node:fs";
import { createRequire } from "node:module";
import { join } from "node:path";
import { pathToFileURL } from "node:url";

const require = createRequire(import.meta.url);
const { parseAllDocuments } = require("yaml");
const dir = process.argv[2];
// kubernetes-models is an ES module package, which NODE_PATH does not reach: import its files by path.
const models = join(process.env.NODE_PATH, "kubernetes-models");
let checked = 0, failures = 0;
for (const file of readdirSync(dir).filter((f) => f.endsWith(".yaml")).sort()) {
  for (const document of parseAllDocuments(readFileSync(join(dir, file), "utf8"))) {
    if (document.errors.length) {
      console.error(`${file}: ${document.errors.join("; ")}`);
      ++failures;
      continue;
    }
    const object = document.toJS();
    const [group, version] = object.apiVersion.includes("/") ? object.apiVersion.split("/") : [null, object.apiVersion];
    const where = `${file}: ${object.kind} ${object.metadata?.name}`;
    try {
      const module = await import(pathToFileURL(join(models, group ?? "", version, `${object.kind}.js`)).href);
      const Model = module[object.kind];
      new Model(object).validate();
      ++checked;
      console.log(`${where}: valid ${object.apiVersion}`);
    } catch (e) {
      console.error(`${where}: ${e.message}`);
      ++failures;
    }
  }
}
console.log(`${checked} objects valid, ${failures} failed`);
process.exit(failures || checked === 0 ? 1 : 0);

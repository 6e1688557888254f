// The HTTP API's description (GET /v1/openapi.json, schemas/openapi.json) against a real
// `lucent serve` on loopback:
// - Redocly's linter finds it a valid OpenAPI 3.1 document, reading it and the scene schema it
//   refers to from the server, as a client generator would;
// - every status each operation documents is one the server gives it here, and it gives no
//   other (the requests below provoke each one); a GET answers with a documented media type;
// - /v1/bake's query parameters are `lucent bake`'s setting flags, from the one table of them.
// The server refuses to register a route the description lacks (http_server.cpp), so every
// route it answers is described.
//   NODE_PATH=build/tools/node_modules node tests/e2e/openapi_test.mjs LUCENT_BINARY REDOCLY ASSETS_DIR
import { spawn, spawnSync } from "node:child_process";
import { mkdtempSync, readFileSync } from "node:fs";
import http from "node:http";
import { tmpdir } from "node:os";
import { join } from "node:path";
import assert from "node:assert/strict";

const [binary, redocly, assets] = process.argv.slice(2);
const scratch = mkdtempSync(join(tmpdir(), "lucent-openapi-"));
const bunny = readFileSync(join(assets, "StanfordBunny-5k/bunny.glb"));
const bigBunny = readFileSync(join(assets, "StanfordBunny-144k/bunny-144k.glb"));  // tens of ms to load
const box = readFileSync(join(assets, "Box/Box.glb"));  // no TEXCOORD_0: a texture bake of it cannot be

// `lucent serve` on an ephemeral port with `flags`.
function startServer(flags) {
  return new Promise((resolve, reject) => {
    const server = spawn(binary, ["serve", "--port", "0", "--cache-dir", join(scratch, "cache"), ...flags], { stdio: ["ignore", "pipe", "pipe"] });
    let log = "";
    server.stderr.on("data", (d) => { log += d; });
    server.stdout.on("data", (d) => {
      const m = /listening on .*:(\d+)/.exec(String(d));
      if (m) resolve({ server, port: Number(m[1]) });
    });
    server.on("exit", (code) => reject(new Error(`lucent serve exited with ${code}: ${log}`)));
  });
}

// One request, its headers as given (a Host, an Origin, chunked), answered as {status, type, body}.
function request(port, method, path, { headers = {}, body, chunked = false } = {}) {
  return new Promise((resolve, reject) => {
    const all = { Host: `127.0.0.1:${port}`, ...headers };
    if (body !== undefined && !chunked) all["Content-Length"] = Buffer.byteLength(body);
    if (chunked) all["Transfer-Encoding"] = "chunked";
    const req = http.request({ host: "127.0.0.1", port, method, path, headers: all, setHost: false }, (res) => {
      const parts = [];
      res.on("data", (d) => parts.push(d));
      res.on("end", () => resolve({ status: res.statusCode, type: res.headers["content-type"], body: Buffer.concat(parts) }));
    });
    req.on("error", reject);
    if (body !== undefined) req.write(body);
    req.end();
  });
}

const json = (text) => ({ headers: { "Content-Type": "application/json" }, body: text });
const glb = { headers: { "Content-Type": "model/gltf-binary" }, body: bunny };
const scene = (s) => json(JSON.stringify(s));
const unknownModel = scene({ model: { id: "0".repeat(64) } });

const statuses = new Map();  // "post /v1/render" -> the statuses it gave
async function provoke(port, method, path, documentedPath, options) {
  const r = await request(port, method.toUpperCase(), path, options);
  const key = `${method} ${documentedPath}`;
  if (!statuses.has(key)) statuses.set(key, new Set());
  statuses.get(key).add(String(r.status));
  return r;
}

const servers = [];
try {
  const main = await startServer([]);
  servers.push(main);
  const description = JSON.parse((await request(main.port, "GET", "/v1/openapi.json")).body);
  assert.equal(description.openapi, "3.1.0");

  const lint = spawnSync(redocly, ["lint", `http://127.0.0.1:${main.port}/v1/openapi.json`, "--format=summary"],
                         { encoding: "utf8", env: { ...process.env, REDOCLY_TELEMETRY: "off", REDOCLY_SUPPRESS_UPDATE_NOTICE: "true" } });
  assert.equal(lint.status, 0, `redocly lint: ${lint.stdout}\n${lint.stderr}`);
  console.log("redocly lint: valid");

  // Every GET: 200 with a documented media type, and 421 for a Host not served. The job is one
  // that a store of the bunny named.
  assert.equal((await request(main.port, "POST", "/v1/models", { ...glb, headers: { ...glb.headers, "X-Lucent-Job": "openapi" } })).status, 200);
  for (const [path, item] of Object.entries(description.paths)) {
    if (!item.get) continue;
    const concrete = path.replace("{name}", "bunny.glb").replace("{id}", "openapi");
    const ok = await provoke(main.port, "get", concrete, path);
    assert.equal(ok.status, 200, `GET ${concrete}`);
    assert.ok(Object.keys(item.get.responses["200"].content).includes(ok.type), `GET ${concrete} answered ${ok.type}`);
    await provoke(main.port, "get", concrete, path, { headers: { Host: "rebinding.example" } });
  }
  await provoke(main.port, "get", "/samples/nothing.glb", "/samples/{name}");
  await provoke(main.port, "get", "/v1/jobs/nothing", "/v1/jobs/{id}");
  assert.equal(JSON.parse((await request(main.port, "GET", "/v1/jobs/openapi")).body).status, 200, "the job ended in 200");

  const posts = {
    "/v1/render": { ok: ["/v1/render?width=32&height=32", glb], invalid: json("{}"), unknown: unknownModel,
                    unrenderable: scene({ model: { uri: "data:model/gltf-binary;base64," + box.toString("base64") }, output: { width: 16, height: 16 },
                                          materials: [{ match: "*", translucency: { thickness: { bake: { mode: "texture", samples: 2 } } } }] }) },
    "/v1/bake": { ok: ["/v1/bake?samples=2&resolution=16", glb], invalid: json("{}"), unknown: unknownModel,
                  unrenderablePath: "/v1/bake?samples=2&mode=vertex&format=png" },
    "/v1/models": { ok: ["/v1/models", glb], invalid: { headers: { "Content-Type": "model/gltf-binary" }, body: "not a GLB" } },
  };
  for (const [path, p] of Object.entries(posts)) {
    await provoke(main.port, "post", p.ok[0], path, p.ok[1]);
    await provoke(main.port, "post", path, path, p.invalid);
    await provoke(main.port, "post", path, path, { ...glb, headers: { ...glb.headers, "X-Lucent-Job": "not a name" } });
    await provoke(main.port, "post", path, path, { ...glb, headers: { ...glb.headers, Origin: "http://elsewhere.example" } });
    await provoke(main.port, "post", path, path, { ...glb, chunked: true });
    await provoke(main.port, "post", path, path, { headers: { "Content-Type": "text/plain" }, body: "hello" });
    await provoke(main.port, "post", path, path, { ...glb, headers: { ...glb.headers, Host: "rebinding.example" } });
    if (p.unknown) await provoke(main.port, "post", path, path, p.unknown);
    if (p.unrenderable) await provoke(main.port, "post", path, path, p.unrenderable);
    if (p.unrenderablePath) await provoke(main.port, "post", p.unrenderablePath, path, glb);
  }

  // 413 from the headers: a body past --max-body-bytes.
  const small = await startServer(["--max-body-bytes", "300000"]);
  servers.push(small);
  for (const path of Object.keys(posts))
    await provoke(small.port, "post", path, path, { headers: { "Content-Type": "model/gltf-binary" }, body: Buffer.alloc(400000) });

  // 504: a job past a deadline of 1 ms, each loading the 144k-triangle bunny (the model cache
  // off: no load is a lookup). A job that finishes before the server's thread looks at its clock
  // is answered (200, documented too), so each route is asked until it times out, five times at most.
  const hurried = await startServer(["--deadline-ms", "1", "--model-cache-bytes", "0"]);
  servers.push(hurried);
  const bigGlb = { headers: { "Content-Type": "model/gltf-binary" }, body: bigBunny };
  for (const [path, p] of Object.entries(posts))
    for (let attempt = 0; attempt < 5 && (await provoke(hurried.port, "post", p.ok[0], path, bigGlb)).status !== 504; ++attempt);

  // 503: one worker, no queue, and a long bake on it (ended by its deadline): every job is
  // turned away, and /readyz says so.
  const single = await startServer(["--workers", "1", "--queue", "0", "--deadline-ms", "3000"]);
  servers.push(single);
  const long = request(single.port, "POST", "/v1/bake?samples=1024&resolution=1024", glb);
  await new Promise((r) => setTimeout(r, 500));
  await provoke(single.port, "get", "/readyz", "/readyz");
  for (const [path, p] of Object.entries(posts)) await provoke(single.port, "post", p.ok[0], path, p.ok[1]);
  assert.equal((await long).status, 504, "the long bake ends at its deadline");

  for (const [path, item] of Object.entries(description.paths))
    for (const [method, operation] of Object.entries(item)) {
      const documented = Object.keys(operation.responses).filter((s) => s !== "default").sort();
      const given = [...(statuses.get(`${method} ${path}`) ?? [])].sort();
      assert.deepEqual(given, documented, `${method.toUpperCase()} ${path}: the server gave ${given}, the description documents ${documented}`);
      console.log(`${method.toUpperCase()} ${path}: ${given.join(" ")}`);
    }

  // /v1/bake's query: material, format and each setting flag of `lucent bake`.
  const help = spawnSync(binary, ["bake", "--help"], { encoding: "utf8" }).stdout;
  const flags = [...help.matchAll(/^ {2}--([a-z-]+) /gm)].map((m) => m[1]).filter((f) => !["help", "output", "material", "bit-depth", "cache-dir"].includes(f));
  const query = description.paths["/v1/bake"].post.parameters.filter((p) => p.in === "query").map((p) => p.name)
    .filter((n) => !["material", "format"].includes(n));
  assert.deepEqual(query.sort(), flags.sort(), "the bake query's parameters are lucent bake's setting flags");
  console.log("openapi_test: the description validates and matches the server");
} finally {
  for (const s of servers) s.server.kill("SIGTERM");
}

// What the browser tests of the preview page share: a real `lucent serve` on loopback, Debian's
// Chromium through playwright-core, and comparisons of what the page shows by its pixels.
import { spawn } from "node:child_process";
import { readFileSync } from "node:fs";
import { createRequire } from "node:module";
import { basename } from "node:path";

const require = createRequire(import.meta.url);
const { chromium } = require("playwright-core");

// `lucent serve` on an ephemeral port with `flags`; resolves once it listens.
export function startServer(binary, flags) {
  return new Promise((resolve, reject) => {
    const server = spawn(binary, ["serve", "--port", "0", ...flags], { stdio: ["ignore", "pipe", "pipe"] });
    let log = "";
    server.stderr.on("data", (d) => { log += d; });
    server.stdout.on("data", (d) => {
      const m = /listening on .*:(\d+)/.exec(String(d));
      if (m) resolve({ server, url: `http://127.0.0.1:${m[1]}`, log: () => log });
    });
    server.on("exit", (code) => reject(new Error(`lucent serve exited with ${code}: ${log}`)));
  });
}

export const launchBrowser = () => chromium.launch({ executablePath: "/usr/bin/chromium", args: ["--no-sandbox"] });

// An image's pixels scaled to 64 x 64 RGBA in the page: the image on screen (state.image), or
// the PNG bytes given (base64), for comparisons.
export const pixels = (page, pngBase64) => page.evaluate(async (png) => {
  const canvas = document.createElement("canvas");
  canvas.width = canvas.height = 64;
  const context = canvas.getContext("2d");
  const blob = png ? new Blob([Uint8Array.from(atob(png), (c) => c.charCodeAt(0))], { type: "image/png" }) : state.image.blob;
  context.drawImage(await createImageBitmap(blob), 0, 0, 64, 64);
  return Array.from(context.getImageData(0, 0, 64, 64).data);
}, pngBase64);
// The bytes of the image on screen (state.image), as the service sent them.
export const imageOnScreen = (page) =>
  page.evaluate(async () => Array.from(new Uint8Array(await state.image.blob.arrayBuffer()))).then((bytes) => Buffer.from(bytes));

// The bytes POST /v1/render at `url` answers for `scene`, with the model file at `modelPath`
// uploaded beside it under its file name.
export async function renderedBy(url, scene, modelPath) {
  const form = new FormData();
  form.append("scene", JSON.stringify(scene));
  form.append(basename(modelPath), new Blob([readFileSync(modelPath)]), basename(modelPath));
  return Buffer.from(await (await fetch(url + "/v1/render", { method: "POST", body: form })).arrayBuffer());
}

export const meanDifference = (a, b) => a.reduce((sum, v, i) => sum + Math.abs(v - b[i]), 0) / a.length;
const meanOf = (a, channel) => a.filter((_, i) => i % 4 === channel).reduce((s, v) => s + v, 0) / (a.length / 4);
export const meanRed = (a) => meanOf(a, 0);
export const meanGreen = (a) => meanOf(a, 1);
export const meanBlue = (a) => meanOf(a, 2);

// Waits until the page has nothing in flight or pending and shows a full-size image.
export async function settled(page) {
  await page.waitForFunction(() => !state.inFlight && !state.pending && state.image && state.image.size === 512, null,
                             { timeout: 60000, polling: 50 });
  await page.waitForTimeout(250);  // past the page's settle delay: no full-size request still to come
  await page.waitForFunction(() => !state.inFlight && !state.pending, null, { timeout: 60000, polling: 50 });
}

export async function pressKeys(page, selector, key, times) {
  await page.focus(selector);
  for (let i = 0; i < times; ++i) await page.keyboard.press(key);
}

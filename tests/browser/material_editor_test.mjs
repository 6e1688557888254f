// The preview page as a material editor, in Debian's Chromium through playwright-core against a
// real `lucent serve`: each feature held to what the image or the page shows. Screenshots go
// to LUCENT_TEST_OUTPUT (editor-*.png).
//   LUCENT_BINARY=build/server/lucent LUCENT_ASSETS_DIR=tests/assets LUCENT_TEST_OUTPUT=out \
//   NODE_PATH=build/tools/node_modules node tests/browser/material_editor_test.mjs
import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import assert from "node:assert/strict";
import { imageOnScreen, launchBrowser, meanBlue, meanDifference, meanGreen, meanRed, pixels, pressKeys, renderedBy, settled,
         startServer } from "./page_harness.mjs";

const binary = process.env.LUCENT_BINARY, assets = process.env.LUCENT_ASSETS_DIR;
const output = process.env.LUCENT_TEST_OUTPUT || mkdtempSync(join(tmpdir(), "lucent-editor-"));
mkdirSync(output, { recursive: true });
const scratch = mkdtempSync(join(tmpdir(), "lucent-editor-scratch-"));
const bunny = join(assets, "StanfordBunny-5k/bunny.glb"), bigBunny = join(assets, "StanfordBunny-144k/bunny-144k.glb");
const truck = join(assets, "CesiumMilkTruck/CesiumMilkTruck.glb");
const suzanne = ["Suzanne.gltf", "Suzanne.bin", "Suzanne_BaseColor.png", "Suzanne_MetallicRoughness.png"].map((f) => join(assets, "Suzanne", f));

// A control set as a user sets it: its value, then the input event the page listens to.
const setControl = (page, id, value) => page.evaluate(([id, value]) => {
  const el = $(id);
  if (el.type === "checkbox") el.checked = value;
  else el.value = value;
  el.dispatchEvent(new Event("input"));
}, [id, value]);
const scene = (page) => page.evaluate(() => state.scene);
const luminance = (p) => (meanRed(p) + meanGreen(p) + meanBlue(p)) / 3;
const shot = (page, name) => page.screenshot({ path: join(output, `editor-${name}.png`) });

// A 16 x 16 PNG of one CSS colour, drawn by the page's canvas.
const solidPng = (page, colour) => page.evaluate(async (colour) => {
  const canvas = document.createElement("canvas");
  canvas.width = canvas.height = 16;
  const context = canvas.getContext("2d");
  context.fillStyle = colour;
  context.fillRect(0, 0, 16, 16);
  const blob = await new Promise((resolve) => canvas.toBlob(resolve, "image/png"));
  return Array.from(new Uint8Array(await blob.arrayBuffer()));
}, colour).then((bytes) => Buffer.from(bytes));

// A 64 x 32 Radiance .hdr of one linear colour, its scanlines flat RGBE (no run-length coding).
function solidHdr(colour, width = 64, height = 32) {
  const exponent = Math.floor(Math.log2(Math.max(...colour))) + 1;  // the largest channel's mantissa in [128, 256)
  const scale = 256 / 2 ** exponent;
  const pixel = [...colour.map((c) => Math.min(255, Math.floor(c * scale))), exponent + 128];
  const header = Buffer.from(`#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y ${height} +X ${width}\n`);
  return Buffer.concat([header, Buffer.from(new Array(width * height).fill(pixel).flat())]);
}

// Whether nothing scrolls sideways: the page, and the controls' column.
const fitsAcross = (page) => page.evaluate(() => document.documentElement.scrollWidth <= innerWidth &&
                                                 $("controls").scrollWidth <= $("controls").clientWidth + 1);

const { server, url, log } = await startServer(binary, ["--cache-dir", join(scratch, "cache")]);
const browser = await launchBrowser();
try {
  const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, acceptDownloads: true });
  const page = await context.newPage();
  const pageErrors = [];
  page.on("pageerror", (e) => pageErrors.push(String(e)));
  await page.goto(url + "/");

  // --- Progress: the 144k bunny's first image bakes its thickness; the page shows each stage
  // the service reports (its upload, a quarter of a second, is answered before the first poll).
  await page.setInputFiles("#files", bigBunny);
  await page.waitForFunction(() => lucent.stages.some((s) => s.stage === "baking"), null, { timeout: 120000, polling: 20 });
  assert.equal(await page.isVisible("#progress"), true);
  await shot(page, "1-baking");
  await settled(page);
  const stages = await page.evaluate(() => lucent.stages);
  assert.match(stages.find((s) => s.stage === "baking").said, /^Baking the thickness of an unnamed material: \d+%$/);
  const first = await page.evaluate(() => lucent.shown[0]);
  console.log(`the 144k bunny's first image: ${first.ms.toFixed(0)} ms from the upload's answer (${first.timing}), ` +
              `${stages.length} stages shown: ${[...new Set(stages.map((s) => s.stage))].join(", ")}`);
  const order = ["queued", "loading", "baking", "drawing", "encoding", "done"];
  for (let i = 1; i < stages.length; ++i)
    assert.ok(order.indexOf(stages[i - 1].stage) <= order.indexOf(stages[i].stage), `stages in order: ${stages.map((s) => s.stage)}`);
  assert.equal(await page.isVisible("#progress"), false, "the bar goes once the image is on screen");
  assert.equal(await fitsAcross(page), true, "at 1280 x 800 nothing scrolls sideways");
  await page.setViewportSize({ width: 1200, height: 900 });
  assert.equal(await fitsAcross(page), true, "nor at 1200 x 900");
  await page.setViewportSize({ width: 1280, height: 800 });
  const view = await page.locator("#view").boundingBox();
  assert.ok(view.x + view.width <= 1280 && view.y + view.height <= 800, `the image is on screen: ${JSON.stringify(view)}`);

  // --- Materials: the truck's four, each with what it has; one edited, then several, then all.
  await page.setInputFiles("#files", truck);
  await page.waitForFunction(() => state.model && state.model.name === "CesiumMilkTruck.glb", null, { timeout: 60000 });
  await settled(page);
  const rows = await page.locator("#materialList label").allTextContents();
  assert.equal(rows.length, 4);
  assert.match(rows.join("|"), /wheels #0.*base colour.*truck #1.*glass #2.*window_trim #3/);
  const original = await pixels(page);
  await page.click("#selectNone");
  await page.check("#materialList input[data-material='1']");
  assert.equal(await page.textContent("#selectionInfo"), "1 of 4 selected");
  await setControl(page, "override", true);
  await setControl(page, "baseColor", "#ff0000");
  await settled(page);
  let s = await scene(page);
  assert.equal(s.materials.length, 4, "one material edited: an override for each, by index");
  assert.deepEqual(s.materials[1].baseColorFactor, [1, 0, 0, 1]);
  assert.equal(s.materials[0].baseColorFactor, undefined, "the wheels keep their own colour");
  const redTruck = await pixels(page);
  // The factor multiplies the body's texture: red keeps its red and takes its green.
  assert.ok(meanGreen(redTruck) < meanGreen(original) - 3 && meanDifference(redTruck, original) > 1, "the truck's body turns red");
  await page.locator("#materialList").scrollIntoViewIfNeeded();
  await shot(page, "2-one-material");
  // Several: the controls show the first one's look (the wheels', no override).
  await page.check("#materialList input[data-material='0']");
  assert.equal(await page.isChecked("#override"), false, "the controls show the wheels' look");
  // All, one colour: every material alike, so one override for "*".
  await page.click("#selectAll");
  await setControl(page, "override", true);
  await setControl(page, "baseColor", "#2040ff");
  await settled(page);
  s = await scene(page);
  assert.deepEqual(s.materials.map((m) => m.match), ["*"], "all alike: one override for every material");
  const blueTruck = await pixels(page);
  assert.ok(meanBlue(blueTruck) > meanBlue(redTruck) + 3, "and all of it turns blue");

  // --- Undo and redo: a step back is the image before; a step forward again the blue one.
  await page.click("#undo");
  await settled(page);
  assert.equal((await scene(page)).materials.length, 4);
  assert.ok(meanDifference(await pixels(page), blueTruck) > 1, "undo changes the image back");
  await page.keyboard.press("Control+Shift+Z");
  await settled(page);
  assert.ok(meanDifference(await pixels(page), blueTruck) < 0.5, "redo gives the blue truck again");

  // --- Texture slots: Suzanne's dark base colour texture removed, replaced, restored.
  await page.setInputFiles("#files", suzanne);
  await page.waitForFunction(() => state.model && state.model.name === "Suzanne.gltf", null, { timeout: 60000 });
  await settled(page);
  const textured = await pixels(page);
  assert.equal(await page.textContent("[data-slot=baseColorTexture] .state"), "the model's");
  assert.equal(await page.textContent("[data-slot=normalTexture] .state"), "none");
  await page.click("[data-slot=baseColorTexture] [data-action=remove]");
  await settled(page);
  assert.equal((await scene(page)).materials[0].baseColorTexture, null);
  const plain = await pixels(page);
  assert.ok(luminance(plain) > luminance(textured) + 20, `without its texture Suzanne is its (white) factor: ${luminance(textured)} -> ${luminance(plain)}`);
  await page.locator("#textureSlots").scrollIntoViewIfNeeded();
  await shot(page, "3-texture-removed");
  const [chooser] = await Promise.all([page.waitForEvent("filechooser"), page.click("[data-slot=baseColorTexture] [data-action=replace]")]);
  await chooser.setFiles({ name: "red.png", mimeType: "image/png", buffer: await solidPng(page, "#ff2000") });
  await settled(page);
  assert.deepEqual((await scene(page)).materials[0].baseColorTexture, { uri: "red.png" });
  const red = await pixels(page);
  assert.ok(meanRed(red) > meanGreen(red) + 30, `a red texture in its place: red ${meanRed(red)}, green ${meanGreen(red)}`);
  assert.equal(await page.textContent("[data-slot=baseColorTexture] .state"), "replaced: red.png");
  await shot(page, "4-texture-replaced");
  await page.click("[data-slot=baseColorTexture] [data-action=restore]");
  await settled(page);
  assert.ok(meanDifference(await pixels(page), textured) < 0.5, "restored: the model's texture again");

  // --- The environment: none, the studio brighter and turned, a file of one colour.
  await page.selectOption("#sample", "bunny.glb");
  await page.waitForFunction(() => state.model && state.model.name === "bunny.glb", null, { timeout: 60000 });
  await settled(page);
  const studio = await pixels(page);
  await page.selectOption("#envSource", "none");
  await settled(page);
  assert.equal((await scene(page)).environment, null);
  assert.ok(luminance(await pixels(page)) < luminance(studio) - 2, "no environment: only the lights");
  await page.selectOption("#envSource", "studio");
  await setControl(page, "envIntensity", 2);
  await settled(page);
  assert.deepEqual((await scene(page)).environment, { intensity: 2 });
  assert.ok(luminance(await pixels(page)) > luminance(studio) + 2, "twice the studio: brighter");
  await setControl(page, "envRotation", 90);
  await settled(page);
  assert.deepEqual((await scene(page)).environment, { intensity: 2, rotation: 90 });
  await page.selectOption("#envSource", "file");
  await page.setInputFiles("#envFile", { name: "red.hdr", mimeType: "application/octet-stream", buffer: solidHdr([1, 0.1, 0.05]) });
  await page.waitForFunction(() => state.scene && state.scene.environment && state.scene.environment.uri === "red.hdr", null, { timeout: 60000 });
  await settled(page);
  const redSky = await pixels(page);
  assert.ok(meanRed(redSky) - meanBlue(redSky) > meanRed(studio) - meanBlue(studio) + 5, "a red sky reddens the bunny");
  await page.locator("#envSource").scrollIntoViewIfNeeded();
  await shot(page, "5-environment-file");
  await page.selectOption("#envSource", "studio");
  await setControl(page, "envIntensity", 1);
  await setControl(page, "envRotation", 0);
  await settled(page);
  assert.equal((await scene(page)).environment, undefined, "the studio at 1, unturned, is the default: left out");

  // --- A/B: A held, a brighter look beside it (split, then side by side), then back to A.
  await page.click("#holdA");
  const a = await pixels(page);
  await pressKeys(page, "#scale", "ArrowRight", 60);
  await settled(page);
  const b = await pixels(page);
  assert.ok(meanDifference(a, b) > 1, "the look after A differs");
  const frame = await pixels(page, (await page.locator("#frame").screenshot()).toString("base64"));
  const half = (p, left) => p.filter((_, i) => ((i >> 2) % 64 < 32) === left);
  assert.ok(meanDifference(half(frame, true), half(a, true)) < 3, "split: A left of the middle");
  assert.ok(meanDifference(half(frame, false), half(b, false)) < 3, "split: the new look right of it");
  await shot(page, "6-compare-split");
  await page.selectOption("#compareMode", "side");
  const [left, right] = await Promise.all(["#viewA", "#view"].map((id) => page.locator(id).boundingBox()));
  assert.ok(left.x + left.width <= right.x && Math.abs(left.width - right.width) < 2 && right.x + right.width <= 1280, "side by side, the same size");
  await shot(page, "7-compare-side");
  await page.click("#backToA");
  await settled(page);
  assert.ok(meanDifference(await pixels(page), a) < 0.5, "back to A: A's image");
  await page.selectOption("#compareMode", "off");

  // --- Saved looks: one saved, another made, the saved one used and exported as a scene that
  // renders the image on screen.
  await pressKeys(page, "#power", "ArrowLeft", 20);
  await settled(page);
  const saved = await pixels(page);
  await page.fill("#lookName", "soft");
  await page.click("#saveLook");
  await pressKeys(page, "#power", "ArrowRight", 40);
  await settled(page);
  assert.ok(meanDifference(await pixels(page), saved) > 0.5);
  await page.selectOption("#savedLooks", "soft");
  await page.click("#loadLook");
  await settled(page);
  assert.ok(meanDifference(await pixels(page), saved) < 0.5, "the saved look again");
  const [download] = await Promise.all([page.waitForEvent("download"), page.click("#exportLook")]);
  const exported = JSON.parse(readFileSync(await download.path(), "utf8"));
  assert.equal(exported.model.uri, "bunny.glb");
  const onScreen = await imageOnScreen(page);
  assert.ok((await renderedBy(url, exported, bunny)).equals(onScreen), "the exported scene renders the image on screen, byte for byte");

  // --- The look in the address: a second page opened at it draws the same image.
  const link = page.url();
  assert.match(link, /#look=/);
  const other = await context.newPage();
  await other.goto(link);
  await other.waitForFunction(() => state.model && state.model.name === "bunny.glb", null, { timeout: 60000 });
  await settled(other);
  assert.ok((await imageOnScreen(other)).equals(onScreen), "the link reproduces the image");
  assert.match(await other.textContent("#savedLooks"), /soft \(bunny\.glb\)/, "the saved look is kept in the browser");
  await other.close();
  // A link changed by hand (or by anyone): what the page does not know is left out, never run.
  const hostile = `{"model": "bunny.glb", "sample": "bunny.glb", "look": {"scene": {"zoom": "far", "exposure": 1},
    "materials": {"__proto__": {"polluted": 1}, "constructor": {}, "7": {"power": 9}, "0": {"power": 2, "textures": {"x": 1}}}}}`;
  const crafted = await context.newPage();
  const craftedErrors = [];
  crafted.on("pageerror", (e) => craftedErrors.push(String(e)));
  await crafted.goto(url + "/#look=" + Buffer.from(hostile).toString("base64url"));
  await crafted.waitForFunction(() => state.model && state.model.name === "bunny.glb", null, { timeout: 60000 });
  await settled(crafted);
  assert.deepEqual(await crafted.evaluate(() => [state.look.scene.zoom, state.look.scene.exposure, state.look.materials[0].power, [].polluted,
                                                 state.look.materials.length, Object.keys(state.look.materials[0].textures).length]),
                   [1, 1, 2, undefined, 1, 0]);
  assert.deepEqual(craftedErrors, []);
  await crafted.close();

  // --- A phone's width: the image on top, as wide as the screen allows, nothing sideways.
  await page.setViewportSize({ width: 390, height: 844 });
  await page.evaluate(() => scrollTo(0, 0));
  await page.waitForTimeout(100);
  assert.equal(await fitsAcross(page), true, "at 390 px nothing scrolls sideways");
  const small = await page.locator("#view").boundingBox(), controls = await page.locator("#controls").boundingBox();
  assert.ok(small.width > 300 && small.x + small.width <= 390, `the image fills the width: ${JSON.stringify(small)}`);
  assert.ok(controls.y >= small.y + small.height, "the controls below it");
  await shot(page, "8-phone");
  await page.setViewportSize({ width: 1280, height: 800 });

  // --- A file that is not a model: the service's reason in words, the old image gone.
  const notModel = join(scratch, "notes.glb");
  writeFileSync(notModel, "these are my notes, not a model");
  await page.setInputFiles("#files", notModel);
  await page.waitForSelector("#error", { state: "visible" });
  const message = await page.textContent("#error");
  assert.match(message, /^The service refused the model: notes\.glb: not a glTF/, message);
  assert.doesNotMatch(message, /exception|\[json/, message);
  assert.equal(await page.evaluate(() => state.image === null && !$("view").hasAttribute("src")), true, "the old image is cleared");
  await shot(page, "9-refused");
  assert.deepEqual(pageErrors, []);
  console.log(`material_editor_test: passed; screenshots in ${output}`);
} catch (e) {
  console.error(log());
  throw e;
} finally {
  await browser.close();
  server.kill("SIGTERM");
}

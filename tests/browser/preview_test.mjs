// The material preview page in a real browser: Debian's Chromium, driven by playwright-core,
// against a real `lucent serve` on loopback. Each check compares pixels or bytes, not only
// that an image arrived. Screenshots go to LUCENT_TEST_OUTPUT; the page's own timings are
// printed as a table (they are measurements, not assertions: the machine is shared).
//   LUCENT_BINARY=build/server/lucent LUCENT_ASSETS_DIR=tests/assets LUCENT_TEST_OUTPUT=out \
//   NODE_PATH=build/tools/node_modules node tests/browser/preview_test.mjs
import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import assert from "node:assert/strict";
import { imageOnScreen, launchBrowser, meanDifference, meanRed, pixels, pressKeys, renderedBy, settled, startServer } from "./page_harness.mjs";

const binary = process.env.LUCENT_BINARY, assets = process.env.LUCENT_ASSETS_DIR;
const output = process.env.LUCENT_TEST_OUTPUT || mkdtempSync(join(tmpdir(), "lucent-browser-"));
mkdirSync(output, { recursive: true });
const scratch = mkdtempSync(join(tmpdir(), "lucent-browser-scratch-"));
const bunny = join(assets, "StanfordBunny-5k/bunny.glb"), head = join(assets, "LeePerrySmith/LeePerrySmith.glb");
const spheres = join(assets, "MetalRoughSpheresNoTextures/MetalRoughSpheresNoTextures.glb");

const timings = [];
// The page's own change-to-screen times of what it showed since `from`, and whether the
// server re-shaded each (X-Lucent-Cache gbuffer=hit).
function recordTimings(model, shown, from) {
  for (const s of shown.slice(from)) timings.push({ model, size: s.size, ms: s.ms, reshaded: s.reshaded });
}

// A model store of 600 kB: the bunny (137 kB) and the head (405 kB) fit together, the spheres
// (291 kB) then evict the least recent.
const { server, url, log } = await startServer(binary, ["--cache-dir", join(scratch, "cache"), "--model-store-bytes", "600000"]);
const browser = await launchBrowser();
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  const pageErrors = [];
  page.on("pageerror", (e) => pageErrors.push(String(e)));
  await page.goto(url + "/");

  // Upload once; the first image is the full size.
  await page.setInputFiles("#files", bunny);
  await settled(page);
  assert.equal(await page.evaluate(() => lucent.uploads), 1);
  assert.match(await page.textContent("#modelInfo"), /5696 triangles/);
  await page.screenshot({ path: join(output, "1-uploaded.png") });
  const first = await pixels(page);
  assert.ok(first.some((v, i) => i % 4 === 3 && v > 0), "the image is not empty");

  // A slider moved with the keyboard: more translucency scale, a brighter (back-lit) model;
  // only the scene is sent, never the model again.
  let shownBefore = await page.evaluate(() => lucent.shown.length);
  await pressKeys(page, "#scale", "ArrowRight", 40);
  await settled(page);
  const scaleShown = await page.evaluate(() => lucent.shown);
  recordTimings("bunny-5k", scaleShown, shownBefore);
  assert.ok(scaleShown.at(-1).reshaded && /re-shaded/.test(await page.textContent("#timing")),
            `a translucency change re-shades the kept G-buffer: ${scaleShown.at(-1).cache}`);
  // Single steps of the power slider, each left to settle: the preview and the full size of
  // each are re-shades, timed apart from the drag's frames below.
  for (let i = 0; i < 5; ++i) {
    shownBefore = await page.evaluate(() => lucent.shown.length);
    await pressKeys(page, "#power", "ArrowRight", 1);
    await settled(page);
    recordTimings("bunny-5k", await page.evaluate(() => lucent.shown), shownBefore);
  }
  await pressKeys(page, "#power", "ArrowLeft", 5);
  await settled(page);
  const brighter = await pixels(page);
  assert.ok(meanRed(brighter) > meanRed(first) + 1, `scale up brightens: ${meanRed(first)} -> ${meanRed(brighter)}`);
  assert.equal(await page.evaluate(() => lucent.uploads), 1, "the model is not uploaded again");
  await page.screenshot({ path: join(output, "2-scale.png") });

  // A two-second drag on the image orbits the camera.
  const requestsBefore = await page.evaluate(() => lucent.requests);
  shownBefore = await page.evaluate(() => lucent.shown.length);
  const box = await page.locator("#view").boundingBox();
  await page.mouse.move(box.x + 100, box.y + 256);
  await page.mouse.down();
  const dragStart = Date.now();
  for (let i = 1; Date.now() - dragStart < 2000; ++i) {  // a pointer event a frame, left to right
    await page.mouse.move(box.x + 100 + Math.min(i * 3, 380), box.y + 256);
    await page.waitForTimeout(16);
  }
  await page.mouse.up();
  await settled(page);
  const dragRequests = (await page.evaluate(() => lucent.requests)) - requestsBefore;
  const dragShown = await page.evaluate(() => lucent.shown);
  recordTimings("bunny-5k", dragShown, shownBefore);
  assert.ok(!dragShown[shownBefore].reshaded, "a new camera draws its G-buffer");
  const orbited = await pixels(page);
  assert.ok(meanDifference(orbited, brighter) > 1, "the drag turned the camera");

  // Layers: the thickness layer is not the beauty image, and switching back restores it.
  await page.selectOption("#layer", "thickness");
  await settled(page);
  const thickness = await pixels(page);
  assert.ok(meanDifference(thickness, orbited) > 5, "the thickness layer differs from beauty");
  await page.screenshot({ path: join(output, "3-thickness-layer.png") });
  await page.selectOption("#layer", "beauty");
  await settled(page);
  assert.ok(meanDifference(await pixels(page), orbited) < 0.5, "beauty again");

  // Shadows off: the scene says so, and the key light reaches what the bunny shadowed.
  await page.uncheck("#shadows");
  await settled(page);
  assert.deepEqual(JSON.parse(await page.inputValue("#sceneText")).shadows, { enabled: false });
  assert.ok(meanDifference(await pixels(page), orbited) > 0.05, "shadows off lights what they darkened");
  await page.check("#shadows");
  await settled(page);
  assert.ok(meanDifference(await pixels(page), orbited) < 0.5, "shadows again");

  // The scene JSON offered renders the same image through /v1/render, the model uploaded beside it.
  const offered = JSON.parse(await page.inputValue("#sceneText"));
  assert.equal(offered.model.uri, "bunny.glb");
  assert.ok((await renderedBy(url, offered, bunny)).equals(await imageOnScreen(page)), "the offered scene gives the image on screen, byte for byte");

  // A preset from the service's schema: the scene names it, the parameters it brings are
  // greyed, the image changes (skin is far dimmer back-lit than the defaults), and none again
  // gives the image of the controls back.
  await page.waitForFunction(() => document.querySelectorAll("#preset option").length > 5);
  await page.selectOption("#preset", "skin");
  await settled(page);
  assert.equal(await page.evaluate(() => state.scene.materials[0].translucency.preset), "skin");
  assert.equal(await page.isDisabled("#power"), true, "a preset's parameters are not the controls'");
  const skin = await page.evaluate(() => state.presets.skin);
  assert.equal(await page.textContent("output[for=power]"), String(skin.power), "the greyed slider shows the preset's power");
  assert.equal(await page.textContent("output[for=wrap]"), skin.wrap.map((w) => +w.toFixed(4)).join(" "));
  assert.ok(meanDifference(await pixels(page), orbited) > 0.5, "the skin preset changes the image");
  await page.screenshot({ path: join(output, "3-preset-skin.png") });
  // The model's size in the world: the page shows it, and the preset's lengths (metres) read at
  // it: the sample bunny is 2.5 units across, and at 2 cm a unit (5 cm across) skin's bake lets
  // light through where at 2.5 m it lets none.
  await page.selectOption("#layer", "thickness");
  await settled(page);
  const presetImage = await pixels(page);
  const across = (text) => parseFloat(text.match(/([0-9.e-]+) m across/)[1]);
  const sizeAtOne = across(await page.textContent("#modelInfo"));
  await page.fill("#metresPerUnit", "0.02");
  await settled(page);
  assert.equal(await page.evaluate(() => state.scene.model.metresPerUnit), 0.02);
  assert.ok(Math.abs(across(await page.textContent("#modelInfo")) / sizeAtOne - 0.02) < 1e-4, "the size shown follows metres per unit");
  assert.ok(meanDifference(await pixels(page), presetImage) > 10, "a smaller model lets light through");
  await page.fill("#metresPerUnit", "1");
  await page.selectOption("#layer", "beauty");
  await settled(page);
  assert.equal(await page.evaluate(() => state.scene.model.metresPerUnit), undefined, "1, the default, is left out");
  await page.selectOption("#preset", "");
  await settled(page);
  assert.ok(meanDifference(await pixels(page), orbited) < 0.5, "no preset: the controls' image again");
  assert.equal(await page.textContent("output[for=power]"), "4", "and the controls' own power");
  // The wrap (shading.md T5): the scene carries it, the terminator brightens; 0 leaves it out.
  await pressKeys(page, "#wrap", "ArrowRight", 20);
  await settled(page);
  assert.deepEqual(await page.evaluate(() => state.scene.materials[0].translucency.wrap), [0.2, 0.2, 0.2]);
  assert.ok(meanDifference(await pixels(page), orbited) > 0.5, "a wrap changes the image");
  await pressKeys(page, "#wrap", "ArrowLeft", 20);
  await settled(page);
  assert.equal(await page.evaluate(() => state.scene.materials[0].translucency.wrap), undefined, "0, the default, is left out");
  // The diffuse scale: the scene carries it, the lit side brightens; 1 leaves it out.
  await pressKeys(page, "#diffuseScale", "ArrowRight", 30);
  await settled(page);
  assert.equal(await page.evaluate(() => state.scene.materials[0].translucency.diffuseScale), 1.3);
  assert.ok(meanDifference(await pixels(page), orbited) > 0.5, "a diffuse scale changes the image");
  await pressKeys(page, "#diffuseScale", "ArrowLeft", 30);
  await settled(page);
  assert.equal(await page.evaluate(() => state.scene.materials[0].translucency.diffuseScale), undefined, "1, the default, is left out");

  // The head, for the timings of a 17.7k-triangle model.
  await page.setInputFiles("#files", head);
  await page.waitForFunction(() => state.model && state.model.name === "LeePerrySmith.glb" && lucent.shown.length > 0 &&
                                   state.scene.model.uri === "LeePerrySmith.glb", null, { timeout: 60000, polling: 50 });
  await settled(page);
  shownBefore = await page.evaluate(() => lucent.shown.length);
  await pressKeys(page, "#power", "ArrowLeft", 20);
  await settled(page);
  await pressKeys(page, "#azimuth", "ArrowRight", 20);
  await settled(page);
  recordTimings("LeePerrySmith", await page.evaluate(() => lucent.shown), shownBefore);
  await page.screenshot({ path: join(output, "4-head.png") });

  // Evicted: another upload pushes the head out of the store; the next change uploads it again.
  const evict = await fetch(url + "/v1/models", { method: "POST", headers: { "Content-Type": "model/gltf-binary" }, body: readFileSync(spheres) });
  assert.equal(evict.status, 200);
  const beforeEviction = await pixels(page);
  const uploads = await page.evaluate(() => lucent.uploads);
  await pressKeys(page, "#azimuth", "ArrowLeft", 20);
  await settled(page);
  assert.equal(await page.evaluate(() => lucent.uploads), uploads + 1, "the evicted model was uploaded again");
  assert.ok(meanDifference(await pixels(page), beforeEviction) > 0.5, "and the new view is on screen");
  assert.equal(await page.isVisible("#error"), false);

  // A bundled sample comes at its real size, so that a preset shows its medium there; a file
  // chosen after it starts again at glTF's metre.
  await page.selectOption("#sample", "LeePerrySmith.glb");
  await page.waitForFunction(() => $("metresPerUnit").value === "0.027" && / 0\.\d+ m across/.test($("modelInfo").textContent), null,
                             { timeout: 60000, polling: 50 });
  await settled(page);
  assert.equal(await page.evaluate(() => state.scene.model.metresPerUnit), 0.027);
  await page.setInputFiles("#files", bunny);
  await page.waitForFunction(() => $("metresPerUnit").value === "1" && / 2\.51 m across/.test($("modelInfo").textContent), null,
                             { timeout: 60000, polling: 50 });
  await settled(page);

  // An animated model offers its animation; a time poses it, the scene carries the pose, and
  // the rest pose is the default.
  await page.setInputFiles("#files", join(assets, "CesiumMan/CesiumMan.glb"));
  await page.waitForFunction(() => state.model && state.model.name === "CesiumMan.glb" && state.scene && state.scene.model.uri === "CesiumMan.glb",
                             null, { timeout: 60000, polling: 50 });
  await settled(page);
  assert.equal(await page.isVisible("#animationRow"), true);
  assert.equal(await page.isVisible("#variantRow"), false, "CesiumMan has no variants");
  assert.equal(await page.evaluate(() => state.scene.model.animation), undefined);
  const rest = await pixels(page);
  await page.selectOption("#animation", "0");
  await page.evaluate(() => { $("time").value = 1.2; $("time").dispatchEvent(new Event("input")); });
  await page.waitForFunction(() => state.scene.model.animation && state.scene.model.animation.time === 1.2, null, { timeout: 60000, polling: 50 });
  await settled(page);
  assert.deepEqual(await page.evaluate(() => state.scene.model.animation), { clip: 0, time: 1.2 });
  assert.ok(meanDifference(await pixels(page), rest) > 0.5, "the pose changes the image");
  await page.screenshot({ path: join(output, "5-animation.png") });

  // A model the service refuses shows the problem's message on the page.
  const bad = join(scratch, "broken.glb");
  writeFileSync(bad, "glTF but not really");
  await page.setInputFiles("#files", bad);
  await page.waitForSelector("#error", { state: "visible" });
  const message = await page.textContent("#error");
  assert.match(message, /^The service refused the model: broken\.glb: truncated GLB/, message);
  assert.equal(await page.evaluate(() => state.image === null && !$("view").hasAttribute("src")), true, "the old image is cleared");
  await page.screenshot({ path: join(output, "6-refused.png") });
  assert.deepEqual(pageErrors, []);

  // The page's own timings, change to screen, after each model's first (baking) image.
  const median = (v) => v.sort((a, b) => a - b)[Math.floor(v.length / 2)];
  console.log("change-to-screen, ms (the page's own timing; median of n), re-shaded and drawn apart");
  for (const model of ["bunny-5k", "LeePerrySmith"])
    for (const size of [256, 512])
      for (const reshaded of [true, false]) {
        const v = timings.filter((t) => t.model === model && t.size === size && t.reshaded === reshaded).map((t) => t.ms);
        if (v.length)
          console.log(`${model.padEnd(14)} ${String(size).padStart(4)}^2 ${reshaded ? "re-shaded" : "drawn    "}  median ${median(v).toFixed(1).padStart(7)}  n ${v.length}`);
      }
  console.log(`a 2-second drag sent ${dragRequests} requests`);
  writeFileSync(join(output, "timings.json"), JSON.stringify({ timings, dragRequests }, null, 2));
  console.log(`screenshots in ${output}`);
} catch (e) {
  console.error(log());
  throw e;
} finally {
  await browser.close();
  server.kill("SIGTERM");
}

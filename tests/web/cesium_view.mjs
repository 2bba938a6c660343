// CesiumJS in headless Chromium opens an exported 3D Tiles tileset, as a Cesium user would:
// a page served from localhost (nothing else is reachable) loads the tileset, shows it whole,
// then flies close over it; the run records every request, console message and tile load, and
// a screenshot of the close view with its pixel statistics.
//
//   node cesium_view.mjs --tileset DIR --finest-level N --screenshot OUT.png [--chromium PATH]
//        [--close-level L --close-range-m R]
//
// The close view looks down 30 degrees at the tileset's centre from 0.45 of its radius, or with
// --close-level down 45 degrees from R metres at the first tile of level L (for databases too
// large for the first).
//
// Prints one JSON object (console errors, tiles requested per level, time to the first finest
// tile, pixel statistics) and exits 0 when the client raised no error, loaded finest-level tiles
// close up and drew textured terrain; 1 with the reasons on stderr otherwise.
import http from 'node:http';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import puppeteer from 'puppeteer-core';

const here = path.dirname(fileURLToPath(import.meta.url));
const arg = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const tilesetDir = path.resolve(arg('tileset'));
const finestLevel = Number(arg('finest-level'));
const screenshot = path.resolve(arg('screenshot'));
const chromium = arg('chromium', '/usr/bin/chromium');
const timeoutMs = Number(arg('timeout-s', '240')) * 1000;
const closeLevel = arg('close-level') === undefined ? -1 : Number(arg('close-level'));
const closeRangeM = Number(arg('close-range-m', '0'));
const cesiumDir = path.join(here, 'node_modules', 'cesium', 'Build', 'Cesium');

const page_html = `<!DOCTYPE html><html><head><meta charset="utf-8">
<script>window.CESIUM_BASE_URL = '/cesium/';</script>
<script src="/cesium/Cesium.js"></script>
<link rel="stylesheet" href="/cesium/Widgets/widgets.css">
<style>html, body, #view { margin: 0; width: 100%; height: 100%; overflow: hidden; }</style>
</head><body><div id="view"></div></body></html>`;

const types = { '.js': 'text/javascript', '.json': 'application/json', '.glb': 'model/gltf-binary', '.css': 'text/css',
  '.png': 'image/png', '.jpg': 'image/jpeg', '.svg': 'image/svg+xml', '.wasm': 'application/wasm', '.html': 'text/html' };
const requests = [];
const missing = [];
const server = http.createServer((req, res) => {
  const url = decodeURIComponent(new URL(req.url, 'http://localhost').pathname);
  requests.push({ url, t: performance.now() });
  let file = null;
  if (url === '/') { res.writeHead(200, { 'content-type': 'text/html' }); res.end(page_html); return; }
  if (url.startsWith('/cesium/')) file = path.join(cesiumDir, url.slice(8));
  if (url.startsWith('/tileset/')) file = path.join(tilesetDir, url.slice(9));
  if (url === '/favicon.ico') { res.writeHead(204); res.end(); return; }
  if (!file || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
    missing.push(url);
    res.writeHead(404); res.end(); return;
  }
  res.writeHead(200, { 'content-type': types[path.extname(file)] || 'application/octet-stream' });
  fs.createReadStream(file).pipe(res);
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const origin = `http://127.0.0.1:${server.address().port}`;

const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'fvss-chromium-'));
const browser = await puppeteer.launch({
  executablePath: chromium, headless: true, userDataDir: profile,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
    '--disable-dev-shm-usage', '--window-size=1280,720'],
});
const failures = [];
const consoleErrors = [];
const offsite = [];
let result = {};
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 720 });
  page.on('console', (m) => {
    if (m.type() === 'error') consoleErrors.push(m.text());
    if (process.env.FVSS_WEB_DEBUG) console.error(`console ${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => consoleErrors.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => consoleErrors.push(`request failed: ${r.url()}`));
  // Nothing but localhost: a request elsewhere (Cesium ion, imagery) is a failure.
  await page.setRequestInterception(true);
  page.on('request', (r) => {
    if (r.url().startsWith(origin) || r.url().startsWith('data:') || r.url().startsWith('blob:')) r.continue();
    else { offsite.push(r.url()); r.abort(); }
  });
  const opened = performance.now();
  await page.goto(origin + '/', { waitUntil: 'load', timeout: timeoutMs });
  page.setDefaultTimeout(timeoutMs);
  await page.evaluate(async () => {
    const viewer = new Cesium.Viewer('view', {
      baseLayer: false, baseLayerPicker: false, geocoder: false, timeline: false, animation: false,
      homeButton: false, sceneModePicker: false, navigationHelpButton: false, fullscreenButton: false,
      infoBox: false, selectionIndicator: false, skyBox: false, skyAtmosphere: false,
      contextOptions: { webgl: { preserveDrawingBuffer: true } },
    });
    // The terrain is the tileset: no globe under it, a black sky, so pixels say what it drew.
    viewer.scene.globe.show = false;
    viewer.scene.backgroundColor = Cesium.Color.BLACK;
    // Midday sun over the Pacific Northwest (19:00 UTC), whatever the hour the test runs.
    viewer.clock.currentTime = Cesium.JulianDate.fromIso8601('2026-06-21T19:00:00Z');
    viewer.clock.shouldAnimate = false;
    // One pixel of screen-space error: the switch fvss-fly uses (pipeline/export/tileset_export.h).
    const tileset = await Cesium.Cesium3DTileset.fromUrl('/tileset/tileset.json', { maximumScreenSpaceError: 1 });
    viewer.scene.primitives.add(tileset);
    window.fvss = { viewer, tileset, loads: [], frames: 0 };
    viewer.scene.postRender.addEventListener(() => { window.fvss.frames++; });
    tileset.tileLoad.addEventListener((tile) => window.fvss.loads.push({ uri: String(tile.content?.url ?? tile._contentResource?.url ?? ''), t: performance.now() }));
    tileset.tileFailed.addEventListener((e) => console.error(`tile failed: ${e.url}: ${e.message}`));
  });
  // Settled: ten frames drawn since the camera moved (software rendering is slow to start the
  // requests a move causes), then the tileset reports every tile the view needs loaded, nothing
  // pending or processing, on five polls in a row.
  const settle = async () => {
    await page.evaluate(() => { window.fvss.quiet = 0; window.fvss.movedAt = window.fvss.frames; });
    await page.waitForFunction(() => {
      const f = window.fvss, s = f.tileset.statistics;
      const idle = f.frames - f.movedAt >= 10 && f.tileset.tilesLoaded && s.numberOfPendingRequests === 0 &&
        s.numberOfTilesProcessing === 0;
      f.quiet = idle ? f.quiet + 1 : 0;
      return f.quiet >= 5;
    }, { polling: 200 });
  };
  // The whole tileset in view, then close over it, looking down 30 degrees.
  // level < 0: the tileset's bounding sphere, range its radius times `range`; otherwise the first
  // tile of that level, `range` metres.
  const look = async (level, range, pitchDeg) => page.evaluate((l, r, p) => {
    const { viewer, tileset } = window.fvss;
    let s = tileset.boundingSphere, metres = s.radius * r;
    if (l >= 0) {
      let tile = tileset.root;
      for (let i = 0; i < l && tile.children.length; i++) tile = tile.children[0];
      s = tile.boundingSphere;
      metres = r;
    }
    viewer.camera.lookAt(s.center, new Cesium.HeadingPitchRange(0.6, Cesium.Math.toRadians(p), metres));
    viewer.camera.lookAtTransform(Cesium.Matrix4.IDENTITY);
    return performance.now();
  }, level, range, pitchDeg);
  await look(-1, 2.5, -60);
  await settle();
  const closeAt = closeLevel >= 0 ? await look(closeLevel, closeRangeM, -45) : await look(-1, 0.45, -30);
  await settle();
  await new Promise((r) => setTimeout(r, 1000));  // frames after the last load
  const view = await page.evaluate(() => {
    const canvas = window.fvss.viewer.scene.canvas;
    const copy = document.createElement('canvas');
    copy.width = canvas.width; copy.height = canvas.height;
    const ctx = copy.getContext('2d');
    ctx.drawImage(canvas, 0, 0);
    const px = ctx.getImageData(0, 0, copy.width, copy.height).data;
    let terrain = 0, sum = 0, sum2 = 0, saturation = 0;
    const buckets = new Set();
    for (let i = 0; i < px.length; i += 4) {
      const r = px[i], g = px[i + 1], b = px[i + 2];
      if (r + g + b < 12) continue;  // the black sky
      terrain++;
      const y = 0.299 * r + 0.587 * g + 0.114 * b;
      sum += y; sum2 += y * y;
      const hi = Math.max(r, g, b), lo = Math.min(r, g, b);
      saturation += hi ? (hi - lo) / hi : 0;
      buckets.add((r >> 4) << 8 | (g >> 4) << 4 | (b >> 4));
    }
    const n = Math.max(terrain, 1), mean = sum / n;
    return { width: copy.width, height: copy.height, terrain_fraction: terrain / (px.length / 4),
      luminance_mean: mean, luminance_std: Math.sqrt(Math.max(sum2 / n - mean * mean, 0)),
      mean_saturation: saturation / n, colour_buckets: buckets.size, loads: window.fvss.loads };
  });
  await page.screenshot({ path: screenshot });
  const level = (uri) => Number((/tiles\/(\d+)_\d+_\d+\.glb/.exec(uri) || [])[1]);
  const tileRequests = requests.filter((r) => r.url.startsWith('/tileset/tiles/'));
  const perLevel = {};
  for (const r of tileRequests) perLevel[level(r.url)] = (perLevel[level(r.url)] || 0) + 1;
  const finest = view.loads.filter((l) => level(l.uri) === finestLevel);
  result = {
    console_errors: consoleErrors, missing_files: missing, offsite_requests: offsite, tile_requests_per_level: perLevel,
    finest_tiles_loaded: finest.length,
    first_finest_tile_after_open_ms: finest.length ? finest[0].t : null,
    first_finest_tile_after_close_view_ms: finest.length ? Math.max(finest.find((l) => l.t >= closeAt)?.t - closeAt, 0) : null,
    node_clock_total_ms: performance.now() - opened,
    pixels: { ...view, loads: undefined },
  };
  if (consoleErrors.length) failures.push(`${consoleErrors.length} console errors: ${consoleErrors[0]}`);
  if (missing.length) failures.push(`${missing.length} requests for files that are not there: ${missing[0]}`);
  if (offsite.length) failures.push(`requests beyond localhost: ${offsite[0]}`);
  if (!finest.length) failures.push(`no tile of the finest level ${finestLevel} was loaded close up`);
  if (view.terrain_fraction < 0.3) failures.push(`terrain covers ${view.terrain_fraction.toFixed(3)} of the view`);
  if (view.mean_saturation < 0.05 || view.colour_buckets < 40 || view.luminance_std < 8)
    failures.push(`the terrain does not look textured: ${JSON.stringify({ ...view, loads: undefined })}`);
} catch (e) {
  failures.push(`the browser run failed: ${e.message}; console errors: ${consoleErrors.join(' | ')}; missing: ${missing.join(' ')}`);
} finally {
  await browser.close();
  server.close();
  fs.rmSync(profile, { recursive: true, force: true });
}
console.log(JSON.stringify(result, null, 1));
for (const f of failures) console.error(`cesium_view: ${f}`);
process.exit(failures.length ? 1 : 0);

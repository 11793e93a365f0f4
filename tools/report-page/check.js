// SPDX-License-Identifier: MIT
// tools/report-page/check.js — drives fixshade_sim's HTML report (host_sim/html_report.cpp)
// in Debian's headless Chromium through the DevTools protocol over a pipe (no port, no
// npm package, no browser download) and checks what a person would: every image loads,
// the page fits a 1280-pixel window with the images at 1:1, the summary sorts, swap and
// flicker alternate fixed and reference, the zoom is nearest-neighbour and closes, the
// overdraw link opens its image, no script error, no request leaves the file system.
// Writes screenshots of the top of the page, of a run and of the zoom.
//
// Usage: node tools/report-page/check.js PAGE.html SCREENSHOT_DIR [--chromium PATH]
// Exit status 0 when every check passes, 1 otherwise; the last line is "N passed, M failed".
'use strict';
const { spawn } = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');

const args = process.argv.slice(2);
if (args.includes('--help') || args.includes('-h') || args.length < 2) {
  process.stdout.write(fs.readFileSync(__filename, 'utf8').split('\n').slice(1, 12)
                         .map((l) => l.replace(/^\/\/ ?/, '')).join('\n') + '\n');
  process.exit(args.length < 2 && !args.includes('--help') && !args.includes('-h') ? 1 : 0);
}
const page = path.resolve(args[0]);
const shots = path.resolve(args[1]);
const ci = args.indexOf('--chromium');
const chromium = ci >= 0 ? args[ci + 1] : '/usr/bin/chromium';
const kWidth = 1280, kHeight = 900;

const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'fixshade-chromium-'));
const browser = spawn(chromium, [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
  '--disable-sync', '--no-first-run', '--no-default-browser-check', '--disable-default-apps', '--mute-audio',
  '--disable-extensions', '--user-data-dir=' + profile, '--remote-debugging-pipe', 'about:blank',
], { stdio: ['ignore', 'ignore', 'pipe', 'pipe', 'pipe'] });
let stderr = '';
browser.stderr.on('data', (d) => { stderr += d; });

// The protocol: JSON messages separated by NUL, commands on fd 3, answers and events on fd 4.
let nextId = 1, buffer = '';
const pending = new Map(), listeners = [];
browser.stdio[4].on('data', (chunk) => {
  buffer += chunk.toString('utf8');
  let end;
  while ((end = buffer.indexOf('\0')) >= 0) {
    const msg = JSON.parse(buffer.slice(0, end));
    buffer = buffer.slice(end + 1);
    if (msg.id !== undefined && pending.has(msg.id)) {
      const { resolve, reject, method } = pending.get(msg.id);
      pending.delete(msg.id);
      if (msg.error) reject(new Error(method + ': ' + msg.error.message));
      else resolve(msg.result);
    } else if (msg.method) {
      for (const l of listeners.slice()) l(msg);
    }
  }
});
function send(method, params = {}, sessionId) {
  const id = nextId++;
  const msg = { id, method, params };
  if (sessionId) msg.sessionId = sessionId;
  return new Promise((resolve, reject) => {
    pending.set(id, { resolve, reject, method });
    browser.stdio[3].write(JSON.stringify(msg) + '\0');
  });
}
function waitFor(method, timeoutMs = 20000) {
  return new Promise((resolve, reject) => {
    const t = setTimeout(() => reject(new Error('timed out waiting for ' + method)), timeoutMs);
    const l = (msg) => {
      if (msg.method !== method) return;
      clearTimeout(t);
      listeners.splice(listeners.indexOf(l), 1);
      resolve(msg.params);
    };
    listeners.push(l);
  });
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

let passed = 0, failed = 0;
function check(ok, what, detail) {
  if (ok) { passed++; console.log('ok    ' + what); }
  else { failed++; console.log('FAIL  ' + what + (detail !== undefined ? ': ' + JSON.stringify(detail) : '')); }
}

async function main() {
  const { targetId } = await send('Target.createTarget', { url: 'about:blank' });
  const { sessionId } = await send('Target.attachToTarget', { targetId, flatten: true });
  const cmd = (method, params) => send(method, params, sessionId);
  const evaluate = async (expression) => {
    const r = await cmd('Runtime.evaluate', { expression, returnByValue: true, awaitPromise: true });
    if (r.exceptionDetails) throw new Error('page script: ' + JSON.stringify(r.exceptionDetails.exception || r.exceptionDetails));
    return r.result.value;
  };
  const errors = [], foreign = [];
  listeners.push((msg) => {
    if (msg.sessionId !== sessionId) return;
    if (msg.method === 'Runtime.exceptionThrown') errors.push(msg.params.exceptionDetails.text);
    if (msg.method === 'Runtime.consoleAPICalled' && msg.params.type === 'error') errors.push('console.error');
    if (msg.method === 'Network.requestWillBeSent' && !/^(file|data|about):/.test(msg.params.request.url))
      foreign.push(msg.params.request.url);
  });
  await cmd('Runtime.enable');
  await cmd('Network.enable');
  await cmd('Page.enable');
  await cmd('Emulation.setDeviceMetricsOverride', { width: kWidth, height: kHeight, deviceScaleFactor: 1, mobile: false });
  const loaded = waitFor('Page.loadEventFired');
  await cmd('Page.navigate', { url: 'file://' + page });
  await loaded;

  // Clicks and keys as a person makes them: at the element's centre, through the input pipeline.
  const clickAt = async (selector) => {
    const box = await evaluate(`(() => { const e = document.querySelector(${JSON.stringify(selector)});
      if (!e) return null; e.scrollIntoView({block: 'center'}); const r = e.getBoundingClientRect();
      return {x: r.left + r.width / 2, y: r.top + r.height / 2}; })()`);
    if (!box) throw new Error('no element ' + selector);
    for (const type of ['mousePressed', 'mouseReleased'])
      await cmd('Input.dispatchMouseEvent', { type, x: box.x, y: box.y, button: 'left', clickCount: 1 });
    await sleep(50);
  };
  const key = async (k) => {
    for (const type of ['keyDown', 'keyUp']) await cmd('Input.dispatchKeyEvent', { type, key: k, text: type === 'keyDown' && k.length === 1 ? k : undefined });
    await sleep(50);
  };
  const shot = async (name) => {
    const { data } = await cmd('Page.captureScreenshot', { format: 'png' });
    fs.writeFileSync(path.join(shots, name), Buffer.from(data, 'base64'));
    console.log('      wrote ' + path.join(shots, name));
  };

  // Images.
  const imgs = await evaluate(`Array.from(document.querySelectorAll('img[src]')).map((i) => ({src: i.getAttribute('src'),
    ok: i.complete && i.naturalWidth > 0, w: i.naturalWidth, shown: Math.round(i.getBoundingClientRect().width)}))`);
  const runs = await evaluate(`document.querySelectorAll('section.run').length`);
  check(runs > 0 && imgs.length >= runs, 'the page has runs and their images', { runs, images: imgs.length });
  const broken = imgs.filter((i) => !i.ok).map((i) => i.src);
  check(broken.length === 0, 'every image loads (' + imgs.length + ')', broken);
  const scaled = imgs.filter((i) => i.ok && i.w !== i.shown).map((i) => i.src);
  check(scaled.length === 0, 'every image is shown at 1:1', scaled);
  const links = await evaluate(`Promise.all(Array.from(document.querySelectorAll('a.zoom-link')).map((a) =>
    new Promise((res) => { const i = new Image(); i.onload = () => res(null); i.onerror = () => res(a.getAttribute('href'));
    i.src = a.href; })))`);
  check(links.filter((l) => l !== null).length === 0, 'every linked image loads (' + links.length + ')',
        links.filter((l) => l !== null));
  const reports = await evaluate(`Array.from(document.querySelectorAll('a[href$=".json"]')).length`);
  check(reports === runs, 'every run links its JSON report', { reports, runs });

  // Layout.
  const width = await evaluate(`({scroll: document.documentElement.scrollWidth, inner: window.innerWidth,
    right: Math.max(...Array.from(document.querySelectorAll('section.run, table.summary, .panels')).map((e) => e.getBoundingClientRect().right))})`);
  check(width.scroll <= kWidth && width.right <= width.inner, 'everything fits a ' + kWidth + '-pixel window', width);
  await shot('screenshot.png');

  // Sorting.
  const column = (n) => evaluate(`Array.from(document.querySelectorAll('#summary tbody tr')).map((r) => {
    const c = r.cells[${n}]; return c.dataset.v !== undefined ? parseFloat(c.dataset.v) : c.textContent; })`);
  const sorted = (v, dir) => v.every((x, i) => i === 0 || (typeof x === 'number'
    ? (dir > 0 ? v[i - 1] <= x : v[i - 1] >= x) : (dir > 0 ? v[i - 1].localeCompare(x) <= 0 : v[i - 1].localeCompare(x) >= 0)));
  const heads = await evaluate(`Array.from(document.querySelectorAll('#summary th')).map((t) => t.textContent)`);
  const meanCol = heads.findIndex((h) => h.startsWith('mean'));
  await clickAt(`#summary th:nth-child(${meanCol + 1})`);
  const asc = await column(meanCol);
  check(sorted(asc, 1) && (asc.length < 2 || new Set(asc).size > 1), 'a click on "mean" sorts ascending', asc);
  await clickAt(`#summary th:nth-child(${meanCol + 1})`);
  check(sorted(await column(meanCol), -1), 'a second click sorts descending');
  await clickAt('#summary th:nth-child(1)');
  check(sorted(await column(0), 1), 'a click on "scene" sorts by name');

  // Swap, flicker and zoom in the run with the most pixels 1 LSB off (the most to see).
  const run = await evaluate(`(() => { let best = null, most = -1;
    document.querySelectorAll('section.run').forEach((r) => {
      if (!r.querySelector('button.flicker')) return;
      const m = /=1 LSB ([0-9.]+)/.exec(r.querySelector('.metrics').textContent);
      const v = m ? parseFloat(m[1]) : 0;
      if (v > most) { most = v; best = r.id; } });
    return best; })()`);
  check(run !== null, 'a run has the swap and flicker buttons');
  if (run !== null) {
    const state = () => evaluate(`(() => { const r = document.getElementById('${run}');
      const i = r.querySelector('img.swappable'); return {src: i.getAttribute('src'), label: r.querySelector('.which').textContent,
      ok: i.complete && i.naturalWidth > 0, pressed: r.querySelector('button.flicker').getAttribute('aria-pressed')}; })()`);
    const before = await state();
    check(/_fixed\.png$/.test(before.src) && before.label === 'fixed', 'the first panel starts on the fixed frame', before);
    await clickAt(`#${run} button.swap`);
    const swapped = await state();
    check(/_ref\.png$/.test(swapped.src) && swapped.label === 'reference' && swapped.ok, 'swap shows the reference', swapped);
    await clickAt(`#${run} button.swap`);
    check(/_fixed\.png$/.test((await state()).src), 'swap again shows the fixed frame');
    await clickAt(`#${run} button.flicker`);
    const seen = new Set();
    for (let i = 0; i < 15; i++) { const s = await state(); seen.add(s.label); if (s.pressed !== 'true') seen.add('unpressed'); await sleep(100); }
    check(seen.has('fixed') && seen.has('reference') && !seen.has('unpressed'), 'flicker alternates fixed and reference', [...seen]);
    await evaluate(`document.getElementById('${run}').scrollIntoView()`);
    await shot('screenshot-run.png');
    await clickAt(`#${run} button.flicker`);
    const stopped = new Set();
    for (let i = 0; i < 8; i++) { stopped.add((await state()).label); await sleep(100); }
    check(stopped.size === 1 && stopped.has('fixed'), 'a second click stops the flicker on the fixed frame', [...stopped]);

    // Zoom.
    await clickAt(`#${run} img[data-role=diff]`);
    const zoom = () => evaluate(`(() => { const z = document.getElementById('zoom'), i = z.querySelector('img');
      return {open: z.classList.contains('open'), src: i.getAttribute('src'), w: i.getBoundingClientRect().width,
      nat: i.naturalWidth, ok: i.complete && i.naturalWidth > 0, rendering: getComputedStyle(i).imageRendering,
      factor: z.dataset.factor}; })()`);
    let z = await zoom();
    check(z.open && /_diff\.png$/.test(z.src), 'a click on the diff opens the zoom on the diff', z);
    check(z.ok && z.w === z.nat * 4 && z.rendering === 'pixelated', 'the zoom is 4x, nearest-neighbour', z);
    await clickAt('#zoom button.factor[data-f="8"]');
    z = await zoom();
    check(z.w === z.nat * 8 && z.factor === '8', 'the 8x button zooms to 8x', z);
    await key('2');
    z = await zoom();
    check(/_ref\.png$/.test(z.src) && z.ok, 'key 2 shows the reference in the zoom', z);
    await clickAt('#zoom button.zflicker');
    const zseen = new Set();
    for (let i = 0; i < 15; i++) { zseen.add((await zoom()).src.replace(/.*_/, '')); await sleep(100); }
    check(zseen.has('fixed.png') && zseen.has('ref.png'), 'flicker in the zoom alternates fixed and reference', [...zseen]);
    await shot('screenshot-zoom.png');
    await key('Escape');
    check(!(await zoom()).open, 'Escape closes the zoom');
  }

  // The overdraw link opens its image in the zoom.
  const hasOverdraw = await evaluate(`document.querySelectorAll('a.zoom-link.overdraw').length`);
  if (hasOverdraw > 0) {
    await clickAt('a.zoom-link.overdraw');
    const z = await evaluate(`(() => { const z = document.getElementById('zoom'), i = z.querySelector('img');
      return {open: z.classList.contains('open'), src: i.getAttribute('src'), ok: i.complete && i.naturalWidth > 0}; })()`);
    check(z.open && /_overdraw\.png$/.test(z.src) && z.ok, 'the overdraw link opens the overdraw image', z);
    await key('Escape');
  }

  check(errors.length === 0, 'no script error', errors);
  check(foreign.length === 0, 'no request leaves the file system', foreign);
}

const guard = setTimeout(() => { console.log('FAIL  timed out after 90 s'); failed++; finish(); }, 90000);
let finishing = false;
function finish() {
  if (finishing) return;
  finishing = true;
  clearTimeout(guard);
  console.log(`${passed} passed, ${failed} failed`);
  const done = () => {
    // Chromium's helper processes may still be closing files in the profile: retry, and never
    // let the clean-up decide the result.
    try { fs.rmSync(profile, { recursive: true, force: true, maxRetries: 10, retryDelay: 100 }); } catch (e) {
      console.log('      could not remove ' + profile + ': ' + e.message);
    }
    process.exit(failed === 0 && passed > 0 ? 0 : 1);
  };
  if (browser.exitCode !== null || browser.signalCode !== null) return done();
  browser.once('exit', done);
  browser.kill();
}
browser.on('exit', (code) => {
  if (!finishing && pending.size > 0) {
    console.log('FAIL  chromium exited (' + code + '): ' + stderr.slice(-2000));
    failed++;
    finish();
  }
});
main().then(finish, (e) => { console.log('FAIL  ' + e.message); failed++; finish(); });

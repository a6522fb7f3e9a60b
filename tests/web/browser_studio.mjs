// Browser test of the web studio: starts `cogddn serve` on a free port, drives Debian's
// chromium headless through playwright-core (no browser download), creates a run, steps it
// five times with the keyboard, checks that the frame changes and the chain of thought
// appears, edits a knowledge-base entry and sees it saved (and a conflicting edit shown,
// not written), runs a one-episode evaluation, and keeps screenshots as artifacts.
//
//   node browser_studio.mjs --cogddn build/cli/cogddn --artifacts build/test-artifacts/browser --docs docs
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { createRequire } from 'node:module';

const here = path.dirname(fileURLToPath(import.meta.url));
const require = createRequire(path.join(here, 'package.json'));

function arg(name, fallback) {
  const i = process.argv.indexOf('--' + name);
  return i > 0 && i + 1 < process.argv.length ? process.argv[i + 1] : fallback;
}

const cogddn = arg('cogddn', path.join(here, '../../build/cli/cogddn'));
const artifacts = arg('artifacts', path.join(here, '../../build/test-artifacts/browser'));
const docs = arg('docs', '');
const chromiumPath = '/usr/bin/chromium';

function fail(message) {
  throw new Error(message);
}

function check(condition, message) {
  if (!condition) fail(message);
  console.log('ok - ' + message);
}

let chromium;
try {
  ({ chromium } = require('playwright-core'));
} catch (e) {
  console.error('playwright-core is missing: run scripts/setup.sh (npm install in tests/web)');
  process.exit(1);
}
if (!fs.existsSync(chromiumPath)) {
  console.error(`${chromiumPath} is missing: apt-get install chromium (scripts/setup.sh)`);
  process.exit(1);
}
if (!fs.existsSync(cogddn)) {
  console.error(`${cogddn} does not exist: build the cogddn target first`);
  process.exit(1);
}

// Starts the server and resolves with its URL once it prints it.
function startServer(work) {
  const child = spawn(cogddn, ['serve', '--port', '0', '--kb', path.join(work, 'kb.sqlite'), '--runs',
    path.join(work, 'runs'), '--primitives', '--perception', 'oracle'], { stdio: ['ignore', 'pipe', 'pipe'] });
  let output = '';
  const url = new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error('the server did not start within 120 s:\n' + output)), 120000);
    const onData = (chunk) => {
      output += chunk.toString();
      const m = output.match(/studio and API at (http:\/\/[^\s/]+)\//);
      if (m) { clearTimeout(timer); resolve(m[1]); }
    };
    child.stdout.on('data', onData);
    child.stderr.on('data', (chunk) => { output += chunk.toString(); });
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`the server exited (${code}):\n${output}`)); });
  });
  return { child, url, log: () => output };
}

async function apiCall(base, method, p, body, headers) {
  const res = await fetch(base + p, {
    method, headers: Object.assign({ 'Content-Type': 'application/json' }, headers || {}),
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  const text = await res.text();
  return { status: res.status, headers: res.headers, data: text ? JSON.parse(text) : null };
}

// A hash of the pixels the egocentric <img> shows once it has loaded `urlPart`.
async function frameHash(page, urlPart) {
  await page.waitForFunction((part) => {
    const img = document.querySelector('#ego-img');
    return img && img.dataset.src && img.dataset.src.endsWith(part) && img.complete && img.naturalWidth > 0;
  }, urlPart, { timeout: 30000 });
  return page.evaluate(() => {
    const img = document.querySelector('#ego-img');
    const c = document.createElement('canvas');
    c.width = img.naturalWidth;
    c.height = img.naturalHeight;
    const ctx = c.getContext('2d');
    ctx.drawImage(img, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let h = 2166136261;
    for (let i = 0; i < d.length; i += 3) { h ^= d[i]; h = Math.imul(h, 16777619); }
    return h >>> 0;
  });
}

// Layout rules a person would notice broken, checked on the live page: no control runs past
// (or is clipped by) its card, no button's text is cut off, and the main panels of the runs
// page do not overlap. Returns one line per violation.
async function layoutProblems(page) {
  return page.evaluate(() => {
    const problems = [];
    const visible = (e) => e.offsetParent !== null && e.getBoundingClientRect().width > 0;
    const name = (e) => e.id ? '#' + e.id : e.tagName.toLowerCase() + (e.className ? '.' + String(e.className).split(' ').join('.') : '') +
      (e.textContent.trim() ? ` "${e.textContent.trim().slice(0, 20)}"` : '');
    const page = document.querySelector('.page.active');
    for (const c of page.querySelectorAll('input, select, button, textarea')) {
      if (!visible(c)) continue;
      const box = c.closest('.card, .view, .controls');
      if (!box) continue;
      const a = c.getBoundingClientRect(), b = box.getBoundingClientRect();
      if (a.left < b.left - 1 || a.right > b.right + 1)
        problems.push(`${name(c)} [${Math.round(a.left)}..${Math.round(a.right)}] runs past ${name(box)} [${Math.round(b.left)}..${Math.round(b.right)}]`);
      if (c.tagName === 'BUTTON' && c.scrollWidth > c.clientWidth + 1)
        problems.push(`${name(c)} cuts its text (${c.scrollWidth} px in ${c.clientWidth})`);
    }
    for (const box of page.querySelectorAll('.card, .view, .controls'))
      if (visible(box) && getComputedStyle(box).overflowX !== 'auto' && box.scrollWidth > box.clientWidth + 1)
        problems.push(`${name(box)} hides ${box.scrollWidth - box.clientWidth} px of its content`);
    const panels = ['.view.ego', '.view.map', '.cot', '.controls', '.card.timeline', '#new-run']
      .map((q) => document.querySelector(q)).filter((e) => e && visible(e));
    for (let i = 0; i < panels.length; ++i)
      for (let j = i + 1; j < panels.length; ++j) {
        const a = panels[i].getBoundingClientRect(), b = panels[j].getBoundingClientRect();
        const w = Math.min(a.right, b.right) - Math.max(a.left, b.left);
        const h = Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top);
        if (w > 1 && h > 1) problems.push(`${name(panels[i])} and ${name(panels[j])} overlap by ${Math.round(w)}x${Math.round(h)} px`);
      }
    return problems;
  });
}

async function main() {
  fs.mkdirSync(artifacts, { recursive: true });
  const work = fs.mkdtempSync(path.join(os.tmpdir(), 'cogddn-browser-'));
  const profile = path.join(work, 'chromium-profile');
  const server = startServer(work);
  let context;
  const pageErrors = [];
  // Answers >= 400 the page received; chromium also logs each as a console error.
  const failedResponses = [];
  try {
    const base = await server.url;
    console.log('# server at ' + base);

    // A knowledge-base entry to edit later.
    const created = await apiCall(base, 'POST', '/v1/kb/entries', {
      demand: 'I am thirsty', description: 'A cup on the counter.', reasoning: 'Turn toward the cup.',
      decision: ['RotateRight'], tags: ['browser-test'],
      situation: { process: 'exploit', target_categories: ['Cup'], target_bearing_deg: 20, target_distance_m: 2,
        free_ahead_m: [2, 2, 2, 2, 2, 2, 2, 2, 2], obstacle_flag: false, horizon_deg: 0 },
    });
    check(created.status === 201, 'a knowledge-base entry was created through the API');
    const entryId = created.data.id;

    context = await chromium.launchPersistentContext(profile, {
      executablePath: chromiumPath,
      headless: true,
      args: ['--no-sandbox', '--headless', '--disable-gpu', '--disable-background-networking',
        '--disable-component-update', '--disable-sync', '--no-first-run'],
      viewport: { width: 1600, height: 1000 },
    });
    const page = context.pages()[0] || await context.newPage();
    page.on('pageerror', (e) => pageErrors.push(String(e)));
    // Every console error counts but the browser's note of the stale save's 412 (whose
    // answer is checked below).
    let conflictNotes = 0;
    page.on('console', (m) => {
      if (m.type() !== 'error') return;
      if (m.text().includes('status of 412') && conflictNotes++ === 0) return;
      pageErrors.push('console: ' + m.text());
    });
    page.on('response', (r) => {
      if (r.status() >= 400) failedResponses.push(`${r.request().method()} ${new URL(r.url()).pathname} ${r.status()}`);
    });
    // The builtin reasoner makes no HTTP calls: step 2's record is given the attempts a model
    // call retried after a 503 would have, to check that the chain of thought lists them.
    await page.route(/\/v1\/runs\/[^/]+\/steps\?from=/, async (route) => {
      const response = await route.fetch();
      const body = await response.json();
      for (const rec of body.steps || [])
        if (rec.step === 2 && rec.thought && rec.thought.exchanges && rec.thought.exchanges.length)
          rec.thought.exchanges[0].attempts = [
            { status: 503, latency_ms: 12, error: 'HTTP 503 (unavailable_error): Loading model' },
            { status: 200, latency_ms: 840.5 }];
      await route.fulfill({ response, json: body });
    });
    await page.goto(base + '/');
    await page.waitForFunction(() => document.querySelector('#server-status').textContent.includes('runs'));
    check(true, 'the studio loaded and reached the server');

    // A new run from the form.
    await page.fill('#nr-house', '1');
    await page.fill('#nr-demand', 'I am thirsty');
    await page.fill('#nr-max-steps', '40');
    await page.click('#nr-submit');
    await page.waitForSelector('#run-view:not([hidden])', { timeout: 120000 });
    await page.waitForFunction(() => document.querySelector('#tl-label').textContent === 'step 0 / 0');
    const first = await frameHash(page, '/steps/0/rgb.png');
    check(typeof first === 'number', 'the run shows its first frame');

    // Five agent decisions with the Space shortcut.
    const hashes = [first];
    await page.locator('body').click({ position: { x: 5, y: 60 } });
    for (let k = 1; k <= 5; ++k) {
      await page.keyboard.press('Space');
      await page.waitForFunction((n) => document.querySelector('#tl-label').textContent === `step ${n} / ${n}`, k,
        { timeout: 60000 });
      hashes.push(await frameHash(page, `/steps/${k}/rgb.png`));
    }
    check(new Set(hashes).size > 1, `the frame changed over five steps (${new Set(hashes).size} distinct frames)`);
    const status = await apiCall(base, 'GET', '/v1/runs');
    check(status.data.runs.length === 1 && status.data.runs[0].steps === 5, 'the server recorded five steps');

    // The chain of thought of the last decision, and of a step picked on the timeline.
    const cot = await page.textContent('#cot-body');
    check(cot.includes('Last decision') && cot.includes('Reasoning (R)') && cot.includes('Decision (S)'),
      'the chain of thought of the last decision appears');
    await page.click('#tl-strip .cell:nth-child(3)');
    await page.waitForFunction(() => document.querySelector('#tl-label').textContent === 'step 2 / 5');
    const cot2 = await page.textContent('#cot-body');
    check(cot2.includes('Step 2') && cot2.includes('Reasoning (R)') && !cot2.includes('Not decided yet'),
      'scrubbing to step 2 shows its chain of thought');
    check(cot2.includes('2 attempts') && cot2.includes('HTTP 503, 12.0 ms: HTTP 503 (unavailable_error): Loading model') &&
      cot2.includes('HTTP 200, 840.5 ms'), 'the exchange lists each HTTP attempt with its status, latency and error');
    await page.click('#overlay-toggle button[data-overlay="detections"]');
    await frameHash(page, '/steps/2/detections.png');
    check(true, 'the detections overlay loads');
    await page.click('#overlay-toggle button[data-overlay="truth"]');
    await frameHash(page, '/steps/2/truth.png');
    check(true, 'the truth overlay (true positives, false positives, misses) loads');
    await page.waitForFunction(() => {
      const img = document.querySelector('#map-img');
      return img.dataset.src && img.dataset.src.endsWith('/steps/2/topdown.png') && img.complete && img.naturalWidth > 0;
    });
    check(true, 'the top-down map with the trajectory loads');
    await page.keyboard.press('End');
    await page.click('#overlay-toggle button[data-overlay="rgb"]');
    await frameHash(page, '/steps/5/rgb.png');
    const runsShot = path.join(artifacts, 'studio_runs.png');
    await page.screenshot({ path: runsShot });
    if (docs) {
      fs.mkdirSync(docs, { recursive: true });
      fs.copyFileSync(runsShot, path.join(docs, 'browser_studio.png'));
    }

    // The layout at a laptop's and a small screen's size, with the agent configuration open.
    await page.click('#nr-config summary');
    for (const [width, height] of [[1400, 900], [1024, 700]]) {
      await page.setViewportSize({ width, height });
      await page.waitForTimeout(200);
      await page.screenshot({ path: path.join(artifacts, `studio_runs_${width}x${height}.png`) });
      const problems = await layoutProblems(page);
      check(problems.length === 0, `the runs page at ${width}x${height} keeps to its layout` +
        (problems.length ? ':\n    ' + problems.join('\n    ') : ''));
    }
    await page.setViewportSize({ width: 1600, height: 1000 });

    // After scrubbing back, the next decision is shown: following turns back on.
    await page.click('#tl-strip .cell:nth-child(2)');
    await page.waitForFunction(() => document.querySelector('#tl-label').textContent === 'step 1 / 5');
    check(!(await page.isChecked('#tl-follow')), 'scrubbing back stops following');
    await page.click('#btn-step');
    await page.waitForFunction(() => document.querySelector('#tl-label').textContent === 'step 6 / 6', null,
      { timeout: 60000 });
    check(await page.isChecked('#tl-follow'), 'a decision after scrubbing back is shown and followed');

    // Edit the knowledge-base entry in the table's editor.
    await page.click('.tab[data-tab="kb"]');
    await page.waitForSelector(`#kb-table tbody tr[data-id="${entryId}"]`);
    await page.click(`#kb-table tbody tr[data-id="${entryId}"]`);
    await page.waitForSelector('#kb-form:not([hidden])');
    await page.fill('#kb-f-reasoning', 'Edited in the browser test.');
    await page.click('#kb-save');
    await page.waitForFunction(() => document.querySelector('#kb-status').textContent.includes('revision 2'));
    const saved = await apiCall(base, 'GET', `/v1/kb/entries/${entryId}`);
    check(saved.data.reasoning === 'Edited in the browser test.' && saved.data.revision === 2 &&
      saved.headers.get('etag') === '"2"', 'the edit was saved (revision 2)');
    await page.waitForFunction((id) => {
      const cell = document.querySelector(`#kb-table tbody tr[data-id="${id}"] td:nth-child(8)`);
      return cell && cell.textContent === '2';
    }, entryId);
    check(true, 'the table shows the new revision');

    // Someone else edits the entry; the studio's next save is refused and shown, not written.
    const other = await apiCall(base, 'PATCH', `/v1/kb/entries/${entryId}`, { reasoning: 'Changed elsewhere.' },
      { 'If-Match': '"2"', 'Content-Type': 'application/merge-patch+json' });
    check(other.status === 200, 'a second editor changed the entry (revision 3)');
    await page.fill('#kb-f-description', 'My stale edit.');
    await page.click('#kb-save');
    await page.waitForSelector('#kb-conflict:not([hidden])');
    const banner = await page.textContent('#kb-conflict');
    check(banner.includes('revision 3') && banner.includes('reasoning'), 'the conflict is shown with what changed');
    const after = await apiCall(base, 'GET', `/v1/kb/entries/${entryId}`);
    check(after.data.revision === 3 && after.data.reasoning === 'Changed elsewhere.' &&
      after.data.description === 'A cup on the counter.', 'the conflicting edit was not written');
    await page.screenshot({ path: path.join(artifacts, 'studio_kb.png') });

    // A one-episode evaluation with live progress and its results table.
    await page.click('.tab[data-tab="evals"]');
    await page.fill('#ev-episodes', '1');
    await page.fill('#ev-max-steps', '6');
    await page.check('#ev-primitives');
    await page.click('#ev-form button[type="submit"]');
    await page.waitForFunction(() => {
      const rows = document.querySelectorAll('#ev-table tbody tr');
      return rows.length === 1 && rows[0].textContent.includes('finished');
    }, null, { timeout: 300000 });
    await page.waitForFunction(() => document.querySelectorAll('#ev-episodes-table tbody tr').length === 1);
    check(true, 'the evaluation finished and its results table lists the episode');
    await page.screenshot({ path: path.join(artifacts, 'studio_evals.png') });

    check(pageErrors.length === 0, 'no script errors in the page' + (pageErrors.length ? ': ' + pageErrors.join('; ') : ''));
    // The one refusal the studio provoked on purpose: the stale save.
    const unexpected = failedResponses.filter((f) => f !== `PATCH /v1/kb/entries/${entryId} 412`);
    check(unexpected.length === 0 && failedResponses.length === 1,
      'the page received no error answers but the stale save\'s 412' + (unexpected.length ? ': ' + unexpected.join('; ') : ''));
  } finally {
    if (context) await context.close();
    if (server.child.exitCode === null) {
      const exited = new Promise((resolve) => server.child.on('exit', resolve));
      server.child.kill('SIGTERM');
      const code = await Promise.race([exited, new Promise((r) => setTimeout(() => r('timeout'), 30000))]);
      if (code !== 0) console.error(`# the server ended with ${code}\n` + server.log());
    }
    fs.rmSync(work, { recursive: true, force: true });
  }
}

main().then(() => {
  console.log('# browser studio test passed; screenshots in ' + artifacts);
}, (e) => {
  console.error('not ok - ' + e.message);
  process.exit(1);
});

// CogDDN Studio in the browser: a client of the /v1 API and nothing else. Sections:
//   [api]       requests with the bearer token, images through fetch
//   [ui]        small DOM helpers, toasts, tabs, server health
//   [runs]      new run form, run list, controls, views, timeline
//   [cot]       the chain of thought of a step
//   [kb]        knowledge-base table, search, editor with ETag / If-Match
//   [evals]     evaluation form, live progress, results tables
//   [keys]      keyboard shortcuts
'use strict';

// ---------------------------------------------------------------------------- [api]
const auth = { token: localStorage.getItem('cogddn.token') || '' };

async function api(method, path, body, headers) {
  const h = Object.assign({}, headers || {});
  if (auth.token) h['Authorization'] = 'Bearer ' + auth.token;
  const init = { method, headers: h };
  if (body !== undefined) {
    if (!h['Content-Type']) h['Content-Type'] = 'application/json';
    init.body = JSON.stringify(body);
  }
  let res;
  try {
    res = await fetch(path, init);
  } catch (e) {
    return { status: 0, ok: false, data: { error: { message: 'the server cannot be reached' } }, headers: new Headers() };
  }
  const text = await res.text();
  let data = null;
  if (text) {
    try { data = JSON.parse(text); } catch (e) { data = text; }
  }
  if (res.status === 401) askToken();
  return { status: res.status, ok: res.ok, data, headers: res.headers };
}

function errorOf(r) {
  return r.data && r.data.error ? r.data.error.message : 'HTTP ' + r.status;
}

// Images go through fetch so that the token travels with them; the newest request wins.
async function loadImage(img, url) {
  const seq = (Number(img.dataset.seq) || 0) + 1;
  img.dataset.seq = String(seq);
  const h = auth.token ? { Authorization: 'Bearer ' + auth.token } : {};
  let res;
  try { res = await fetch(url, { headers: h }); } catch (e) { return; }
  if (img.dataset.seq !== String(seq)) return;
  if (!res.ok) { img.removeAttribute('src'); img.dataset.src = ''; return; }
  const blob = await res.blob();
  if (img.dataset.seq !== String(seq)) return;
  const previous = img.dataset.blob;
  const u = URL.createObjectURL(blob);
  img.dataset.blob = u;
  img.dataset.src = url;
  img.src = u;
  if (previous) URL.revokeObjectURL(previous);
}

// ---------------------------------------------------------------------------- [ui]
const $ = (sel, root) => (root || document).querySelector(sel);
const $$ = (sel, root) => Array.from((root || document).querySelectorAll(sel));

function el(tag, attrs, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === undefined || v === null || v === false) continue;
    if (k === 'class') e.className = v;
    else if (k === 'text') e.textContent = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v === true ? '' : v);
  }
  for (const c of children.flat()) {
    if (c === undefined || c === null || c === false) continue;
    e.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
  return e;
}

let toastTimer = null;
function toast(message, isError) {
  const t = $('#toast');
  t.textContent = message;
  t.className = 'toast' + (isError ? ' error' : '');
  t.hidden = false;
  clearTimeout(toastTimer);
  toastTimer = setTimeout(() => { t.hidden = true; }, isError ? 6000 : 2500);
}

function fmt(x, digits) {
  if (x === null || x === undefined || Number.isNaN(x)) return '–';
  return Number(x).toFixed(digits === undefined ? 2 : digits);
}
function pct(x) { return x === null || x === undefined ? '–' : (100 * x).toFixed(1); }
function ago(ms) {
  if (!ms) return '';
  const s = (Date.now() - ms) / 1000;
  if (s < 60) return Math.round(s) + ' s ago';
  if (s < 3600) return Math.round(s / 60) + ' min ago';
  if (s < 86400) return Math.round(s / 3600) + ' h ago';
  return new Date(ms).toISOString().slice(0, 10);
}
function poseText(p) {
  return p ? `x ${fmt(p.x)} z ${fmt(p.z)} · yaw ${p.yaw_deg}° · horizon ${p.horizon_deg}°` : '';
}

let currentTab = 'runs';
function showTab(name) {
  currentTab = name;
  for (const b of $$('.tab')) b.classList.toggle('active', b.dataset.tab === name);
  for (const p of $$('.page')) p.classList.toggle('active', p.id === 'page-' + name);
  if (name === 'kb') kb.load();
  if (name === 'evals') evals.refresh();
}

function askToken() {
  const m = $('#token-modal');
  if (!m.hidden) return;
  $('#token-input').value = auth.token;
  m.hidden = false;
  $('#token-input').focus();
}

async function refreshHealth() {
  const r = await api('GET', '/v1/health');
  const s = $('#server-status');
  s.textContent = '';
  if (!r.ok) {
    s.append(el('span', { class: 'dot bad' }), r.status === 401 ? 'token needed' : 'offline');
    return;
  }
  const h = r.data;
  const kbText = h.kb ? `KB ${h.kb.entries} entries` : 'no KB';
  s.append(el('span', { class: 'dot ok' }), `v${h.version} · ${h.runs.live}/${h.runs.max} runs · ${kbText}`);
  if (h.defaults) applyDefaults(h.defaults);
}

// The new-run and evaluation forms start from the server's defaults (its flags).
let defaultsApplied = false;
function applyDefaults(d) {
  if (defaultsApplied) return;
  defaultsApplied = true;
  const set = (id, v) => { if (v !== undefined && $(id)) $(id).value = v; };
  for (const prefix of ['#nr-', '#ev-']) {
    set(prefix + 'agent', d.agent);
    set(prefix + 'perception', d.perception);
    set(prefix + 'memory', d.memory);
    set(prefix + 'kb-use', d.kb_use);
    if ($(prefix + 'reflection')) $(prefix + 'reflection').checked = !!d.reflection;
  }
  set('#nr-matcher', d.matcher);
}

// ---------------------------------------------------------------------------- [runs]
const run = {
  id: null,
  status: null,
  records: [],      // index = step; records of the selected run
  selected: 0,
  overlay: 'rgb',
  follow: true,
  pollTimer: null,
  pending: 0,       // requests in flight that change the run
};

function runUrl(suffix) { return '/v1/runs/' + encodeURIComponent(run.id) + (suffix || ''); }

async function refreshRunList() {
  const r = await api('GET', '/v1/runs');
  if (!r.ok) return;
  const list = $('#run-list');
  list.textContent = '';
  $('#runs-count').textContent = `${r.data.runs.length}/${r.data.max_runs}`;
  for (const s of r.data.runs.slice().reverse()) {
    const li = el('li', { class: s.id === run.id ? 'selected' : '', 'data-id': s.id, onclick: () => selectRun(s.id) },
      el('div', { class: 'rl-main' },
        el('div', { class: 'rl-title', title: s.episode.demand }, s.episode.demand),
        el('div', { class: 'rl-sub' }, `${s.episode.house} · ${s.steps} steps · ${s.state}`)),
      el('button', { class: 'rl-del', title: 'Close this run', onclick: (ev) => { ev.stopPropagation(); deleteRun(s.id); } }, '✕'));
    list.append(li);
  }
  if (!r.data.runs.length) list.append(el('li', { class: 'muted' }, 'No runs yet.'));
}

async function createRun(ev) {
  ev.preventDefault();
  const kind = $('#nr-house-kind').value;
  const houseValue = $('#nr-house').value.trim();
  const body = { demand: $('#nr-demand').value.trim() };
  if (kind === 'seed') {
    if (!/^\d+$/.test(houseValue)) { $('#nr-error').textContent = 'The seed must be a whole number.'; return; }
    body.house = { seed: Number(houseValue) };
  } else {
    body.house = { ref: houseValue };
  }
  const maxSteps = Number($('#nr-max-steps').value);
  if (maxSteps) body.max_steps = maxSteps;
  if ($('#nr-name').value.trim()) body.name = $('#nr-name').value.trim();
  body.config = {
    agent: $('#nr-agent').value,
    perception: $('#nr-perception').value,
    memory: $('#nr-memory').value,
    kb_use: $('#nr-kb-use').value,
    matcher: $('#nr-matcher').value,
    reflection: $('#nr-reflection').checked,
  };
  if (body.config.perception === 'learned') body.config.modality = $('#nr-modality').value;
  $('#nr-error').textContent = '';
  $('#nr-submit').disabled = true;
  $('#nr-submit').textContent = 'Creating…';
  const r = await api('POST', '/v1/runs', body);
  $('#nr-submit').disabled = false;
  $('#nr-submit').textContent = 'Create run';
  if (r.status !== 201) { $('#nr-error').textContent = errorOf(r); return; }
  await selectRun(r.data.id);
  refreshRunList();
}

async function deleteRun(id) {
  const r = await api('DELETE', '/v1/runs/' + encodeURIComponent(id));
  if (r.status !== 204 && r.status !== 404) { toast(errorOf(r), true); return; }
  if (id === run.id) {
    run.id = null;
    run.status = null;
    run.records = [];
    $('#run-view').hidden = true;
    $('#run-empty').hidden = false;
    renderCot();
  }
  refreshRunList();
}

async function selectRun(id) {
  run.id = id;
  run.records = [];
  run.follow = true;
  $('#tl-follow').checked = true;
  for (const li of $$('#run-list li')) li.classList.toggle('selected', li.dataset.id === id);
  const r = await api('GET', runUrl());
  if (!r.ok) { toast(errorOf(r), true); return; }
  $('#run-empty').hidden = true;
  $('#run-view').hidden = false;
  await syncRecords(r.data);
}

// Brings the records up to the status's step count; the last known record is fetched again
// because it gains its decision once the next step is taken.
async function syncRecords(status) {
  const id = run.id;
  const reset = run.status && (status.steps < run.status.steps || status.episode_index !== run.status.episode_index);
  if (reset) run.records = [];
  const from = Math.max(0, run.records.length - 1);
  const r = await api('GET', runUrl(`/steps?from=${from}`));
  if (id !== run.id || !r.ok) return;
  run.records.length = Math.min(run.records.length, from);
  for (const rec of r.data.steps) run.records[rec.step] = rec;
  run.status = status;
  renderRunHeader();
  renderTimeline();
  if (run.follow || run.selected >= run.records.length) selectStep(run.records.length - 1);
  else renderStep();
  schedulePoll();
}

async function refreshRun() {
  if (!run.id) return;
  const r = await api('GET', runUrl());
  if (r.status === 404) { toast('The run has closed (deleted or expired).', true); deleteRun(run.id); return; }
  if (!r.ok) return;
  const changed = !run.status || r.data.steps !== run.status.steps || r.data.state !== run.status.state ||
    r.data.busy !== run.status.busy || r.data.episode_index !== run.status.episode_index;
  if (changed) await syncRecords(r.data);
  else { run.status = r.data; renderRunHeader(); schedulePoll(); }
}

function schedulePoll() {
  clearTimeout(run.pollTimer);
  const s = run.status;
  if (!s) return;
  const live = s.busy || s.state === 'running' || run.pending > 0;
  run.pollTimer = setTimeout(refreshRun, live ? 250 : 3000);
}

async function command(path, body, label) {
  if (!run.id) return;
  // A step or a run asked for now is what the user wants to see, even after scrubbing back.
  setFollow(true);
  run.pending++;
  renderRunHeader();
  const r = await api('POST', runUrl(path), body);
  run.pending--;
  if (r.status === 200 || r.status === 202) {
    await syncRecords(r.data.status);
  } else {
    toast(`${label}: ${errorOf(r)}`, true);
    if (r.data && r.data.error && r.data.error.status) await syncRecords(r.data.error.status);
    else renderRunHeader();
  }
}

const stepAgent = () => command('/step', { auto: true }, 'Step');
const stepManual = (action) => command('/step', { action }, action);
const runToEnd = () => command('/run', {}, 'Run');
const pauseRun = () => command('/pause', {}, 'Pause');
const resetRun = () => command('/reset', {}, 'Reset');

function renderRunHeader() {
  const s = run.status;
  if (!s) return;
  $('#rv-demand').textContent = '“' + s.episode.demand + '”';
  const goals = s.episode.goal_categories.join(', ') + (s.episode.goals_inferred ? ' (inferred)' : '');
  $('#rv-sub').textContent = `${s.episode.house} · goals for scoring: ${goals || '–'} · ` +
    `${s.config.agent}/${s.config.reasoner} · perception ${s.config.perception} · memory ${s.config.memory} · ` +
    `KB ${s.config.kb_use}${s.config.reflection ? '' : ' · no reflection'}` + (s.run_dir ? ' · ' + s.run_dir : '');
  const m = $('#rv-metrics');
  m.textContent = '';
  const metric = (label, value, good) => m.append(el('div', { class: 'metric' + (good ? ' good' : '') }, el('b', {}, value), el('span', {}, label)));
  metric('step', `${s.steps}/${s.episode.max_steps}`);
  metric('NSR', s.metrics.nsr ? '✓' : '✗', s.metrics.nsr);
  metric('SSR', s.metrics.ssr ? '✓' : '✗', s.metrics.ssr);
  metric('SPL', fmt(s.metrics.spl));
  metric('path m', fmt(s.path_length_m));
  metric('shortest m', fmt(s.shortest_length_m));
  metric('goal m', fmt(s.nearest_goal_m));
  const busy = s.busy || run.pending > 0;
  const st = $('#rv-state');
  st.textContent = busy && s.state !== 'running' ? 'deciding…' : s.state + (s.called_done ? ' (Done)' : '');
  st.className = 'state ' + (busy ? 'busy ' : '') + s.state;
  const over = s.state === 'finished';
  $('#btn-step').disabled = over;
  $('#btn-run').disabled = over || s.state === 'running';
  $('#btn-pause').disabled = s.state !== 'running';
  for (const b of $$('.manual')) b.disabled = over;
}

function renderTimeline() {
  const n = run.records.length;
  const range = $('#tl-range');
  range.max = String(Math.max(0, n - 1));
  const strip = $('#tl-strip');
  strip.textContent = '';
  run.records.forEach((rec, i) => {
    const p = rec.action ? rec.process : 'none';
    const cell = el('div', {
      class: 'cell' + (i === run.selected ? ' sel' : '') + (rec.action && !rec.action_success ? ' failed' : ''),
      title: `step ${i}: ${rec.action ? p + ' → ' + rec.action : 'not decided'}`,
      onclick: () => { setFollow(false); selectStep(i); },
    });
    cell.style.background = `var(--p-${p})`;
    strip.append(cell);
  });
}

function setFollow(on) {
  run.follow = on;
  $('#tl-follow').checked = on;
}

function selectStep(n) {
  if (!run.records.length) return;
  run.selected = Math.max(0, Math.min(n, run.records.length - 1));
  if (run.selected < run.records.length - 1 && run.follow) setFollow(false);
  $('#tl-range').value = String(run.selected);
  for (const [i, c] of $$('#tl-strip .cell').entries()) c.classList.toggle('sel', i === run.selected);
  renderStep();
}

function renderStep() {
  const n = run.selected;
  const rec = run.records[n];
  if (!rec) return;
  $('#tl-label').textContent = `step ${n} / ${run.records.length - 1}`;
  loadImage($('#ego-img'), runUrl(`/steps/${n}/${run.overlay}.png`));
  loadImage($('#map-img'), runUrl(`/steps/${n}/topdown.png`));
  $('#map-caption').textContent = `trajectory to step ${n}`;
  $('#ego-caption').textContent = `step ${n} · ${poseText(rec.pose)}` + (rec.last_action_success ? '' : ' · last MoveAhead blocked');
  renderCot();
}

function setOverlay(name) {
  run.overlay = name;
  for (const b of $$('#overlay-toggle button')) b.classList.toggle('on', b.dataset.overlay === name);
  if (run.id && run.records.length) loadImage($('#ego-img'), runUrl(`/steps/${run.selected}/${name}.png`));
}

// ---------------------------------------------------------------------------- [cot]
const processNames = {
  'explore': 'Explore · new plan', 'explore-queued': 'Explore · queued plan', 'exploit': 'Exploit',
  'exploit-kb': 'Exploit · from the KB', 'exploit-queued': 'Exploit · queued', 'reflect': 'Reflect (System II)',
  'reflect-queued': 'Reflect · corrected plan', 'manual': 'Manual', 'baseline': 'Baseline', 'none': 'No decision',
};

function badge(process) {
  const b = el('span', { class: 'badge' }, processNames[process] || process);
  b.style.background = `var(--p-${process})`;
  return b;
}

function block(cls, key, value) {
  if (!value) return null;
  return el('div', { class: 'block ' + cls }, el('div', { class: 'k' }, key), el('div', { class: 'v' }, value));
}

function kbLinks(ids) {
  return ids.map((id) => id > 0
    ? el('a', { class: 'kb-link', onclick: () => { showTab('kb'); kb.open(id); } }, '#' + id)
    : el('span', { class: 'chip', title: 'written in this episode; stored when it ends' }, 'pending ' + -id));
}

function thoughtView(rec) {
  const out = [];
  const t = rec.thought || {};
  out.push(el('div', { class: 'cot-head' },
    el('span', { class: 'step-no' }, 'Step ' + rec.step), badge(rec.process),
    rec.action ? el('span', { class: 'chip ' + (rec.action_success ? 'good' : 'bad') },
      rec.action + (rec.action_success ? '' : ' ✗')) : null));
  if (rec.hindrance) out.push(block('h', 'Hindrance · ' + rec.hindrance.kind, rec.hindrance.detail));
  if (rec.detections && rec.detections.length) {
    const matched = new Set((rec.matched || []).map((m) => m.detection));
    out.push(el('div', {}, el('div', { class: 'section-title' }, `Detections O_a (${rec.detections.length})`),
      rec.detections.map((d, i) => el('span', { class: 'chip' + (matched.has(i) ? ' matched' : ''), title: `${d.pixels} px, bearing ${fmt(d.bearing_deg, 0)}°` },
        `${d.category} ${fmt(d.distance_m, 1)}m ${d.bearing_deg >= 0 ? '+' : ''}${fmt(d.bearing_deg, 0)}°`))));
  }
  const matchParts = [];
  if (rec.attributes && rec.attributes.length) matchParts.push('P: ' + rec.attributes.join(', '));
  if (rec.candidates && rec.candidates.length) matchParts.push('T: ' + rec.candidates.join(', '));
  if (rec.matched && rec.matched.length) matchParts.push('O_m: ' + rec.matched.map((m) => `${m.category} (${fmt(m.score)})`).join(', '));
  if (rec.match_explanation) matchParts.push(rec.match_explanation);
  if (matchParts.length) out.push(block('', 'Demand matching', matchParts.join('\n')));
  out.push(block('d', 'Description (D)', t.description));
  out.push(block('r', 'Reasoning (R)', t.reasoning));
  if (t.decision && t.decision.length) out.push(block('s', 'Decision (S)', t.decision.join(' → ')));
  if (rec.queue && rec.queue.length) out.push(block('', 'Queued plan S_q', rec.queue.join(' → ')));
  if (rec.action_message) out.push(block('', 'Action result', rec.action_message));
  const consulted = rec.kb_consulted || [], written = rec.kb_written || [];
  if (consulted.length || written.length || t.kb_entry) {
    const kbDiv = el('div', {}, el('div', { class: 'section-title' }, 'Knowledge base'));
    if (t.kb_entry) kbDiv.append(el('div', {}, 'decided by ', ...kbLinks([t.kb_entry])));
    if (consulted.length) kbDiv.append(el('div', {}, 'consulted ', ...kbLinks(consulted)));
    if (written.length) kbDiv.append(el('div', {}, 'wrote ', ...kbLinks(written)));
    out.push(kbDiv);
  }
  const tm = rec.timings_ms || {};
  const parts = ['observe', 'perceive', 'match', 'decide', 'act'];
  const total = parts.reduce((a, k) => a + (tm[k] || 0), 0);
  if (total > 0) {
    const bar = el('div', { class: 'timings' }, parts.map((k) => {
      const i = el('i', { class: 't-' + k, title: `${k} ${fmt(tm[k], 1)} ms` });
      i.style.width = (100 * (tm[k] || 0) / total) + '%';
      return i;
    }));
    out.push(el('div', {}, el('div', { class: 'section-title' }, `Timings · ${fmt(total, 1)} ms`), bar,
      el('div', { class: 'timings-legend' }, parts.map((k) => `${k} ${fmt(tm[k], 1)}`).join(' · '))));
  }
  if (t.exchanges && t.exchanges.length) {
    out.push(el('div', {}, el('div', { class: 'section-title' }, 'Exchanges'),
      t.exchanges.map((x) => el('details', { class: 'exchange' },
        el('summary', {}, `${x.role} · ${x.model} · ${fmt(x.latency_ms, 1)} ms${(x.attempts || []).length > 1 ? ` · ${x.attempts.length} attempts` : ''}${x.fallback ? ' · fallback' : ''}${x.error ? ' · ' + x.error : ''}`),
        (x.attempts || []).length ? el('ol', { class: 'attempts' }, x.attempts.map((a) =>
          el('li', { class: a.error ? 'attempt failed' : 'attempt' },
            `${a.status ? 'HTTP ' + a.status : 'no reply'}, ${fmt(a.latency_ms, 1)} ms${a.error ? ': ' + a.error : ''}`))) : null,
        el('div', { class: 'section-title' }, 'prompt'), el('pre', {}, x.prompt),
        el('div', { class: 'section-title' }, 'reply'), el('pre', {}, x.reply)))));
  }
  if (rec.memory_mode || rec.modality)
    out.push(el('div', { class: 'muted' }, [rec.modality, rec.memory_mode && 'memory ' + rec.memory_mode].filter(Boolean).join(' · ')));
  return out;
}

function renderCot() {
  const body = $('#cot-body');
  body.textContent = '';
  const rec = run.records[run.selected];
  if (!run.id || !rec) { body.append(el('p', { class: 'muted' }, 'No step selected.')); return; }
  if (rec.action || rec.process !== 'none' || (rec.thought && rec.thought.reasoning)) {
    body.append(...thoughtView(rec));
    return;
  }
  const over = run.status && run.status.state === 'finished';
  body.append(el('div', { class: 'cot-head' }, el('span', { class: 'step-no' }, 'Step ' + rec.step), badge('none')),
    el('p', { class: 'muted' }, over ? 'The episode is over: this is its final observation.'
      : 'Not decided yet. Press Space for an agent decision, or choose an action by hand (W A D R F X).'));
  const prev = run.records[rec.step - 1];
  if (prev) body.append(el('div', { class: 'prev-decision' }, el('div', { class: 'section-title' }, 'Last decision'), ...thoughtView(prev)));
}

// ---------------------------------------------------------------------------- [kb]
const kb = {
  page: 1,
  limit: 25,
  total: 0,
  entries: [],
  current: null,   // the entry as last read from the server
  creating: false,

  query() {
    const p = new URLSearchParams({ page: this.page, limit: this.limit, order: 'newest' });
    const add = (k, id) => { const v = $(id).value.trim(); if (v) p.set(k, v); };
    add('q', '#kb-q'); add('source', '#kb-source'); add('process', '#kb-process');
    add('category', '#kb-category'); add('tag', '#kb-tag');
    return p.toString();
  },

  async load() {
    const r = await api('GET', '/v1/kb/entries?' + this.query());
    const tbody = $('#kb-table tbody');
    tbody.textContent = '';
    const empty = $('#kb-empty');
    if (!r.ok) {
      empty.hidden = false;
      empty.textContent = errorOf(r);
      $('#kb-page').textContent = '';
      return;
    }
    this.total = r.data.total;
    this.entries = r.data.entries;
    empty.hidden = this.entries.length > 0;
    empty.textContent = 'No entries match.';
    for (const e of this.entries) {
      tbody.append(el('tr', { 'data-id': e.id, class: this.current && this.current.id === e.id ? 'selected' : '', onclick: () => this.open(e.id) },
        el('td', { class: 'num' }, e.id), el('td', {}, e.source), el('td', {}, e.situation.process),
        el('td', {}, (e.situation.target_categories || []).join(', ')),
        el('td', { class: 'clip', title: e.demand }, e.demand), el('td', { class: 'clip' }, e.decision.join(', ')),
        el('td', { class: 'clip', title: e.description }, e.description), el('td', { class: 'num' }, e.revision),
        el('td', {}, ago(e.updated_ms))));
    }
    const pages = Math.max(1, Math.ceil(this.total / this.limit));
    $('#kb-page').textContent = `page ${this.page} of ${pages} · ${this.total} entries`;
    $('#kb-prev').disabled = this.page <= 1;
    $('#kb-next').disabled = this.page >= pages;
  },

  async open(id) {
    const r = await api('GET', '/v1/kb/entries/' + id);
    if (!r.ok) { toast(errorOf(r), true); return; }
    this.creating = false;
    this.fill(r.data);
    $('#kb-conflict').hidden = true;
    this.status('');
    for (const tr of $$('#kb-table tbody tr')) tr.classList.toggle('selected', Number(tr.dataset.id) === id);
  },

  fill(e) {
    this.current = e;
    $('#kb-edit-empty').hidden = true;
    $('#kb-form').hidden = false;
    $('#kb-edit-title').textContent = e.id ? `Entry #${e.id}` : 'New entry';
    $('#kb-f-source').value = e.source || 'user';
    $('#kb-f-demand').value = e.demand || '';
    $('#kb-f-description').value = e.description || '';
    $('#kb-f-reasoning').value = e.reasoning || '';
    $('#kb-f-decision').value = (e.decision || []).join(', ');
    $('#kb-f-tags').value = (e.tags || []).join(', ');
    $('#kb-f-box').value = e.done_box ? e.done_box.join(',') : '';
    $('#kb-f-situation').value = JSON.stringify(e.situation || {}, null, 1);
    $('#kb-f-meta').textContent = e.id
      ? `revision ${e.revision} · created ${new Date(e.created_ms).toISOString().replace('T', ' ').slice(0, 19)} · ` +
        `updated ${ago(e.updated_ms)}` + (e.episode_id ? ` · episode ${e.episode_id} step ${e.step}` : '') +
        (e.frame_path ? ` · frame ${e.frame_path}` : '')
      : 'not stored yet';
    $('#kb-delete').disabled = !e.id;
    $('#kb-reload').disabled = !e.id;
  },

  // The form as entry fields; throws with a message when a field cannot be read.
  draft() {
    const list = (s) => s.split(',').map((x) => x.trim()).filter(Boolean);
    let situation;
    try { situation = JSON.parse($('#kb-f-situation').value); } catch (e) { throw new Error('Situation: not valid JSON (' + e.message + ')'); }
    const box = $('#kb-f-box').value.trim();
    let doneBox = null;
    if (box) {
      doneBox = list(box).map(Number);
      if (doneBox.length !== 4 || doneBox.some((v) => !Number.isInteger(v))) throw new Error('Done box: four whole numbers x0,y0,x1,y1');
    }
    return {
      source: $('#kb-f-source').value,
      demand: $('#kb-f-demand').value,
      description: $('#kb-f-description').value,
      reasoning: $('#kb-f-reasoning').value,
      decision: list($('#kb-f-decision').value),
      tags: list($('#kb-f-tags').value),
      done_box: doneBox,
      situation,
    };
  },

  status(text, kind) {
    const s = $('#kb-status');
    s.textContent = text;
    s.className = 'status' + (kind ? ' ' + kind : '');
  },

  async save(ev) {
    ev.preventDefault();
    let draft;
    try { draft = this.draft(); } catch (e) { this.status(e.message, 'bad'); return; }
    if (this.creating) {
      const r = await api('POST', '/v1/kb/entries', draft);
      if (r.status !== 201) { this.status(errorOf(r), 'bad'); return; }
      this.creating = false;
      this.fill(r.data);
      this.status(`Saved as #${r.data.id}`, 'ok');
      this.load();
      return;
    }
    // A merge patch of the fields that changed, guarded by the revision that was read.
    const patch = {};
    for (const [k, v] of Object.entries(draft))
      if (JSON.stringify(v) !== JSON.stringify(this.current[k] === undefined ? null : this.current[k])) patch[k] = v;
    if (!Object.keys(patch).length) { this.status('Nothing changed.'); return; }
    const r = await api('PATCH', '/v1/kb/entries/' + this.current.id, patch,
      { 'Content-Type': 'application/merge-patch+json', 'If-Match': `"${this.current.revision}"` });
    if (r.status === 200) {
      this.fill(r.data);
      $('#kb-conflict').hidden = true;
      this.status(`Saved · revision ${r.data.revision}`, 'ok');
      this.load();
    } else if (r.status === 412) {
      this.showConflict(patch, r.data.error.current_revision);
    } else {
      this.status(errorOf(r), 'bad');
    }
  },

  // Someone else changed the entry: show what they changed; never overwrite it silently.
  async showConflict(patch, revision) {
    const r = await api('GET', '/v1/kb/entries/' + this.current.id);
    const theirs = r.ok ? r.data : null;
    const banner = $('#kb-conflict');
    banner.textContent = '';
    banner.hidden = false;
    banner.append(el('b', {}, `Not saved: the entry changed since you opened it (now revision ${revision}).`));
    if (theirs) {
      const editable = ['source', 'demand', 'description', 'reasoning', 'decision', 'tags', 'done_box', 'situation'];
      const changed = editable.filter((k) => JSON.stringify(theirs[k]) !== JSON.stringify(this.current[k]));
      const both = changed.filter((k) => k in patch);
      banner.append(el('div', {}, changed.length ? 'They changed: ' + changed.join(', ') : 'Their change left these fields as they were.'),
        el('ul', {}, changed.map((k) => el('li', {}, `${k}: ${JSON.stringify(theirs[k])}`))),
        both.length ? el('div', {}, 'You both changed: ' + both.join(', ')) : null);
    }
    banner.append(el('div', { class: 'form-actions' },
      el('button', { type: 'button', onclick: () => this.open(this.current.id) }, 'Load their version (discard mine)'),
      theirs ? el('button', { type: 'button', onclick: () => this.rebase(theirs, patch) }, 'Put my changes on their version') : null));
    this.status('Conflict', 'bad');
  },

  // Their version in the form with my changed fields on top; saving then needs a new click.
  rebase(theirs, patch) {
    this.fill(theirs);
    const box = (v) => (v ? v.join(',') : '');
    const fields = {
      source: ['#kb-f-source', (v) => v], demand: ['#kb-f-demand', (v) => v],
      description: ['#kb-f-description', (v) => v], reasoning: ['#kb-f-reasoning', (v) => v],
      decision: ['#kb-f-decision', (v) => v.join(', ')], tags: ['#kb-f-tags', (v) => v.join(', ')],
      done_box: ['#kb-f-box', box], situation: ['#kb-f-situation', (v) => JSON.stringify(v, null, 1)],
    };
    for (const [k, v] of Object.entries(patch)) if (fields[k]) $(fields[k][0]).value = fields[k][1](v);
    $('#kb-conflict').hidden = true;
    this.status(`Your changes are on revision ${theirs.revision}: check them and save again.`);
  },

  async remove() {
    if (!this.current || !this.current.id) return;
    if (!confirm(`Delete entry #${this.current.id}?`)) return;
    const r = await api('DELETE', '/v1/kb/entries/' + this.current.id, undefined, { 'If-Match': `"${this.current.revision}"` });
    if (r.status === 204) {
      toast(`Entry #${this.current.id} deleted`);
      this.current = null;
      $('#kb-form').hidden = true;
      $('#kb-edit-empty').hidden = false;
      $('#kb-edit-title').textContent = 'Entry';
      this.load();
    } else if (r.status === 412) {
      this.showConflict({}, r.data.error.current_revision);
    } else {
      this.status(errorOf(r), 'bad');
    }
  },

  create() {
    this.creating = true;
    $('#kb-conflict').hidden = true;
    this.fill({
      source: 'user', demand: '', description: '', reasoning: '', decision: ['MoveAhead'], tags: [],
      situation: { process: 'exploit', target_categories: [], target_bearing_deg: 0, target_distance_m: 1,
        free_ahead_m: [1, 1, 1, 1, 1, 1, 1, 1, 1], obstacle_flag: false, horizon_deg: 0 },
    });
    this.status('');
  },
};

// ---------------------------------------------------------------------------- [evals]
const evals = {
  selected: null,
  timer: null,

  async start(ev) {
    ev.preventDefault();
    const cells = $$('#ev-form .cells input:checked').map((c) => c.value);
    if (!cells.length) { $('#ev-error').textContent = 'Pick at least one cell.'; return; }
    const body = {
      cells,
      episodes_per_cell: Number($('#ev-episodes').value),
      jobs: Number($('#ev-jobs').value),
      seed: Number($('#ev-seed').value),
      max_steps: Number($('#ev-max-steps').value),
      reflection_rounds: Number($('#ev-rounds').value),
      kb: $('#ev-kb').checked,
      agent: {
        agent: $('#ev-agent').value, perception: $('#ev-perception').value, memory: $('#ev-memory').value,
        kb_use: $('#ev-kb-use').value, reflection: $('#ev-reflection').checked,
      },
    };
    if (body.agent.perception === 'learned') body.agent.modality = $('#ev-modality').value;
    if ($('#ev-primitives').checked) body.primitives = true;
    if ($('#ev-label').value.trim()) body.label = $('#ev-label').value.trim();
    $('#ev-error').textContent = '';
    const r = await api('POST', '/v1/evals', body);
    if (r.status !== 202) { $('#ev-error').textContent = errorOf(r); return; }
    this.selected = r.data.id;
    this.refresh();
  },

  async refresh() {
    clearTimeout(this.timer);
    const r = await api('GET', '/v1/evals');
    if (!r.ok) return;
    const tbody = $('#ev-table tbody');
    tbody.textContent = '';
    $('#ev-empty').hidden = r.data.evals.length > 0;
    let running = false;
    for (const e of r.data.evals.slice().reverse()) {
      const p = e.progress;
      running = running || p.state === 'running';
      const bar = el('div', { class: 'bar', title: `${p.done}/${p.total}` }, el('i'));
      bar.firstChild.style.width = (p.total ? 100 * p.done / p.total : 0) + '%';
      tbody.append(el('tr', { class: e.id === this.selected ? 'selected' : '', onclick: () => { this.selected = e.id; this.refresh(); } },
        el('td', { class: 'mono' }, e.id), el('td', {}, e.label),
        el('td', {}, p.state + (p.phase && p.state === 'running' ? ` (${p.phase})` : '') + (p.error ? ' · ' + p.error : '')),
        el('td', {}, bar, el('div', { class: 'muted' }, `${p.done}/${p.total}` + (p.rounds > 1 ? ` · round ${p.round}/${p.rounds}` : ''))),
        el('td', { class: 'num' }, fmt(p.episodes_per_s) + '/s'), el('td', { class: 'num' }, p.state === 'running' ? fmt(p.eta_s, 0) + ' s' : '–'),
        el('td', { class: 'num' }, pct(p.nsr)), el('td', { class: 'num' }, pct(p.spl)), el('td', { class: 'num' }, pct(p.ssr)),
        el('td', {}, p.state === 'running' ? el('button', { class: 'danger', onclick: (ev) => { ev.stopPropagation(); this.cancel(e.id); } }, 'Cancel') : '')));
    }
    if (this.selected) await this.showResults(this.selected);
    if (running && currentTab === 'evals') this.timer = setTimeout(() => this.refresh(), 1000);
  },

  async cancel(id) {
    const r = await api('POST', `/v1/evals/${encodeURIComponent(id)}/cancel`);
    if (!r.ok) toast(errorOf(r), true);
    this.refresh();
  },

  async showResults(id) {
    const r = await api('GET', `/v1/evals/${encodeURIComponent(id)}/results`);
    const box = $('#ev-detail');
    if (!r.ok) { box.hidden = true; return; }
    box.hidden = false;
    const s = r.data.summary;
    $('#ev-detail-title').textContent = `Results · ${s.label} · ${s.episodes}/${s.total_episodes} episodes · ${s.state}`;
    $('#ev-detail-error').textContent = r.data.progress.error || '';
    const cells = $('#ev-cells tbody');
    cells.textContent = '';
    const row = (name, b) => el('tr', {}, el('td', {}, name), el('td', { class: 'num' }, b.episodes),
      el('td', { class: 'num', title: b.nsr_ci ? `95% ${pct(b.nsr_ci[0])}–${pct(b.nsr_ci[1])}` : '' }, pct(b.nsr)),
      el('td', { class: 'num' }, pct(b.spl)), el('td', { class: 'num' }, pct(b.ssr)),
      el('td', { class: 'num' }, fmt(b.mean_steps, 1)),
      el('td', {}, Object.entries(b.failures || {}).map(([k, v]) => `${k} ${v}`).join(', ')));
    for (const [name, b] of Object.entries(s.cells || {})) cells.append(row(name, b));
    if (s.overall && s.overall.episodes) cells.append(row('overall', s.overall));
    const eps = $('#ev-episodes-table tbody');
    eps.textContent = '';
    for (const e of r.data.results) {
      const ep = e.episode || {};
      eps.append(el('tr', {}, el('td', { class: 'num' }, e.index), el('td', {}, e.cell), el('td', { class: 'num' }, e.round),
        el('td', {}, ep.house), el('td', { class: 'clip', title: ep.demand }, ep.demand), el('td', {}, ep.category),
        el('td', { class: 'outcome-' + e.outcome }, e.outcome), el('td', { class: 'num' }, e.steps),
        el('td', { class: 'num' }, fmt(e.spl)), el('td', {}, e.ssr ? '✓' : ''), el('td', {}, e.failure)));
    }
  },
};

// ---------------------------------------------------------------------------- [keys]
function onKey(ev) {
  const t = ev.target;
  if (t instanceof HTMLInputElement || t instanceof HTMLTextAreaElement || t instanceof HTMLSelectElement) return;
  if (ev.ctrlKey || ev.metaKey || ev.altKey) return;
  if (ev.key === '?') { $('#help').hidden = !$('#help').hidden; return; }
  if (ev.key === 'Escape') { $('#help').hidden = true; return; }
  if (currentTab !== 'runs' || !run.id) return;
  const manual = { w: 'MoveAhead', a: 'RotateLeft', d: 'RotateRight', r: 'LookUp', f: 'LookDown', x: 'Done' };
  const overlays = { 1: 'rgb', 2: 'depth', 3: 'ids', 4: 'detections', 5: 'truth' };
  const k = ev.key;
  let handled = true;
  if (k === ' ' || k === 'n') stepAgent();
  else if (k === 'g') runToEnd();
  else if (k === 'p') pauseRun();
  else if (k === 'R') resetRun();
  else if (manual[k]) stepManual(manual[k]);
  else if (overlays[k]) setOverlay(overlays[k]);
  else if (k === 'ArrowLeft') { setFollow(false); selectStep(run.selected - 1); }
  else if (k === 'ArrowRight') selectStep(run.selected + 1);
  else if (k === 'Home') { setFollow(false); selectStep(0); }
  else if (k === 'End') { setFollow(true); selectStep(run.records.length - 1); }
  else handled = false;
  if (handled) ev.preventDefault();
}

// ---------------------------------------------------------------------------- start
function init() {
  for (const b of $$('.tab')) b.addEventListener('click', () => showTab(b.dataset.tab));
  $('#new-run').addEventListener('submit', createRun);
  $('#nr-house-kind').addEventListener('change', () => {
    const seed = $('#nr-house-kind').value === 'seed';
    $('#nr-house-label').textContent = seed ? 'Seed' : 'Reference';
    $('#nr-house').value = seed ? '1' : 'gen:1';
  });
  $('#btn-step').addEventListener('click', stepAgent);
  $('#btn-run').addEventListener('click', runToEnd);
  $('#btn-pause').addEventListener('click', pauseRun);
  $('#btn-reset').addEventListener('click', resetRun);
  for (const b of $$('.manual')) b.addEventListener('click', () => stepManual(b.dataset.action));
  for (const b of $$('#overlay-toggle button')) b.addEventListener('click', () => setOverlay(b.dataset.overlay));
  $('#tl-range').addEventListener('input', (e) => { setFollow(false); selectStep(Number(e.target.value)); });
  $('#tl-prev').addEventListener('click', () => { setFollow(false); selectStep(run.selected - 1); });
  $('#tl-next').addEventListener('click', () => selectStep(run.selected + 1));
  $('#tl-first').addEventListener('click', () => { setFollow(false); selectStep(0); });
  $('#tl-last').addEventListener('click', () => { setFollow(true); selectStep(run.records.length - 1); });
  $('#tl-follow').addEventListener('change', (e) => { run.follow = e.target.checked; if (run.follow) selectStep(run.records.length - 1); });

  $('#kb-search').addEventListener('submit', (e) => { e.preventDefault(); kb.page = 1; kb.load(); });
  $('#kb-prev').addEventListener('click', () => { kb.page = Math.max(1, kb.page - 1); kb.load(); });
  $('#kb-next').addEventListener('click', () => { kb.page += 1; kb.load(); });
  $('#kb-new').addEventListener('click', () => kb.create());
  $('#kb-form').addEventListener('submit', (e) => kb.save(e));
  $('#kb-reload').addEventListener('click', () => kb.current && kb.current.id && kb.open(kb.current.id));
  $('#kb-delete').addEventListener('click', () => kb.remove());

  $('#ev-form').addEventListener('submit', (e) => evals.start(e));

  $('#help-button').addEventListener('click', () => { $('#help').hidden = false; });
  $('#help-close').addEventListener('click', () => { $('#help').hidden = true; });
  $('#token-button').addEventListener('click', askToken);
  $('#token-cancel').addEventListener('click', () => { $('#token-modal').hidden = true; });
  $('#token-form').addEventListener('submit', (e) => {
    e.preventDefault();
    auth.token = $('#token-input').value.trim();
    localStorage.setItem('cogddn.token', auth.token);
    $('#token-modal').hidden = true;
    refreshHealth();
    refreshRunList();
  });
  document.addEventListener('keydown', onKey);

  refreshHealth();
  setInterval(refreshHealth, 5000);
  refreshRunList();
  setInterval(refreshRunList, 4000);
}

init();

// The semcell operator page. The server owns the state machine (idle, surveying, ready,
// reconstructing, error); the page polls GET /api/state and enables only what the state
// allows. Results are fetched once per finished job.

import { api, startJob } from './api.js';
import { renderDetections, renderMasks } from './tabs/images.js';
import { renderView3d, canvasStats } from './tabs/view3d.js';
import { setupOntology, renderOntology } from './tabs/ontology.js';
import { renderFind } from './tabs/find.js';
import { renderLive, liveStats } from './tabs/live.js';

const $ = (id) => document.getElementById(id);
const UPLOAD = '__upload__';

const app = {
  cell: null,
  state: null,
  labels: null,
  ontology: [],
  frames: [],
  results: { survey: null, online: null },
  version: 0,
  seenFinished: -1,
  tab: 'detections',
  view: { detections: null, masks: null },
  pendingFind: null,

  render() {
    renderState(this);
    renderDetections(this);
    renderMasks(this);
    renderOntology(this);
    renderFind(this);
    renderView3d(this, this.tab === 'view3d').catch((e) => this.error(e));
  },

  async guard(f) {
    try {
      await f();
    } catch (e) {
      this.error(e);
    }
  },

  error(e) {
    const m = $('message');
    m.className = 'message';
    m.textContent = e.message || String(e);
    m.hidden = false;
  },

  info(text) {
    const m = $('message');
    m.className = 'message info';
    m.textContent = text;
    m.hidden = false;
  },

  async find(object) {
    this.pendingFind = object;
    await this.run('reconstruct', object);
  },

  async run(kind, object) {
    await this.guard(async () => {
      $('message').hidden = true;
      this.state = await startJob(kind, selectedFrame(), object);
      renderState(this);
      poll();
    });
  },
};

function selectedFrame() {
  const sel = $('frame');
  if (sel.value === UPLOAD) {
    const color = $('upload-color').files[0];
    const depth = $('upload-depth').files[0];
    if (!color || !depth) throw new Error('Choose a colour PNG and a 16-bit depth PNG to upload.');
    return { upload: { color, depth, depthScale: Number($('upload-scale').value) || null } };
  }
  const option = app.frames[Number(sel.value)];
  return { ref: option ? option.frame : { kind: 'current' } };
}

function renderState(a) {
  const s = a.state;
  if (!s) return;
  const phase = $('phase');
  phase.textContent = s.phase;
  phase.dataset.phase = s.phase;
  const running = s.job && s.job.running;
  const fraction = s.job ? s.job.progress.fraction : 0;
  $('progress-fill').parentElement.dataset.running = String(!!running);
  $('progress-fill').style.width = `${Math.round((running || s.phase === 'ready' ? fraction : 0) * 100)}%`;
  $('stage').textContent = running
    ? `${s.job.kind === 'survey' ? 'Survey' : 'Reconstruction'}${s.job.object ? ` of ${s.job.object}` : ''}: ${s.job.progress.stage} (${Math.round(fraction * 100)} %)`
    : s.phase === 'error'
      ? 'last job failed'
      : s.survey_available
        ? 'survey available'
        : 'no survey yet';
  $('survey').disabled = !s.can_survey;
  $('reconstruct').disabled = !s.can_reconstruct;
  for (const b of document.querySelectorAll('#find-buttons button')) b.disabled = !s.can_reconstruct;
  if (s.phase === 'error' && s.message) a.error(`The last job failed: ${s.message}`);
}

async function refreshResults() {
  const s = app.state;
  const [survey, online] = await Promise.all([
    s.survey_available ? api('/api/results/survey').catch(() => null) : null,
    s.online_available ? api('/api/results/online').catch(() => null) : null,
  ]);
  app.results = { survey, online };
  app.version += 1;
  // Show the result of the job that just finished.
  if (s.job && !s.job.running) {
    const kind = s.job.kind === 'survey' ? 'survey' : 'online';
    app.view = { detections: kind, masks: kind };
  }
}

let timer = null;
async function poll() {
  clearTimeout(timer);
  try {
    app.state = await api('/api/state');
    if (app.state.jobs_finished !== app.seenFinished) {
      const first = app.seenFinished < 0;
      app.seenFinished = app.state.jobs_finished;
      await refreshResults();
      if (!first && app.pendingFind && app.state.phase !== 'error') {
        selectTab('find');
      }
      if (!app.state.job || !app.state.job.running) app.pendingFind = null;
      app.render();
    } else {
      renderState(app);
    }
  } catch (e) {
    app.error(new Error(`Server unreachable: ${e.message}`));
  }
  timer = setTimeout(poll, app.state && app.state.job && app.state.job.running ? 250 : 1500);
}

function selectTab(name) {
  app.tab = name;
  for (const b of document.querySelectorAll('.tabs button')) b.setAttribute('aria-selected', String(b.dataset.tab === name));
  for (const s of document.querySelectorAll('.tab')) s.hidden = s.id !== `tab-${name}`;
  if (name === 'view3d') renderView3d(app, true).catch((e) => app.error(e));
  renderLive(app, name === 'live').catch((e) => app.error(e));
}

// What the cell runs on (perception and data), and why, under the bar.
function renderAbout(info) {
  const el = $('about');
  el.replaceChildren();
  const item = (label, text, cls) => {
    const span = document.createElement('span');
    if (cls) span.className = cls;
    const b = document.createElement('strong');
    b.textContent = `${label}: `;
    span.append(b, document.createTextNode(text));
    el.append(span);
  };
  item('Perception', info.perception);
  item('Frames', info.data);
  if (info.note) item('Note', info.note, 'note');
}

function setupFrames() {
  const sel = $('frame');
  sel.replaceChildren();
  app.frames.forEach((f, i) => {
    const o = document.createElement('option');
    o.value = String(i);
    o.textContent = f.title;
    sel.append(o);
  });
  const up = document.createElement('option');
  up.value = UPLOAD;
  up.textContent = 'Upload RGB-D PNGs…';
  sel.append(up);
  sel.onchange = () => ($('upload').hidden = sel.value !== UPLOAD);
}

async function init() {
  for (const b of document.querySelectorAll('.tabs button')) b.onclick = () => selectTab(b.dataset.tab);
  $('survey').onclick = () => app.run('survey');
  $('reconstruct').onclick = () => app.run('reconstruct');
  setupOntology(app);
  await app.guard(async () => {
    const [cell, labels, frames, ontology] = await Promise.all([api('/api/cell'), api('/api/labels'), api('/api/frames'), api('/api/ontology')]);
    app.cell = cell;
    renderAbout(cell);
    app.labels = labels;
    app.frames = frames;
    app.ontology = ontology.ontologies;
    setupFrames();
  });
  await poll();
}

window.semcell = { app, canvasStats, liveStats, selectTab };
init();

// The Find tab: one button per dynamic object named in the ontology; pressing one runs an
// online reconstruction for it; the answer says where, on what and for which task.

import { resultUrl } from '../api.js';

const fmt = (v) => v.map((x) => x.toFixed(3)).join(', ');

export function renderFind(app) {
  const box = document.getElementById('find-buttons');
  box.replaceChildren();
  for (const r of app.ontology) {
    const b = document.createElement('button');
    b.className = 'primary';
    b.dataset.object = r.dynamic;
    b.disabled = !(app.state && app.state.can_reconstruct);
    b.append(document.createTextNode(`Find ${r.dynamic}`));
    const t = document.createElement('span');
    t.className = 'task';
    t.textContent = `on ${r.static} · ${r.task}`;
    b.append(t);
    b.onclick = () => app.find(r.dynamic);
    box.append(b);
  }
  if (app.ontology.length === 0) {
    box.textContent = 'The ontology is empty: add a relation in the Ontology tab first.';
  }
  const answers = document.getElementById('answers');
  answers.replaceChildren();
  const online = app.results.online;
  const img = document.getElementById('find-img');
  if (!online) {
    img.removeAttribute('src');
    return;
  }
  img.src = resultUrl('online', 'detections.png', app.version);
  for (const a of online.answers) answers.append(answerCard(a));
}

function answerCard(a) {
  const card = document.createElement('article');
  card.className = a.found ? 'answer' : 'answer missing';
  card.dataset.object = a.object;
  const h = document.createElement('h3');
  h.textContent = a.found ? `${a.object}: found` : `${a.object}: not found`;
  const where = document.createElement('div');
  where.className = 'where';
  where.textContent = a.summary;
  const dl = document.createElement('dl');
  const rows = [
    ['on', a.on || '—'],
    ['task', a.task || '—'],
    ['centroid', a.centroid_m ? `(${fmt(a.centroid_m)}) m` : '—'],
    ['3D box', a.aabb_m ? `(${fmt(a.aabb_m.min)}) – (${fmt(a.aabb_m.max)}) m` : '—'],
    ['score', a.score != null ? a.score.toFixed(2) : '—'],
    ['searched', a.searched.length ? a.searched.join(', ') : 'nothing (no such static object in the survey)'],
  ];
  for (const [k, v] of rows) {
    const dt = document.createElement('dt');
    dt.textContent = k;
    const dd = document.createElement('dd');
    dd.textContent = v;
    dd.dataset.field = k;
    dl.append(dt, dd);
  }
  card.append(h, where, dl);
  return card;
}

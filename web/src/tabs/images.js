// The Detections and Masks tabs: the overlay PNGs of the last survey or online result,
// the table of detections and the class legend.

import { resultUrl } from '../api.js';

const rgb = (c) => `rgb(${c[0]}, ${c[1]}, ${c[2]})`;

// Segmented control choosing between the survey and the online result.
function sourceSwitch(el, app, key) {
  el.replaceChildren();
  for (const kind of ['survey', 'online']) {
    if (!app.results[kind]) continue;
    const b = document.createElement('button');
    b.textContent = kind === 'survey' ? 'Survey (static)' : 'Online (merged)';
    b.setAttribute('aria-pressed', String(app.view[key] === kind));
    b.onclick = () => {
      app.view[key] = kind;
      app.render();
    };
    el.append(b);
  }
}

function pick(app, key) {
  const want = app.view[key];
  if (want && app.results[want]) return want;
  app.view[key] = app.results.online ? 'online' : app.results.survey ? 'survey' : null;
  return app.view[key];
}

function detectionsOf(result, kind) {
  if (kind === 'online') return result.detections;
  return result.objects.map((o) => ({ ...o, kind: 'static' }));
}

export function renderDetections(app) {
  const kind = pick(app, 'detections');
  sourceSwitch(document.getElementById('det-source'), app, 'detections');
  const img = document.getElementById('det-img');
  const caption = document.getElementById('det-caption');
  const rows = document.getElementById('det-rows');
  rows.replaceChildren();
  if (!kind) {
    img.removeAttribute('src');
    return;
  }
  const r = app.results[kind];
  img.src = resultUrl(kind, 'detections.png', app.version);
  const dets = detectionsOf(r, kind);
  caption.className = '';
  caption.textContent = `${kind === 'survey' ? 'Survey' : 'Online'} of ${r.frame.name} (${r.frame.width}×${r.frame.height}): ${dets.length} detection${dets.length === 1 ? '' : 's'}`;
  for (const d of dets) {
    const tr = document.createElement('tr');
    const b = d.bbox;
    tr.innerHTML = `<td></td><td><span class="tag ${d.kind}">${d.kind}</span></td><td>${d.score.toFixed(2)}</td><td>${[b.x0, b.y0, b.x1, b.y1].map((v) => v.toFixed(0)).join(', ')}</td>`;
    tr.firstChild.textContent = d.label;
    rows.append(tr);
  }
}

export function legendItems(el, classes, what) {
  el.replaceChildren();
  for (const c of classes || []) {
    const li = document.createElement('li');
    const sw = document.createElement('span');
    sw.className = 'swatch';
    sw.style.background = rgb(c.color);
    const count = document.createElement('span');
    count.className = 'count';
    count.textContent = what === 'leaves' ? `${c.leaves} voxels` : `${c.points} pts`;
    li.append(sw, document.createTextNode(c.name), count);
    el.append(li);
  }
}

export function renderMasks(app) {
  const kind = pick(app, 'masks');
  sourceSwitch(document.getElementById('mask-source'), app, 'masks');
  const img = document.getElementById('mask-img');
  const caption = document.getElementById('mask-caption');
  const legend = document.getElementById('mask-legend');
  if (!kind) {
    img.removeAttribute('src');
    legend.replaceChildren();
    return;
  }
  const r = app.results[kind];
  img.src = resultUrl(kind, 'masks.png', app.version);
  caption.className = '';
  caption.textContent = `Label overlay of ${r.frame.name}: ${kind === 'survey' ? 'static objects' : 'static and found dynamic objects merged'}`;
  legendItems(legend, r.scene && r.scene.classes, 'points');
}

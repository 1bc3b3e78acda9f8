// The Ontology tab: pick a dynamic object, a static object and a task from the models'
// labels; set (replace or append) or remove; the table of relations.

import { api, sendJson } from '../api.js';

function fill(select, names, keep) {
  const current = keep ? select.value : '';
  select.replaceChildren();
  for (const n of names) {
    const o = document.createElement('option');
    o.value = n;
    o.textContent = n;
    select.append(o);
  }
  if (current && names.includes(current)) select.value = current;
}

export function setupOntology(app) {
  const form = document.getElementById('ont-form');
  const dyn = document.getElementById('ont-dynamic');
  const stat = document.getElementById('ont-static');
  const task = document.getElementById('ont-task');
  dyn.addEventListener('change', () => {
    // Editing an existing relation starts from its current values.
    const r = app.ontology.find((x) => x.dynamic === dyn.value);
    if (r) {
      stat.value = r.static;
      task.value = r.task;
    }
  });
  form.addEventListener('submit', async (e) => {
    e.preventDefault();
    await app.guard(async () => {
      const body = { dynamic: dyn.value, static: stat.value, task: task.value };
      app.ontology = (await sendJson('/api/ontology', 'PUT', body)).ontologies;
      app.info(`Set: ${body.dynamic} lives on ${body.static}, for ${body.task.trim()}.`);
      app.render();
    });
  });
  document.getElementById('ont-remove').addEventListener('click', () => remove(app, dyn.value));
}

async function remove(app, dynamic) {
  await app.guard(async () => {
    app.ontology = (await api(`/api/ontology/${encodeURIComponent(dynamic)}`, { method: 'DELETE' })).ontologies;
    app.info(`Removed the relation of ${dynamic}.`);
    app.render();
  });
}

export function renderOntology(app) {
  const labels = app.labels || { static_objects: [], dynamic_objects: [] };
  fill(document.getElementById('ont-dynamic'), labels.dynamic_objects, true);
  fill(document.getElementById('ont-static'), labels.static_objects, true);
  const tasks = document.getElementById('ont-tasks');
  tasks.replaceChildren();
  for (const t of new Set(app.ontology.map((r) => r.task))) {
    const o = document.createElement('option');
    o.value = t;
    tasks.append(o);
  }
  const rows = document.getElementById('ont-rows');
  rows.replaceChildren();
  for (const r of app.ontology) {
    const tr = document.createElement('tr');
    for (const v of [r.dynamic, r.static, r.task]) {
      const td = document.createElement('td');
      td.textContent = v;
      tr.append(td);
    }
    const td = document.createElement('td');
    const b = document.createElement('button');
    b.textContent = 'Remove';
    b.onclick = () => remove(app, r.dynamic);
    td.append(b);
    tr.append(td);
    rows.append(tr);
  }
  document.getElementById('ont-empty').hidden = app.ontology.length > 0;
}

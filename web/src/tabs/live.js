// The live map tab: what `semcell live` saved in the cell (GET /api/live), polled every
// 2 s while the tab is shown, so the page follows a running `semcell live` as it writes
// the map every N frames. A table of the instances (class, state, last seen, where) and
// a 3D view of the occupied leaves coloured by class with each live instance's
// oriented box.
//
// Coordinate system: the map's world frame (z up, metres). The scene group is turned
// -90 degrees about x, so world z is up on screen.

import * as THREE from 'three';
import { api } from '../api.js';
import { createView, classColors, voxelMesh, canvasStats } from './view3d.js';

const $ = (id) => document.getElementById(id);
let view = null;
let shown = null; // version on screen
let timer = null;

export function liveStats() {
  return canvasStats(view);
}

export async function renderLive(app, visible) {
  clearTimeout(timer);
  if (!visible) return;
  const live = await api('/api/live');
  $('live-empty').hidden = live.available;
  $('live-summary').textContent = live.available
    ? `${live.frames} frames fused · ${live.instances.length} instances · ${live.occupied_leaves} occupied leaves of ${live.leaves} · ${(live.resolution_m * 100).toFixed(1)} cm leaves`
    : '';
  if (live.available && live.version !== shown) {
    shown = live.version;
    renderTable(live);
    await renderScene(live);
  }
  if (!live.available) $('live-rows').replaceChildren();
  window.dispatchEvent(new Event('semcell:live-ready'));
  timer = setTimeout(() => renderLive(app, app.tab === 'live').catch((e) => app.error(e)), 2000);
}

function fmt(v) {
  return `(${[v[0], v[1], v[2]].map((x) => x.toFixed(3)).join(', ')})`;
}

function renderTable(live) {
  const rows = $('live-rows');
  rows.replaceChildren();
  const colors = new Map(live.classes.map((c) => [c.name, c.color]));
  for (const i of live.instances) {
    const tr = document.createElement('tr');
    tr.dataset.state = i.state;
    const cells = [
      String(i.id),
      i.class,
      i.state + (i.moved_from_world ? ` from ${fmt(i.moved_from_world)}` : ''),
      `frame ${i.last_seen_frame}${i.last_seen_s != null ? ` (t = ${i.last_seen_s.toFixed(2)} s)` : ''}`,
      String(i.observations),
      fmt(i.centroid_world),
      i.extent_m.map((x) => (x * 100).toFixed(1)).join(' × ') + ' cm',
    ];
    cells.forEach((text, k) => {
      const td = document.createElement('td');
      if (k === 1) {
        const sw = document.createElement('span');
        sw.className = 'swatch';
        const c = colors.get(i.class) || [128, 128, 128];
        sw.style.background = `rgb(${c[0]}, ${c[1]}, ${c[2]})`;
        td.append(sw);
      }
      td.append(document.createTextNode(text));
      tr.append(td);
    });
    rows.append(tr);
  }
}

async function renderScene(live) {
  if (!view) {
    view = createView($('viewer-live'));
    view.group.rotation.x = -Math.PI / 2;
  }
  for (const obj of [...view.group.children]) {
    if (obj === view.marker) continue;
    view.group.remove(obj);
    if (obj.geometry) obj.geometry.dispose();
  }
  const colors = classColors(live.classes);
  const bin = await api(live.leaves_url);
  const voxels = voxelMesh(bin, colors);
  if (voxels) view.group.add(voxels);
  const byName = new Map(live.classes.map((c) => [c.name, colors.get(c.id)]));
  for (const i of live.instances) {
    if (i.state === 'absent') continue;
    const b = i.oriented_box;
    const h = b.half_extent;
    const box = new THREE.LineSegments(
      new THREE.EdgesGeometry(new THREE.BoxGeometry(2 * h[0], 2 * h[1], 2 * h[2])),
      new THREE.LineBasicMaterial({ color: byName.get(i.class) || 0xffffff }),
    );
    box.position.set(b.center_world[0], b.center_world[1], b.center_world[2]);
    box.rotation.z = b.yaw;
    view.group.add(box);
  }
  // Frame the occupied leaves: look at their centre from above and to the side.
  const bounds = new THREE.Box3().setFromObject(view.group);
  const centre = bounds.getCenter(new THREE.Vector3());
  const radius = Math.max(bounds.getSize(new THREE.Vector3()).length() / 2, 0.2);
  view.controls.target.copy(centre);
  view.camera.position.set(centre.x + radius * 0.9, centre.y + radius * 1.1, centre.z + radius * 0.9);
  view.camera.near = radius / 500;
  view.camera.far = radius * 20;
  view.camera.updateProjectionMatrix();
  view.controls.update();
  view.dirty = true;
}

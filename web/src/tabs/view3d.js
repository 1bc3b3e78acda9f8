// The 3D reconstruction tab: the semantic point cloud (binary PLY) and the octree leaves
// (packed records) of the last result, orbit controls, a class legend, and picking: a
// click on a point shows its class and camera-frame coordinates.
//
// Coordinate system: the API's camera frame (x right, y down, z forward, metres). The
// scene group is turned 180 degrees about x, so y is up on screen and the camera looks
// down -z as three.js expects; picked coordinates are reported in the camera frame.

import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { PLYLoader } from 'three/addons/loaders/PLYLoader.js';
import { api, resultUrl } from '../api.js';
import { legendItems } from './images.js';

const BACKGROUND = 0x1b2530;
const RECORD_BYTES = 20; // f32 x, y, z, size; u16 label; u16 zero

let view = null;

export function createView(container) {
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(BACKGROUND);
  container.append(renderer.domElement);
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(55, 1, 0.01, 100);
  camera.position.set(0, 0, 0.5);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.enableDamping = true;
  const group = new THREE.Group();
  group.rotation.x = Math.PI;
  scene.add(group);
  scene.add(new THREE.AmbientLight(0xffffff, 0.9));
  const marker = new THREE.Mesh(new THREE.SphereGeometry(1, 16, 12), new THREE.MeshBasicMaterial({ color: 0xffffff }));
  marker.visible = false;
  group.add(marker);
  // `dirty`: something changed since the last frame. Frames are drawn only then (or while
  // the orbit controls move), so an idle view costs nothing on a tablet or in a test.
  const v = { renderer, scene, camera, controls, group, marker, container, points: null, voxels: null, loaded: null, layers: { points: true, voxels: true }, dirty: true };
  const resize = () => {
    const w = container.clientWidth || 1;
    const h = container.clientHeight || 1;
    renderer.setSize(w, h, false);
    renderer.domElement.style.width = '100%';
    renderer.domElement.style.height = '100%';
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    v.dirty = true;
  };
  new ResizeObserver(resize).observe(container);
  resize();
  let down = null;
  renderer.domElement.addEventListener('pointerdown', (e) => (down = [e.clientX, e.clientY]));
  renderer.domElement.addEventListener('pointerup', (e) => {
    if (down && Math.hypot(e.clientX - down[0], e.clientY - down[1]) < 5) pick(v, e);
  });
  controls.addEventListener('change', () => (v.dirty = true));
  const loop = () => {
    controls.update();
    if (v.dirty) {
      v.dirty = false;
      renderer.render(scene, camera);
    }
    requestAnimationFrame(loop);
  };
  loop();
  return v;
}

function pick(v, e) {
  if (!v.points) return;
  const rect = v.renderer.domElement.getBoundingClientRect();
  const ndc = new THREE.Vector2(((e.clientX - rect.left) / rect.width) * 2 - 1, -((e.clientY - rect.top) / rect.height) * 2 + 1);
  const ray = new THREE.Raycaster();
  ray.params.Points.threshold = v.pointSize * 1.5;
  ray.setFromCamera(ndc, v.camera);
  const hit = ray.intersectObject(v.points)[0];
  const out = document.getElementById('v3d-pick');
  v.dirty = true;
  if (!hit) {
    out.textContent = 'No point there. Click on a point to see its label and coordinates.';
    v.marker.visible = false;
    return;
  }
  const geo = v.points.geometry;
  const i = hit.index;
  const p = [0, 1, 2].map((k) => geo.attributes.position.array[3 * i + k]);
  const id = geo.attributes.label ? geo.attributes.label.array[i] : 0;
  const name = v.classNames.get(id) || 'unlabelled';
  v.marker.position.set(p[0], p[1], p[2]);
  v.marker.scale.setScalar(v.pointSize * 1.2);
  v.marker.visible = true;
  out.replaceChildren();
  const strong = document.createElement('strong');
  strong.textContent = name;
  out.append(strong, document.createTextNode(` at (${p.map((x) => x.toFixed(3)).join(', ')}) m, camera frame`));
  out.dataset.label = name;
}

function setLayers(v) {
  v.dirty = true;
  if (v.points) v.points.visible = v.layers.points;
  if (v.voxels) v.voxels.visible = v.layers.voxels;
  const el = document.getElementById('v3d-layers');
  el.replaceChildren();
  for (const [key, title] of [['points', 'Points'], ['voxels', 'Voxels']]) {
    const b = document.createElement('button');
    b.textContent = title;
    b.setAttribute('aria-pressed', String(v.layers[key]));
    b.onclick = () => {
      v.layers[key] = !v.layers[key];
      setLayers(v);
    };
    el.append(b);
  }
}

export function classColors(classes) {
  const colors = new Map();
  for (const c of classes) colors.set(c.id, new THREE.Color().setRGB(c.color[0] / 255, c.color[1] / 255, c.color[2] / 255, THREE.SRGBColorSpace));
  return colors;
}

async function load(v, kind, version, summary) {
  const key = `${kind}:${version}`;
  if (v.loaded === key) return;
  v.loaded = key;
  for (const obj of [v.points, v.voxels]) {
    if (obj) {
      v.group.remove(obj);
      obj.geometry.dispose();
    }
  }
  const [ply, bin] = await Promise.all([api(resultUrl(kind, 'cloud.ply', version)), api(resultUrl(kind, 'octree.bin', version))]);
  const colors = classColors(summary.classes);
  v.classNames = new Map(summary.classes.map((c) => [c.id, c.name]));
  const loader = new PLYLoader();
  loader.setCustomPropertyNameMapping({ label: ['label'] });
  const geo = loader.parse(ply);
  // Labelled points take their class colour; unlabelled ones keep a dimmed camera colour.
  // PLYLoader stores colours as normalised bytes in linear space (0..255).
  const col = geo.attributes.color.array;
  const scale = col instanceof Float32Array ? 1 : 255;
  const labels = geo.attributes.label ? geo.attributes.label.array : [];
  for (let i = 0; i < labels.length; i++) {
    const c = colors.get(labels[i]);
    if (c) {
      col[3 * i] = Math.round(c.r * scale);
      col[3 * i + 1] = Math.round(c.g * scale);
      col[3 * i + 2] = Math.round(c.b * scale);
    } else {
      for (let k = 0; k < 3; k++) col[3 * i + k] *= 0.55;
    }
  }
  geo.computeBoundingSphere();
  const radius = geo.boundingSphere.radius || 1;
  v.pointSize = pointSpacing(geo.attributes.position.array) * 1.8 || radius / 200;
  v.points = new THREE.Points(geo, new THREE.PointsMaterial({ size: v.pointSize, vertexColors: true }));
  v.group.add(v.points);
  v.voxels = voxelMesh(bin, colors);
  if (v.voxels) v.group.add(v.voxels);
  // Look from the camera's own position (the origin) at the cloud's centre.
  const centre = geo.boundingSphere.center.clone().applyMatrix4(new THREE.Matrix4().makeRotationX(Math.PI));
  v.controls.target.copy(centre);
  v.camera.position.set(radius * 0.25, radius * 0.35, radius * 0.3);
  v.camera.near = radius / 500;
  v.camera.far = radius * 20;
  v.camera.updateProjectionMatrix();
  v.controls.update();
  setLayers(v);
}

// Median distance between consecutive points: the clouds come row by row from depth
// images, so neighbours in the array are mostly neighbours in space.
function pointSpacing(pos) {
  const n = pos.length / 3;
  const step = Math.max(1, Math.floor(n / 2000));
  const d = [];
  for (let i = 0; i + 1 < n; i += step) {
    const dx = pos[3 * i + 3] - pos[3 * i];
    const dy = pos[3 * i + 4] - pos[3 * i + 1];
    const dz = pos[3 * i + 5] - pos[3 * i + 2];
    d.push(Math.sqrt(dx * dx + dy * dy + dz * dz));
  }
  d.sort((a, b) => a - b);
  return d.length ? d[Math.floor(d.length / 2)] : 0;
}

export function voxelMesh(buffer, colors) {
  const n = Math.floor(buffer.byteLength / RECORD_BYTES);
  if (n === 0) return null;
  const dv = new DataView(buffer);
  const mesh = new THREE.InstancedMesh(
    new THREE.BoxGeometry(1, 1, 1),
    new THREE.MeshBasicMaterial({ transparent: true, opacity: 0.22, depthWrite: false }),
    n,
  );
  const m = new THREE.Matrix4();
  const grey = new THREE.Color(0x56606b);
  for (let i = 0; i < n; i++) {
    const o = i * RECORD_BYTES;
    const s = dv.getFloat32(o + 12, true) * 0.92;
    m.makeScale(s, s, s).setPosition(dv.getFloat32(o, true), dv.getFloat32(o + 4, true), dv.getFloat32(o + 8, true));
    mesh.setMatrixAt(i, m);
    mesh.setColorAt(i, colors.get(dv.getUint16(o + 16, true)) || grey);
  }
  return mesh;
}

export async function renderView3d(app, visible) {
  const kind = app.results.online ? 'online' : app.results.survey && app.results.survey.scene ? 'survey' : null;
  document.getElementById('v3d-empty').hidden = !!kind;
  if (!visible || !kind) return;
  if (!view) view = createView(document.getElementById('viewer3d'));
  const summary = app.results[kind].scene;
  legendItems(document.getElementById('v3d-legend'), summary.classes, 'points');
  await load(view, kind, app.version, summary);
  window.dispatchEvent(new Event('semcell:3d-ready'));
}

// Non-background pixels of the 3D canvas (for the browser tests and for humans
// wondering why it looks empty).
export function canvasStats(of = view) {
  if (!of) return { width: 0, height: 0, foreground: 0 };
  const src = of.renderer.domElement;
  const c = document.createElement('canvas');
  c.width = src.width;
  c.height = src.height;
  const ctx = c.getContext('2d');
  ctx.drawImage(src, 0, 0);
  const data = ctx.getImageData(0, 0, c.width, c.height).data;
  // The clear colour as the canvas stores it (sRGB bytes). Not THREE.Color's r, g, b:
  // those are linear, and every background pixel would count as foreground.
  const [br, bgc, bb] = [(BACKGROUND >> 16) & 255, (BACKGROUND >> 8) & 255, BACKGROUND & 255];
  let foreground = 0;
  for (let i = 0; i < data.length; i += 4) {
    if (Math.abs(data[i] - br) + Math.abs(data[i + 1] - bgc) + Math.abs(data[i + 2] - bb) > 24) foreground++;
  }
  return { width: c.width, height: c.height, foreground };
}

// The 3D viewer of mdn's report and view pages. The page holds the scene as JSON in
// <script type="application/json" id="mdn-viewer-data"> (written by src/mdn/viz/viewer_page.cpp,
// whose header states the format) and a <div id="mdn-viewer">; this script builds the canvas,
// the controls and the frame readout inside that div. Everything it needs is in the page: it
// opens from disk, without a server or the network.
//
// For tests and scripts it sets window.mdnViewer: { ready, firstFrameMs, frame, frames,
// setFrame(i), figureBox() and canvasBox() (the figures' and the canvas' boxes in CSS pixels of the
// page), errors[], timings (milliseconds since navigation at each step of the start) }.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { unzlibSync } from 'fflate';

const api = (window.mdnViewer = { ready: false, errors: [] });

// Layout: canvas on the left, readout on the right, controls below.
const STYLE = `.mdn-viewer{display:grid;grid-template-columns:minmax(0,1fr) 270px;gap:8px;font:13px sans-serif}
.mdn-viewer .stage{position:relative;height:540px;background:#f4f4f2;border:1px solid #ccc}
.mdn-viewer canvas{display:block;width:100%;height:100%}
.mdn-viewer .label{position:absolute;transform:translate(-50%,-100%);font-weight:bold;pointer-events:none;white-space:nowrap;text-shadow:0 0 3px #fff}
.mdn-viewer .readout{font-variant-numeric:tabular-nums}
.mdn-viewer .readout table{border-collapse:collapse;width:100%}
.mdn-viewer .readout td,.mdn-viewer .readout th{border:none;border-bottom:1px solid #ddd;padding:2px 4px;text-align:right}
.mdn-viewer .readout td:first-child,.mdn-viewer .readout th:first-child{text-align:left;white-space:nowrap}
.mdn-viewer .controls{grid-column:1 / span 2;display:flex;flex-wrap:wrap;align-items:center;gap:6px}
.mdn-viewer .controls input[type=range]{flex:1 1 300px}
.mdn-viewer .swatch{display:inline-block;width:10px;height:10px;margin-right:3px;border-radius:2px}
.mdn-viewer .legend{font-size:12px;color:#444;margin-top:6px}
.mdn-viewer .readout td:last-child{font-size:11px}`;

function decodeBase64(s) {
  const bin = atob(s);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) out[i] = bin.charCodeAt(i);
  return out;
}

// Positions: per point, per coordinate, frame 0 as int16 then wrapping int16 differences; all the
// low bytes first, then all the high bytes.
function decodePositions(clip) {
  const raw = unzlibSync(decodeBase64(clip.positions));
  const T = clip.frames, P = clip.names.length, half = T * P * 3;
  const out = new Float32Array(T * P * 3);
  let o = 0;
  for (let p = 0; p < P; ++p)
    for (let c = 0; c < 3; ++c) {
      let acc = 0;
      for (let t = 0; t < T; ++t, ++o) {
        acc = (acc + (raw[o] | (raw[half + o] << 8))) << 16 >> 16;
        out[(t * P + p) * 3 + c] = acc * clip.scale;
      }
    }
  for (const [p, b, e] of clip.missing || [])
    for (let t = b; t < e; ++t) for (let c = 0; c < 3; ++c) out[(t * P + p) * 3 + c] = NaN;
  return out;
}

// Calls fn(x, y, z) for each point of clip c seen on its frame t.
function forEachSeen(c, t, fn) {
  const P = c.names.length, pos = c.pos;
  for (let p = 0; p < P; ++p) {
    const k = (t * P + p) * 3;
    if (!Number.isNaN(pos[k])) fn(pos[k], pos[k + 1], pos[k + 2]);
  }
}

function runsToMask(runs, T) {
  const m = new Uint8Array(T);
  for (const [b, e] of runs) m.fill(1, b, e);
  return m;
}

const el = (tag, attrs = {}, text) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
};

function errorColour(mm, out) {
  // 0 mm green, 25 mm yellow, 50 mm and more red.
  const t = Math.min(Math.max(mm / 50, 0), 1);
  return t < 0.5 ? out.setRGB(2 * t * 0.95, 0.75, 0.2) : out.setRGB(0.95, 0.75 * (2 - 2 * t), 0.2);
}

async function main() {
  const marks = (api.timings = { start: performance.now() });
  const root = document.getElementById('mdn-viewer');
  const scene = JSON.parse(document.getElementById('mdn-viewer-data').textContent);
  marks.parsed = performance.now();
  const clips = scene.clips;

  // The page's parts, the WebGL context at its size and its shader programs (a first render of one
  // object of each kind) come first: on a software GL they are the slow part of opening the page.
  root.classList.add('mdn-viewer');
  const style = el('style');
  style.textContent = STYLE;
  root.appendChild(style);
  const stage = el('div', { class: 'stage' });
  const readout = el('div', { class: 'readout' });
  const controls = el('div', { class: 'controls' });
  root.append(stage, readout, controls);
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xf4f4f2);
  stage.appendChild(renderer.domElement);
  const world = new THREE.Scene();
  world.add(new THREE.HemisphereLight(0xffffff, 0x888888, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.2);
  sun.position.set(1, 2, 1.5);
  world.add(sun);
  const jointGeo = new THREE.SphereGeometry(1, 12, 8);
  const boneGeo = new THREE.CylinderGeometry(1, 1, 1, 8, 1).translate(0, 0.5, 0);
  const discGeo = new THREE.CircleGeometry(1, 24).rotateX(-Math.PI / 2);
  const camera = new THREE.PerspectiveCamera(35, 1, 1, 1e7);
  function resize() {
    const w = stage.clientWidth, h = stage.clientHeight;
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
  resize();
  const warm = new THREE.Group();
  const warmMesh = new THREE.InstancedMesh(jointGeo, new THREE.MeshLambertMaterial({ color: 0xffffff }), 1);
  warmMesh.setColorAt(0, new THREE.Color(0xffffff));
  warm.add(warmMesh, new THREE.GridHelper(1, 1), new THREE.Mesh(discGeo, new THREE.MeshBasicMaterial({ transparent: true, opacity: 0.5, depthWrite: false })));
  world.add(warm);
  marks.context = performance.now();
  renderer.render(world, camera);
  world.remove(warm);
  marks.warmed = performance.now();
  for (const c of clips) c.pos = decodePositions(c);
  for (const c of clips) c.contactMasks = (c.contacts || []).map((k) => ({ point: k.point, name: k.name, on: runsToMask(k.runs, c.frames) }));
  marks.decoded = performance.now();
  const fpsMax = Math.max(...clips.map((c) => c.fps));
  const frames = Math.max(...clips.map((c) => Math.round((c.frames / c.fps) * fpsMax)));
  const ref = scene.reference >= 0 ? clips[scene.reference] : null;

  // Sizes from the clips: the tallest figure sets joint and bone radii, the grid and the spacing.
  let height = 1, width = 1, lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (const c of clips)
    for (let t = 0; t < c.frames; ++t) {
      let fl = Infinity, fh = -Infinity, xl = Infinity, xh = -Infinity;
      forEachSeen(c, t, (...v) => {
        for (let k = 0; k < 3; ++k) (lo[k] = Math.min(lo[k], v[k])), (hi[k] = Math.max(hi[k], v[k]));
        (fl = Math.min(fl, v[1])), (fh = Math.max(fh, v[1])), (xl = Math.min(xl, v[0])), (xh = Math.max(xh, v[0]));
      });
      if (fh > fl) height = Math.max(height, fh - fl);
      if (xh > xl) width = Math.max(width, xh - xl);
    }
  const spacing = Math.max(width, 0.45 * height) * 1.15;
  const jointR = height * 0.014, boneR = height * 0.007;

  const figures = clips.map((c, ci) => {
    const colour = new THREE.Color(c.colour);
    const group = new THREE.Group();
    const P = c.names.length;
    const joints = new THREE.InstancedMesh(jointGeo, new THREE.MeshLambertMaterial({ color: 0xffffff }), P);
    const bones = new THREE.InstancedMesh(boneGeo, new THREE.MeshLambertMaterial({ color: 0xffffff }), Math.max(1, c.bones.length));
    bones.count = c.bones.length;
    for (let p = 0; p < P; ++p) joints.setColorAt(p, colour);  // per-joint colours from the start: one shader program
    for (let b = 0; b < c.bones.length; ++b) {
      const side = c.bone_side[b];
      const shade = colour.clone().offsetHSL(0, 0, side === 'L' ? 0.18 : side === 'R' ? -0.12 : 0);
      bones.setColorAt(b, shade);
    }
    const discs = c.contactMasks.map(() => {
      const d = new THREE.Mesh(discGeo, new THREE.MeshBasicMaterial({ color: colour, transparent: true, opacity: 0.55, depthWrite: false }));
      d.scale.setScalar(height * 0.05);
      group.add(d);
      return d;
    });
    group.add(joints, bones);
    world.add(group);
    const label = el('div', { class: 'label' }, c.label);
    label.style.color = c.colour;
    stage.appendChild(label);
    return { clip: c, index: ci, group, joints, bones, discs, label, colour, visible: true };
  });

  let grid = null;
  function placeGrid(extent, x, z) {
    if (grid) world.remove(grid), grid.geometry.dispose();
    const step = Math.pow(10, Math.round(Math.log10(height / 2)));  // 1 m cells for a 1.7 m figure in mm
    const n = Math.max(2, Math.ceil(extent / step));
    grid = new THREE.GridHelper(n * step, n, 0xb0b0b0, 0xd6d6d6);
    grid.position.set(x, scene.ground, z);
    grid.visible = scene.dims === 3;
    world.add(grid);
  }

  camera.near = height * 0.01;
  camera.far = height * 200;
  camera.updateProjectionMatrix();
  const orbit = new OrbitControls(camera, renderer.domElement);
  orbit.enableDamping = false;

  const state = { frame: 0, playing: false, speed: 1, overlay: false, follow: false, last: 0, acc: 0 };
  const offsetOf = (f) => {
    if (state.overlay) return 0;
    const shown = figures.filter((g) => g.visible);
    const k = shown.indexOf(f);
    return (k - (shown.length - 1) / 2) * spacing;
  };
  const clipFrame = (c, i) => Math.min(c.frames - 1, Math.floor((i / fpsMax) * c.fps + 1e-6));

  function frameCentre(i) {
    const v = new THREE.Vector3();
    let n = 0;
    for (const f of figures)
      if (f.visible) forEachSeen(f.clip, clipFrame(f.clip, i), (x, y, z) => (v.x += x + offsetOf(f), (v.y += y), (v.z += z), ++n));
    return n ? v.divideScalar(n) : v;
  }

  function fitCamera() {
    const shown = figures.filter((g) => g.visible).length || 1;
    const spanX = hi[0] - lo[0] + (state.overlay ? 0 : (shown - 1) * spacing);
    const spanZ = hi[2] - lo[2];
    const centre = new THREE.Vector3((lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2);
    const aspect = camera.aspect || 1.6;
    const vfov = (camera.fov * Math.PI) / 180;
    const needH = (hi[1] - lo[1]) * 1.2, needW = Math.max(spanX, spanZ * 0.5) * 1.05;
    const dist = Math.max(needH / (2 * Math.tan(vfov / 2)), needW / (2 * Math.tan(vfov / 2) * aspect)) + spanZ / 2;
    orbit.target.copy(centre);
    camera.position.set(centre.x + dist * 0.2, centre.y + dist * 0.12, centre.z + dist);
    camera.lookAt(centre);
    placeGrid(Math.max(spanX, spanZ) + height, centre.x, centre.z);
    orbit.update();
  }

  const m4 = new THREE.Matrix4(), q = new THREE.Quaternion(), up = new THREE.Vector3(0, 1, 0);
  const a = new THREE.Vector3(), b = new THREE.Vector3(), d = new THREE.Vector3(), s = new THREE.Vector3(), col = new THREE.Color();
  const zero = new THREE.Matrix4().makeScale(0, 0, 0);

  function pointError(f, t, p) {
    if (!ref || f.clip === ref || f.clip.names.length !== ref.names.length) return null;
    const tr = clipFrame(ref, Math.round((t / f.clip.fps) * fpsMax)), P = ref.names.length;
    const i = (t * P + p) * 3, j = (tr * P + p) * 3;
    const e = Math.hypot(f.clip.pos[i] - ref.pos[j], f.clip.pos[i + 1] - ref.pos[j + 1], f.clip.pos[i + 2] - ref.pos[j + 2]);
    return Number.isNaN(e) ? null : e;
  }

  function pose(i) {
    for (const f of figures) {
      f.group.visible = f.visible;
      f.label.style.display = f.visible ? '' : 'none';
      if (!f.visible) continue;
      const c = f.clip, t = clipFrame(c, i), P = c.names.length, pos = c.pos;
      f.group.position.x = offsetOf(f);
      for (let p = 0; p < P; ++p) {
        const k = (t * P + p) * 3;
        if (Number.isNaN(pos[k])) {
          f.joints.setMatrixAt(p, zero);
          continue;
        }
        f.joints.setMatrixAt(p, m4.compose(a.set(pos[k], pos[k + 1], pos[k + 2]), q.identity(), s.setScalar(jointR)));
        const e = pointError(f, t, p);
        f.joints.setColorAt(p, e === null ? (f.clip === ref ? col.set(0xffffff) : col.copy(f.colour)) : errorColour(e, col));
      }
      c.bones.forEach(([child, parent], bi) => {
        const kc = (t * P + child) * 3, kp = (t * P + parent) * 3;
        a.set(pos[kp], pos[kp + 1], pos[kp + 2]);
        b.set(pos[kc], pos[kc + 1], pos[kc + 2]);
        d.subVectors(b, a);
        const len = d.length();
        if (!(len > 0)) return f.bones.setMatrixAt(bi, zero);
        q.setFromUnitVectors(up, d.divideScalar(len));
        f.bones.setMatrixAt(bi, m4.compose(a, q, s.set(boneR, len, boneR)));
      });
      f.joints.instanceMatrix.needsUpdate = true;
      if (f.joints.instanceColor) f.joints.instanceColor.needsUpdate = true;
      f.bones.instanceMatrix.needsUpdate = true;
      if (f.bones.instanceColor) f.bones.instanceColor.needsUpdate = true;
      f.joints.computeBoundingSphere();
      f.bones.computeBoundingSphere();
      f.clip.contactMasks.forEach((m, k) => {
        const disc = f.discs[k], pk = (t * P + m.point) * 3;
        disc.visible = m.on[t] === 1 && !Number.isNaN(pos[pk]);
        disc.position.set(pos[pk], scene.ground + 0.5, pos[pk + 2]);
      });
    }
  }

  // The readout: the frame, then each clip's metrics of this frame.
  const frameLine = el('div');
  const table = el('table');
  readout.append(frameLine, table);
  const metricNames = [...new Set(clips.flatMap((c) => Object.keys(c.metrics || {})))];
  const head = el('tr');
  head.append(el('th', {}, 'clip'), ...metricNames.map((n) => el('th', {}, n)));
  if (clips.some((c) => c.contactMasks.length)) head.append(el('th', {}, 'contacts'));
  table.append(head);
  const cells = figures.map((f) => {
    const tr = el('tr');
    const name = el('td');
    const sw = el('span', { class: 'swatch' });
    sw.style.background = f.clip.colour;
    name.append(sw, document.createTextNode(f.clip.label));
    tr.append(name);
    const vals = metricNames.map(() => el('td'));
    tr.append(...vals);
    const contactCell = el('td');
    if (clips.some((c) => c.contactMasks.length)) tr.append(contactCell);
    table.append(tr);
    return { vals, contactCell };
  });
  const legend = el('div', { class: 'legend' });
  legend.textContent = ref
    ? `Joints: white on ${ref.label}; on the others their error against it, green 0, yellow 25, red 50+ ${scene.unit}. Bones lighter on the left side, darker on the right. Discs: a foot in contact.`
    : 'Bones lighter on the left side, darker on the right. Discs: a foot in contact.';
  readout.append(legend);

  function updateReadout(i) {
    const sec = i / fpsMax, k = clips[0].frame_step || 1, t0 = clipFrame(clips[0], i);
    frameLine.textContent = `frame ${t0 * k + 1} / ${clips[0].frames * k} (${sec.toFixed(2)} s)` + (k > 1 ? `, 1 frame in ${k} shown` : '');
    figures.forEach((f, k) => {
      const c = f.clip, t = clipFrame(c, i);
      metricNames.forEach((n, j) => {
        const v = c.metrics && c.metrics[n] ? c.metrics[n][t] : undefined;
        cells[k].vals[j].textContent = v === undefined || v === null ? '-' : v.toFixed(1);
      });
      cells[k].contactCell.textContent = c.contactMasks.filter((m) => m.on[t]).map((m) => m.name).join(', ') || (c.contactMasks.length ? 'none' : '');
    });
  }

  // Controls.
  const button = (text, title, fn) => {
    const e = el('button', { type: 'button', title }, text);
    e.addEventListener('click', fn);
    controls.append(e);
    return e;
  };
  const playButton = button('play', 'play / pause (space)', () => setPlaying(!state.playing));
  button('<', 'previous frame (left arrow)', () => setFrame(state.frame - 1));
  button('>', 'next frame (right arrow)', () => setFrame(state.frame + 1));
  const slider = el('input', { type: 'range', min: 0, max: frames - 1, value: 0, step: 1, 'aria-label': 'frame' });
  slider.addEventListener('input', () => setFrame(Number(slider.value)));
  controls.append(slider);
  const speed = el('select', { title: 'speed' });
  for (const v of [0.1, 0.25, 0.5, 1, 2]) speed.append(el('option', v === 1 ? { value: v, selected: '' } : { value: v }, `${v}x`));
  speed.addEventListener('change', () => (state.speed = Number(speed.value)));
  controls.append(speed);
  const toggle = button('overlay', 'overlay the clips / side by side', () => {
    state.overlay = !state.overlay;
    toggle.textContent = state.overlay ? 'side by side' : 'overlay';
    fitCamera();
    draw();
  });
  const followBox = el('input', { type: 'checkbox', id: 'mdn-follow' });
  followBox.addEventListener('change', () => {
    state.follow = followBox.checked;
    if (!state.follow) fitCamera();
    draw();
  });
  const followLabel = el('label', { for: 'mdn-follow' });
  followLabel.append(followBox, document.createTextNode('follow'));
  controls.append(followLabel);
  button('reset view', 'frame every clip again', () => {
    fitCamera();
    draw();
  });
  for (const f of figures) {
    const box = el('input', { type: 'checkbox', checked: '' });
    box.addEventListener('change', () => {
      f.visible = box.checked;
      draw();
    });
    const lab = el('label');
    const sw = el('span', { class: 'swatch' });
    sw.style.background = f.clip.colour;
    lab.append(box, sw, document.createTextNode(f.clip.label));
    controls.append(lab);
  }
  root.tabIndex = 0;
  root.addEventListener('keydown', (e) => {
    if (e.key === ' ') setPlaying(!state.playing), e.preventDefault();
    else if (e.key === 'ArrowLeft') setFrame(state.frame - 1), e.preventDefault();
    else if (e.key === 'ArrowRight') setFrame(state.frame + 1), e.preventDefault();
  });

  function setPlaying(p) {
    state.playing = p;
    playButton.textContent = p ? 'pause' : 'play';
    state.last = performance.now();
    state.acc = 0;
    if (p) requestAnimationFrame(tick);
  }
  function tick(now) {
    if (!state.playing) return;
    state.acc += ((now - state.last) / 1000) * fpsMax * state.speed;
    state.last = now;
    if (state.acc >= 1) {
      const n = Math.floor(state.acc);
      state.acc -= n;
      setFrame((state.frame + n) % frames);
    }
    requestAnimationFrame(tick);
  }

  function placeLabels() {
    const rect = stage.getBoundingClientRect();
    for (const f of figures) {
      if (!f.visible) continue;
      let top = -Infinity, x = 0, z = 0, n = 0;
      forEachSeen(f.clip, clipFrame(f.clip, state.frame), (px, py, pz) => ((top = Math.max(top, py)), (x += px), (z += pz), ++n));
      if (!n || state.overlay) {
        f.label.style.display = 'none';
        continue;
      }
      const v = new THREE.Vector3(x / n + offsetOf(f), top + height * 0.08, z / n).project(camera);
      f.label.style.left = `${((v.x + 1) / 2) * rect.width}px`;
      f.label.style.top = `${((1 - v.y) / 2) * rect.height}px`;
    }
  }

  function draw() {
    pose(state.frame);
    if (state.follow) {
      const c = frameCentre(state.frame);
      camera.position.add(c.clone().sub(orbit.target));
      orbit.target.copy(c);
      orbit.update();
    }
    renderer.render(world, camera);
    placeLabels();
    updateReadout(state.frame);
  }

  function setFrame(i) {
    state.frame = Math.min(frames - 1, Math.max(0, Math.round(i)));
    slider.value = state.frame;
    api.frame = state.frame;
    draw();
  }

  orbit.addEventListener('change', () => {
    if (!api.ready) return;  // set-up moves the camera before the first pose exists
    renderer.render(world, camera);
    placeLabels();
  });
  window.addEventListener('resize', () => {
    resize();
    draw();
  });

  api.frames = frames;
  api.setFrame = setFrame;
  api.figureBox = () => {
    // The screen box of every visible figure at the current frame, page CSS pixels.
    const rect = renderer.domElement.getBoundingClientRect();
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    const v = new THREE.Vector3();
    for (const f of figures)
      if (f.visible)
        forEachSeen(f.clip, clipFrame(f.clip, state.frame), (x, y, z) => {
          v.set(x + offsetOf(f), y, z).project(camera);
          const px = rect.left + window.scrollX + ((v.x + 1) / 2) * rect.width, py = rect.top + window.scrollY + ((1 - v.y) / 2) * rect.height;
          (x0 = Math.min(x0, px)), (x1 = Math.max(x1, px)), (y0 = Math.min(y0, py)), (y1 = Math.max(y1, py));
        });
    return { x0, y0, x1, y1 };
  };
  api.canvasBox = () => {
    const r = renderer.domElement.getBoundingClientRect();
    return { x0: r.left + window.scrollX, y0: r.top + window.scrollY, x1: r.right + window.scrollX, y1: r.bottom + window.scrollY };
  };

  fitCamera();
  marks.built = performance.now();
  setFrame(0);
  api.firstFrameMs = performance.now();
  api.ready = true;
}

main().catch((e) => {
  api.errors.push(String(e && e.stack ? e.stack : e));
  console.error(e);
  const root = document.getElementById('mdn-viewer');
  if (root) root.textContent = `The 3D viewer could not start: ${e}`;
});

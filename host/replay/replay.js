// The mechsim replay page (host/README.md, "Replay"): draws the bodies of every mechanism of a run
// from the poses `mechsim animate` embedded in window.MECHSIM_DATA, one set of poses per frame.
// Bundled with three.js by esbuild at build time; the page needs no network.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

const $ = (id) => document.getElementById(id);

function fail(text) {
  const m = $("message");
  m.textContent = text;
  m.style.display = "flex";
  window.mechsim = { error: text };
}

// Checks the data's shape; returns the first problem, or "".
function problem(d) {
  if (!d || typeof d !== "object") return "the page holds no replay data";
  if (!Array.isArray(d.times) || d.times.length === 0) return "the replay data has no frames";
  if (!Array.isArray(d.mechanisms) || d.mechanisms.length === 0) return "the replay data has no mechanism";
  for (const m of d.mechanisms)
    if (!Array.isArray(m.bodies) || !Array.isArray(m.poses) || m.poses.length !== d.times.length * m.bodies.length * 7)
      return `mechanism '${m.instance}': ${m.poses ? m.poses.length : 0} pose numbers, expected ${d.times.length} frames × ${m.bodies ? m.bodies.length : 0} bodies × 7`;
  return "";
}

// Three's cylinders and capsules lie along y; the mechanisms' along z.
const zUp = new THREE.Quaternion().setFromAxisAngle(new THREE.Vector3(1, 0, 0), Math.PI / 2);

function shapeMesh(s) {
  const [a, b, c] = s.size;
  let g;
  if (s.kind === "box") g = new THREE.BoxGeometry(a, b, c);
  else if (s.kind === "sphere") g = new THREE.SphereGeometry(a, 20, 14);
  else if (s.kind === "cylinder") g = new THREE.CylinderGeometry(a, a, c, 28);
  else g = new THREE.CapsuleGeometry(a, c, 6, 14);
  const mesh = new THREE.Mesh(g, new THREE.MeshStandardMaterial({ color: s.colour, roughness: 0.6, metalness: 0.1 }));
  mesh.position.fromArray(s.p);
  mesh.quaternion.set(s.q[1], s.q[2], s.q[3], s.q[0]);
  if (s.kind === "cylinder" || s.kind === "capsule") mesh.quaternion.multiply(zUp);
  return mesh;
}

function line(points, colour, dashed) {
  const g = new THREE.BufferGeometry();
  g.setAttribute("position", new THREE.Float32BufferAttribute(points, 3));
  const m = dashed ? new THREE.LineDashedMaterial({ color: colour, dashSize: 0.01, gapSize: 0.006 })
                   : new THREE.LineBasicMaterial({ color: colour });
  const l = new THREE.Line(g, m);
  if (dashed) l.computeLineDistances();
  return l;
}

// The ZMP and the support polygon lie on the ground under the feet: drawn over the bodies.
function overlay(material) {
  material.depthTest = false;
  material.transparent = true;
  return material;
}

// A sole corner within this height (m) of the ground counts as lying on it.
const kGround = 2e-3;

// Andrew's monotone chain: the convex hull of points in the x-y plane, counter-clockwise.
function convexHull(points) {
  const p = points.slice().sort((a, b) => a.x - b.x || a.y - b.y);
  if (p.length < 3) return p;
  const cross = (o, a, b) => (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  const half = (list) => {
    const h = [];
    for (const q of list) {
      while (h.length >= 2 && cross(h[h.length - 2], h[h.length - 1], q) <= 0) h.pop();
      h.push(q);
    }
    h.pop();
    return h;
  };
  return half(p).concat(half(p.slice().reverse()));
}

function start(d) {
  const n = d.times.length;
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  } catch (e) {
    return fail("This browser cannot draw the replay: WebGL is unavailable (" + e.message + ").");
  }
  const view = $("view");
  view.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xf4f5f7);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x667080, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(2, -3, 5);
  scene.add(sun);

  const groups = d.mechanisms.map((m) => m.bodies.map((b) => {
    const g = new THREE.Group();
    for (const s of b.shapes) g.add(shapeMesh(s));
    scene.add(g);
    return g;
  }));
  // The scene's extent from every body origin of every frame, for the grid, the axes and the camera.
  const box = new THREE.Box3();
  for (const m of d.mechanisms)
    for (let k = 0; k < m.poses.length; k += 7) box.expandByPoint(new THREE.Vector3(m.poses[k], m.poses[k + 1], m.poses[k + 2]));
  box.expandByPoint(new THREE.Vector3(0, 0, 0));
  const size = Math.max(box.getSize(new THREE.Vector3()).length(), 0.2);
  const centre = box.getCenter(new THREE.Vector3());
  const grid = new THREE.GridHelper(Math.ceil(size * 4), Math.ceil(size * 4) * 10, 0x9aa1ad, 0xd5d8de);
  grid.quaternion.copy(zUp);
  grid.position.set(centre.x, centre.y, 0);
  scene.add(grid);
  scene.add(new THREE.AxesHelper(size / 3));

  for (const m of d.mechanisms) {
    const trace = [];
    for (let f = 0; f < n; ++f) trace.push(...m.poses.slice((f * m.bodies.length + m.traced) * 7, (f * m.bodies.length + m.traced) * 7 + 3));
    scene.add(line(trace, 0x1f6fd1, false));
  }
  for (const p of d.paths || []) scene.add(line(p.points, 0xd1402f, true));
  const zmp = d.mechanisms.filter((m) => m.zmp).map((m) => {
    const dot = new THREE.Mesh(new THREE.SphereGeometry(size / 120, 16, 10), overlay(new THREE.MeshBasicMaterial({ color: 0xc0188c })));
    dot.renderOrder = 1;
    scene.add(dot);
    return { m, dot };
  });

  // The support polygon: the convex hull of the sole faces' corners that lie on the ground.
  const soles = [];
  d.mechanisms.forEach((m, i) => m.bodies.forEach((b, k) => b.shapes.forEach((s, j) => {
    if (s.sole) soles.push({ mesh: groups[i][k].children[j], half: new THREE.Vector3(s.size[0] / 2, s.size[1] / 2, s.size[2] / 2) });
  })));
  const support = new THREE.LineLoop(new THREE.BufferGeometry(), overlay(new THREE.LineBasicMaterial({ color: 0xc0188c })));
  support.renderOrder = 1;
  scene.add(support);
  const updateSupport = () => {
    const onGround = [];
    for (const { mesh, half } of soles) {
      mesh.updateWorldMatrix(true, false);
      for (const [x, y] of [[-1, -1], [1, -1], [1, 1], [-1, 1]]) {
        const c = new THREE.Vector3(x * half.x, y * half.y, -half.z).applyMatrix4(mesh.matrixWorld);
        if (Math.abs(c.z) < kGround) onGround.push(c);
      }
    }
    const hull = convexHull(onGround);
    support.visible = hull.length >= 3;
    support.geometry.setFromPoints(hull.map((p) => new THREE.Vector3(p.x, p.y, 0.001)));
  };

  const camera = new THREE.PerspectiveCamera(45, 1, size / 200, size * 50);
  camera.up.set(0, 0, 1);
  const controls = new OrbitControls(camera, renderer.domElement);
  const home = () => {
    camera.position.copy(centre).add(new THREE.Vector3(0.8, -1.1, 0.6).multiplyScalar(size));
    controls.target.copy(centre);
    controls.update();
  };
  home();

  // Poses of every mechanism at frame f, and linearly between frames (quaternions normalised).
  const frameAt = (t) => {
    let lo = 0, hi = n - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (d.times[mid] <= t) lo = mid; else hi = mid;
    }
    const span = d.times[hi] - d.times[lo];
    const w = span > 0 ? Math.min(Math.max((t - d.times[lo]) / span, 0), 1) : 0;
    return { lo, hi, w };
  };
  const poseAt = (t) => {
    const { lo, hi, w } = frameAt(t);
    return d.mechanisms.map((m) => {
      const nb = m.bodies.length, bodies = {};
      for (let b = 0; b < nb; ++b) {
        const a = m.poses.slice((lo * nb + b) * 7, (lo * nb + b) * 7 + 7), c = m.poses.slice((hi * nb + b) * 7, (hi * nb + b) * 7 + 7);
        const dot = a[3] * c[3] + a[4] * c[4] + a[5] * c[5] + a[6] * c[6];
        const s = dot < 0 ? -1 : 1;  // q and −q are one rotation: blend towards the nearer
        const p = [0, 1, 2].map((k) => a[k] + w * (c[k] - a[k]));
        const q = [3, 4, 5, 6].map((k) => a[k] + w * (s * c[k] - a[k]));
        const norm = Math.hypot(...q);
        bodies[m.bodies[b].name] = { position: p, orientation: q.map((x) => x / norm) };
      }
      return { instance: m.instance, bodies };
    });
  };

  const values = $("values");
  const cells = (d.shown || []).map((s) => {
    const row = values.insertRow();
    row.insertCell().textContent = s.name;
    return { s, cell: row.insertCell() };
  });
  $("title").textContent = d.title || "";
  const slider = $("time");
  slider.min = d.times[0];
  slider.max = d.times[n - 1];

  let t = d.times[0], playing = false, speed = 1, last = 0;
  const show = () => {
    const poses = poseAt(t);
    poses.forEach((m, i) => d.mechanisms[i].bodies.forEach((b, k) => {
      const p = m.bodies[b.name];
      groups[i][k].position.fromArray(p.position);
      groups[i][k].quaternion.set(p.orientation[1], p.orientation[2], p.orientation[3], p.orientation[0]);
    }));
    const { lo, hi, w } = frameAt(t);
    const f = w < 0.5 ? lo : hi;
    for (const { m, dot } of zmp) {
      dot.visible = !m.zmpDefined || m.zmpDefined[f] > 0;
      dot.position.fromArray(m.zmp.slice(3 * f, 3 * f + 3));
    }
    updateSupport();
    for (const { s, cell } of cells) cell.textContent = `${Number(s.values[f]).toPrecision(5)} ${s.unit}`;
    $("clock").textContent = `t = ${t.toFixed(3)} s`;
    slider.value = t;
    renderer.render(scene, camera);
  };
  const resize = () => {
    renderer.setSize(view.clientWidth, view.clientHeight);
    camera.aspect = view.clientWidth / Math.max(view.clientHeight, 1);
    camera.updateProjectionMatrix();
    show();
  };
  window.addEventListener("resize", resize);
  controls.addEventListener("change", show);
  slider.addEventListener("input", () => { t = Number(slider.value); show(); });
  $("speed").addEventListener("input", (e) => {
    speed = Math.pow(10, Number(e.target.value));
    $("speedText").textContent = `${speed.toPrecision(2)}×`;
  });
  $("play").addEventListener("click", () => {
    playing = !playing;
    if (playing && t >= d.times[n - 1]) t = d.times[0];
    $("play").textContent = playing ? "Pause" : "Play";
    last = performance.now();
  });
  $("reset").addEventListener("click", () => { home(); show(); });
  const tick = (now) => {
    if (playing) {
      t = Math.min(t + speed * (now - last) / 1000, d.times[n - 1]);
      if (t >= d.times[n - 1]) { playing = false; $("play").textContent = "Play"; }
      show();
    }
    last = now;
    requestAnimationFrame(tick);
  };
  const asked = Number(new URLSearchParams(location.search).get("t"));
  if (Number.isFinite(asked) && new URLSearchParams(location.search).has("t"))
    t = Math.min(Math.max(asked, d.times[0]), d.times[n - 1]);
  window.mechsim = { poseAt, times: d.times, time: () => t };
  resize();
  // The poses drawn at the opening time, one "instance body t x y z qw qx qy qz" line per body, for
  // a reader of the DOM without JavaScript access (chromium --dump-dom in the browser test).
  const drawn = document.createElement("pre");
  drawn.id = "mechsim-drawn";
  drawn.hidden = true;
  drawn.textContent = poseAt(t).map((m) => Object.entries(m.bodies).map(([name, p]) =>
    [m.instance, name, t, ...p.position, ...p.orientation].join(" ")).join("\n")).join("\n");
  document.body.appendChild(drawn);
  requestAnimationFrame(tick);
}

try {
  const why = problem(window.MECHSIM_DATA);
  if (why) fail("The replay cannot be shown: " + why + ".");
  else start(window.MECHSIM_DATA);
} catch (e) {
  fail("The replay cannot be shown: " + e.message);
}

// The sortbot console page: one websocket, everything the server says drawn as it comes.
// Every text from the server (object names come from files) goes in with textContent, never
// as HTML; the wording of the page itself comes from the phrasebook in the #ui data block.
import * as THREE from "./vendor/three.module.min.js";
import { OrbitControls } from "./vendor/OrbitControls.js";

const ui = JSON.parse(document.getElementById("ui").textContent);
const params = new URLSearchParams(location.search);
const $ = (id) => document.getElementById(id);

// What the tests and the benchmark read: frames drawn, replies shown, arm poses seen.
const probe = (window.sortbot = {
  fps: 0, frames: 0, replies: [], armPoses: 0, armTravel: 0, firstArm: null, lastArm: null, objects: 0,
  cloudPoints: 0, you: null, connected: false, continuous: false, loadedAt: Date.now(), sentAudio: 0, speech: 0, played: 0, busy: true, refusals: [],
});

function el(tag, cls, text) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  if (text !== undefined && text !== null) e.textContent = String(text);
  return e;
}

// ---------------------------------------------------------------- 3-D view
const canvas = $("canvas3d");
const renderer = new THREE.WebGLRenderer({ canvas, antialias: false });
renderer.setPixelRatio(1);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xcfd6df);
const camera = new THREE.PerspectiveCamera(45, 1, 0.05, 20);
camera.up.set(0, 0, 1); // the robot frame: z up, x forward over the table, y to the left
camera.position.set(1.75, -0.75, 1.55); // beside the Kinect, the arm at the back
const controls = new OrbitControls(camera, canvas);
// Drawn when something changed (new data, the arm, the user turning the view), so an idle page
// leaves the browser free; probe.continuous draws every frame (the benchmark's fps).
let dirty = true;
const redraw = () => { dirty = true; };
controls.addEventListener("change", redraw);
controls.target.set(0.45, 0, 0.62);
controls.update();
scene.add(new THREE.AmbientLight(0xffffff, 0.7));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(1, 1, 3);
scene.add(sun);
scene.add(new THREE.AxesHelper(0.2));

const COLORS = {
  red: 0xd62828, green: 0x2a9d3a, yellow: 0xe9c46a, orange: 0xf4a261, blue: 0x3a6ea5,
  brown: 0x8b5a2b, white: 0xf0f0f0, black: 0x222222, purple: 0x7b2cbf, pink: 0xf28ab2,
  gray: 0x888888, grey: 0x888888,
};
const colorOf = (name) => COLORS[String(name).toLowerCase()] ?? 0x666666;

const world = new THREE.Group();
scene.add(world);
const objects = new THREE.Group();
scene.add(objects);
let labels = []; // [{el, pos: Vector3}]

function drawWorld(m) {
  world.clear();
  const t = m.table;
  const top = new THREE.Mesh(
    new THREE.BoxGeometry(t.depth, t.width, 0.04),
    new THREE.MeshLambertMaterial({ color: 0xb08d57 }),
  );
  top.position.set(t.x, t.y, t.top - 0.02);
  world.add(top);
  const column = new THREE.Mesh(
    new THREE.CylinderGeometry(m.column.radius, m.column.radius, m.column.height, 24),
    new THREE.MeshLambertMaterial({ color: 0x4d4d52 }),
  );
  column.rotation.x = Math.PI / 2;
  column.position.set(0, 0, m.column.height / 2);
  world.add(column);
}

// The point cloud: positions in mm (int16), colours as bytes.
const cloudGeometry = new THREE.BufferGeometry();
const cloud = new THREE.Points(
  cloudGeometry,
  new THREE.PointsMaterial({ size: 2, sizeAttenuation: false, vertexColors: true }),
);
scene.add(cloud);
probe.showCloud = (on) => { cloud.visible = Boolean(on); dirty = true; }; // the benchmark's reference view

function bytes(b64) {
  const s = atob(b64);
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out;
}

function drawCloud(m) {
  const mm = new Int16Array(bytes(m.xyz).buffer);
  const xyz = new Float32Array(mm.length);
  for (let i = 0; i < mm.length; i++) xyz[i] = mm[i] / 1000;
  const rgb = bytes(m.rgb);
  const col = new Float32Array(rgb.length);
  for (let i = 0; i < rgb.length; i++) col[i] = rgb[i] / 255;
  cloudGeometry.setAttribute("position", new THREE.BufferAttribute(xyz, 3));
  cloudGeometry.setAttribute("color", new THREE.BufferAttribute(col, 3));
  cloudGeometry.computeBoundingSphere();
  probe.cloudPoints = m.count;
}

function drawObjects(rows) {
  objects.clear();
  for (const l of labels) l.el.remove();
  labels = [];
  const byId = new Map(rows.map((r) => [r.id, r]));
  const tbody = $("objects");
  tbody.replaceChildren();
  for (const o of rows) {
    const s = Math.max(o.size, 0.01);
    const h = o.container ? Math.max(s / 3, 0.05) : s;
    const box = new THREE.LineSegments(
      new THREE.EdgesGeometry(new THREE.BoxGeometry(s, s, h)),
      new THREE.LineBasicMaterial({ color: o.container ? 0x3a5fcd : colorOf(o.color) }),
    );
    box.position.set(o.xyz[0], o.xyz[1], o.xyz[2]);
    objects.add(box);
    const text = `${o.id} ${o.name} · ${o.color} · ${(o.size * 100).toFixed(1)} cm`;
    const label = el("div", o.container ? "label container" : "label", text);
    $("labels").append(label);
    labels.push({ el: label, pos: new THREE.Vector3(o.xyz[0], o.xyz[1], o.xyz[2] + h / 2 + 0.01) });

    const tr = el("tr", o.container ? "container" : "");
    tr.dataset.id = o.id;
    tr.append(el("td", "", o.id));
    tr.append(el("td", "name", o.container ? `${o.name} (${ui.container})` : o.name));
    const c = el("td", "color");
    const sw = el("span", "swatch");
    sw.style.background = "#" + colorOf(o.color).toString(16).padStart(6, "0");
    c.append(sw, document.createTextNode(o.color));
    tr.append(c);
    tr.append(el("td", "", `${(o.size * 100).toFixed(1)} cm${o.size_class ? " · " + o.size_class : ""}`));
    tr.append(el("td", "", o.xyz.map((v) => v.toFixed(3)).join(", ")));
    const inside = o.in != null && byId.has(o.in) ? `${o.in} ${byId.get(o.in).name}` : "";
    tr.append(el("td", "", inside));
    tbody.append(tr);
  }
  probe.objects = rows.length;
}

// The arm: a link (cylinder) between each pair of consecutive joint origins, a ball at each.
const links = new THREE.Group();
const joints = new THREE.Group();
scene.add(links, joints);
const linkMaterial = new THREE.MeshLambertMaterial({ color: 0xe0e0e6 });
const jointMaterial = new THREE.MeshLambertMaterial({ color: 0x2b2b30 });
const unitCylinder = new THREE.CylinderGeometry(0.035, 0.035, 1, 16);
const ball = new THREE.SphereGeometry(0.045, 16, 12);
const up = new THREE.Vector3(0, 1, 0);

function drawArm(m) {
  const pts = m.points.map((p) => new THREE.Vector3(p[0], p[1], p[2]));
  while (links.children.length < pts.length - 1) links.add(new THREE.Mesh(unitCylinder, linkMaterial));
  while (joints.children.length < pts.length) joints.add(new THREE.Mesh(ball, jointMaterial));
  pts.forEach((p, i) => joints.children[i].position.copy(p));
  for (let i = 0; i + 1 < pts.length; i++) {
    const link = links.children[i];
    const d = new THREE.Vector3().subVectors(pts[i + 1], pts[i]);
    const len = d.length();
    link.visible = len > 1e-4;
    link.scale.set(1, Math.max(len, 1e-4), 1);
    link.position.copy(pts[i]).addScaledVector(d, 0.5);
    if (len > 1e-4) link.quaternion.setFromUnitVectors(up, d.normalize());
  }
  const key = m.q.join(",");
  if (probe.firstArm === null) probe.firstArm = m.q;
  probe.armTravel = Math.max(probe.armTravel, ...m.q.map((q, i) => Math.abs(q - probe.firstArm[i])));
  if (key !== (probe.lastArm || []).join(",")) probe.armPoses += 1;
  probe.lastArm = m.q;
}

function resize() {
  const w = canvas.clientWidth, h = canvas.clientHeight;
  if (canvas.width !== w || canvas.height !== h) {
    dirty = true;
    renderer.setSize(w, h, false);
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
  }
}

const v = new THREE.Vector3();
let fpsFrames = 0, fpsStart = performance.now();
function frame(now) {
  requestAnimationFrame(frame);
  resize();
  controls.update();
  if (dirty || probe.continuous) {
    dirty = false;
    draw();
    fpsFrames += 1;
  }
  if (now - fpsStart >= 1000) {
    probe.fps = (fpsFrames * 1000) / (now - fpsStart);
    fpsFrames = 0;
    fpsStart = now;
  }
}

function draw() {
  renderer.render(scene, camera);
  const w = canvas.clientWidth, h = canvas.clientHeight;
  for (const l of labels) {
    v.copy(l.pos).project(camera);
    const hidden = v.z > 1 || Math.abs(v.x) > 1.1 || Math.abs(v.y) > 1.1;
    l.el.style.display = hidden ? "none" : "";
    l.el.style.left = `${((v.x + 1) / 2) * w}px`;
    l.el.style.top = `${((1 - v.y) / 2) * h}px`;
  }
  probe.frames += 1;
}
requestAnimationFrame(frame);

// ---------------------------------------------------------------- conversation
const log = $("log");
function addEntry(li) {
  log.append(li);
  log.scrollTop = log.scrollHeight;
}

function traceOf(m) {
  const t = m.trace, r = m.reply;
  const details = el("details", "trace");
  details.dataset.testid = "trace";
  details.append(el("summary", "", ui.trace));
  const dl = el("dl");
  const row = (k, val) => {
    if (val === null || val === undefined || val === "" || (Array.isArray(val) && !val.length)) return;
    dl.append(el("dt", "", k), el("dd", "", val));
  };
  row(ui.trace_act, `${r.act}${r.slots.length ? " (" + r.slots.join(", ") + ")" : ""}`);
  row(ui.trace_case, t.case);
  row(ui.trace_similarity, t.similarity === null ? null : Number(t.similarity).toFixed(3));
  row(ui.trace_filled, t.filled.map(([k, val]) => `${k}=${val}`).join(", "));
  row(ui.trace_map_match, t.map_match === null ? null : String(t.map_match));
  row(ui.trace_missing, t.missing.join(", "));
  row(ui.trace_notes, t.notes.join("; "));
  details.append(dl);
  return details;
}

function onTurn(m) {
  const mine = m.from === probe.you;
  const li = el("li", `turn ${mine ? "mine" : "other"}`);
  li.append(el("span", "who", mine ? ui.you : ui.other_viewer), el("span", "text", m.text));
  if (m.spoken) li.append(el("span", "spoken", ` ${ui.spoken}`));
  addEntry(li);
}

// ---------------------------------------------------------------- speech
// The microphone records 16 kHz mono while the button is on; the turn goes to the server's
// recogniser as one binary message (PCM16). Replies come back as WAVs, played when asked.
let recording = null;
async function startMic() {
  try {
    // The browser's voice-call processing (gain control, noise suppression, echo cancelling)
    // distorts speech for a recogniser: raw audio is asked for.
    const raw = { channelCount: 1, autoGainControl: false, noiseSuppression: false, echoCancellation: false };
    const stream = await navigator.mediaDevices.getUserMedia({ audio: raw });
    const ctx = new AudioContext({ sampleRate: 16000 });
    const source = ctx.createMediaStreamSource(stream);
    const tap = ctx.createScriptProcessor(4096, 1, 1);
    const chunks = [];
    tap.onaudioprocess = (ev) => chunks.push(new Float32Array(ev.inputBuffer.getChannelData(0)));
    source.connect(tap);
    tap.connect(ctx.destination);
    recording = { stream, ctx, chunks };
    $("mic").textContent = ui.mic_stop;
    $("mic").dataset.state = "on";
  } catch (err) {
    onNotice("refused", ui.mic_denied);
  }
}

function stopMic() {
  const { stream, ctx, chunks } = recording;
  recording = null;
  stream.getTracks().forEach((t) => t.stop());
  ctx.close();
  $("mic").textContent = ui.mic;
  $("mic").dataset.state = "off";
  const n = chunks.reduce((k, c) => k + c.length, 0);
  const pcm = new Int16Array(n);
  let i = 0;
  for (const c of chunks) for (const x of c) pcm[i++] = Math.max(-1, Math.min(1, x)) * 32767;
  probe.sentAudio += 1;
  if (socket.readyState === WebSocket.OPEN) socket.send(pcm.buffer);
}

$("mic").addEventListener("click", () => (recording ? stopMic() : startMic()));

function onSpeech(m) {
  probe.speech += 1;
  if (!$("speak").checked) return;
  const audio = $("voice");
  audio.src = m.src;
  audio.play().then(() => { probe.played += 1; }).catch(() => {});
}

function offerVoice(voice) {
  if (!voice) return;
  $("mic").hidden = !voice.listen;
  $("speak-label").hidden = !voice.speak;
}

function onReply(m) {
  const li = el("li", "reply");
  li.dataset.act = m.reply.act;
  li.dataset.seq = m.seq;
  li.append(el("span", "who", ui.robot), el("span", "text", m.reply.text), traceOf(m));
  for (const d of log.querySelectorAll("details.trace[open]")) d.open = false;
  li.querySelector("details").open = true;
  addEntry(li);
  const shown = Date.now();
  const record = { seq: m.seq, act: m.reply.act, text: m.reply.text, t: m.t, shown, painted: null };
  probe.replies.push(record);
  requestAnimationFrame(() => { record.painted = Date.now(); });
}

function onOutcome(m) {
  const li = el("li", "outcome", m.text);
  li.dataset.ok = m.ok;
  addEntry(li);
  const list = $("outcomes");
  list.querySelector(".none")?.remove();
  const item = el("li", m.ok ? "ok" : "failed", m.text);
  item.title = m.ok ? ui.outcome_ok : ui.outcome_failed;
  item.dataset.ok = m.ok;
  list.append(item);
}

function onNotice(cls, text) {
  const li = el("li", cls, text);
  li.dataset.testid = cls;
  addEntry(li);
}

function onStatus(m) {
  offerVoice(m.voice);
  probe.busy = m.busy;
  const parts = [`${m.viewers} ${ui.viewers}`];
  if (!m.busy) $("doing").textContent = "";
  if (!m.started) parts.push(ui.starting);
  else if (m.busy) parts.push(ui.busy);
  $("status").textContent = parts.join(" · ");
  $("floor").textContent =
    m.floor === null ? ui.floor_free : m.floor === probe.you ? ui.floor_you : ui.floor_other;
  $("floor").dataset.state = m.floor === null ? "free" : m.floor === probe.you ? "you" : "other";
}

// ---------------------------------------------------------------- the socket
const handlers = {
  hello: (m) => { probe.you = m.you; probe.connected = true; offerVoice(m.voice); },
  world: drawWorld,
  camera: (m) => { $("camera").src = m.src; },
  cloud: drawCloud,
  objects: (m) => drawObjects(m.objects),
  arm: drawArm,
  turn: onTurn,
  reply: onReply,
  outcome: onOutcome,
  status: onStatus,
  refused: (m) => { probe.refusals.push(m.kind); onNotice("refused", m.reason); },
  error: (m) => onNotice("error", m.text),
  waiting: (m) => { $("doing").textContent = m.text; },
  speech: onSpeech,
};

const redrawOn = { world: 1, cloud: 1, objects: 1, arm: 1 };

const wsUrl = new URL("/ws", location.href);
wsUrl.protocol = location.protocol === "https:" ? "wss:" : "ws:";
if (params.get("token")) wsUrl.searchParams.set("token", params.get("token"));
const socket = new WebSocket(wsUrl);
socket.addEventListener("message", (ev) => {
  const m = JSON.parse(ev.data);
  handlers[m.type]?.(m);
  if (m.type in redrawOn) dirty = true;
});
socket.addEventListener("close", () => {
  probe.connected = false;
  $("status").textContent = ui.disconnected;
});

$("say").addEventListener("submit", (ev) => {
  ev.preventDefault();
  const text = $("text").value.trim();
  if (!text || socket.readyState !== WebSocket.OPEN) return;
  socket.send(JSON.stringify({ type: "say", text }));
  $("text").value = "";
});

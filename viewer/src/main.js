// The 3D view of `graspc view` (core/src/view.rs writes the page): reads the scene JSON
// (core/src/scene.rs) from <script id="graspc-scene">, draws it with three.js, and
// offers orbit/zoom/pan (OrbitControls), a checkbox per layer, camera presets of
// `graspc draw`'s views, a PNG export and, with several frames, a slider. The URL's
// fragment sets the initial state: #hide=object,cones&frame=3&view=x-z. A finger with
// no drawable visual on its chain is drawn with primitives (its link segments as
// cylinders, its fingertip as a sphere).
//
// Lighting: an ambient light of intensity 0.35 pi and a directional light of 0.65 pi
// along the view direction (a headlight): a Lambert surface facing the eye shows its
// colour exactly, one at angle a to the view shows colour x (0.35 + 0.65 cos a), the
// shading of `graspc draw`'s meshes. Meshes are flat-shaded.

import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { CSS2DRenderer, CSS2DObject } from "three/addons/renderers/CSS2DRenderer.js";

const LAYERS = ["links", "labels", "object", "frames", "forces", "cones", "ellipsoid"];
const LAYER_TEXT = {
  links: "links (meshes, primitives)",
  labels: "finger labels",
  object: "object",
  frames: "contact frames {O}",
  forces: "contact forces",
  cones: "friction cones",
  ellipsoid: "compliance ellipsoid",
};

function parseHash() {
  const out = { hide: [], frame: null, view: null };
  const h = window.location.hash.replace(/^#/, "");
  for (const part of h.split("&")) {
    if (!part) continue;
    const [k, v = ""] = part.split("=");
    const val = decodeURIComponent(v);
    if (k === "hide") out.hide = val.split(",").filter((s) => s.length > 0);
    else if (k === "frame") out.frame = parseInt(val, 10);
    else if (k === "view") out.view = val;
  }
  return out;
}

function poseMatrix(p) {
  const m = new THREE.Matrix4();
  const r = p.r;
  m.set(
    r[0][0], r[0][1], r[0][2], p.p[0],
    r[1][0], r[1][1], r[1][2], p.p[1],
    r[2][0], r[2][1], r[2][2], p.p[2],
    0, 0, 0, 1,
  );
  return m;
}

function vec(a) {
  return new THREE.Vector3(a[0], a[1], a[2]);
}

function lambert(colour, opacity) {
  const m = new THREE.MeshLambertMaterial({
    color: new THREE.Color(colour),
    flatShading: true,
    side: THREE.DoubleSide,
  });
  if (opacity !== undefined && opacity < 1) {
    m.transparent = true;
    m.opacity = opacity;
  }
  return m;
}

// an arrow from a to b (a cylinder shaft and a cone head)
function arrow(a, b, colour, radius) {
  const g = new THREE.Group();
  const dir = new THREE.Vector3().subVectors(b, a);
  const len = dir.length();
  if (!(len > 0)) return g;
  const head = Math.min(6 * radius, 0.4 * len);
  const mat = new THREE.MeshLambertMaterial({ color: new THREE.Color(colour) });
  const shaft = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, len - head, 12), mat);
  shaft.position.y = (len - head) / 2;
  const tip = new THREE.Mesh(new THREE.ConeGeometry(2.5 * radius, head, 16), mat);
  tip.position.y = len - head / 2;
  g.add(shaft, tip);
  g.position.copy(a);
  g.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), dir.clone().normalize());
  return g;
}

function cylinderBetween(a, b, radius, material) {
  const dir = new THREE.Vector3().subVectors(b, a);
  const len = dir.length();
  const m = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, Math.max(len, 1e-9), 16), material);
  m.position.copy(a).addScaledVector(dir, 0.5);
  if (len > 0) m.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), dir.normalize());
  return m;
}

function disposeGroup(g) {
  for (const c of [...g.children]) {
    g.remove(c);
    c.traverse((o) => {
      if (o.geometry) o.geometry.dispose();
      if (o.isCSS2DObject && o.element && o.element.parentNode) o.element.parentNode.removeChild(o.element);
    });
  }
}

function main() {
  const scene = JSON.parse(document.getElementById("graspc-scene").textContent);
  const canvas = document.getElementById("graspc-canvas");
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(new THREE.Color(scene.background), 1);
  const labelRenderer = new CSS2DRenderer();
  labelRenderer.domElement.style.position = "fixed";
  labelRenderer.domElement.style.inset = "0";
  labelRenderer.domElement.style.pointerEvents = "none";
  document.body.appendChild(labelRenderer.domElement);

  const world = new THREE.Scene();
  const L = scene.length_scale;
  const cam0 = scene.camera;
  const camera = new THREE.PerspectiveCamera(cam0.fov_deg, 1, cam0.near, cam0.far);
  world.add(camera);
  world.add(new THREE.AmbientLight(0xffffff, 0.35 * Math.PI));
  const head = new THREE.DirectionalLight(0xffffff, 0.65 * Math.PI);
  head.position.set(0, 0, 0);
  head.target.position.set(0, 0, -1);
  camera.add(head);
  camera.add(head.target);
  const controls = new OrbitControls(camera, canvas);
  controls.enableDamping = false;

  function setCamera(c) {
    const aspect = Math.max(window.innerWidth, 1) / Math.max(window.innerHeight, 1);
    const back = aspect < 1 ? 1 / aspect : 1;
    const t = vec(c.target);
    const p = vec(c.position).sub(t).multiplyScalar(back).add(t);
    camera.up.copy(vec(c.up));
    camera.position.copy(p);
    camera.near = c.near;
    camera.far = c.far * back;
    camera.fov = c.fov_deg;
    controls.target.copy(t);
    camera.lookAt(t);
    camera.updateProjectionMatrix();
    controls.update();
  }

  // layers
  const groups = {};
  for (const l of LAYERS) {
    groups[l] = new THREE.Group();
    groups[l].name = l;
    world.add(groups[l]);
  }
  // the links: the URDF's visuals, built once and posed per frame; with none drawable,
  // the link segments as cylinders and the fingertips as spheres (per frame)
  const visualObjects = scene.visuals.map((v) => {
    let geom;
    const g = v.geometry;
    if (g.type === "box") geom = new THREE.BoxGeometry(g.size[0], g.size[1], g.size[2]);
    else if (g.type === "cylinder") {
      geom = new THREE.CylinderGeometry(g.radius, g.radius, g.length, 32);
      geom.rotateX(Math.PI / 2);
    } else if (g.type === "sphere") geom = new THREE.SphereGeometry(g.radius, 32, 16);
    else {
      const m = scene.meshes[g.mesh];
      geom = new THREE.BufferGeometry();
      geom.setAttribute("position", new THREE.Float32BufferAttribute(m.vertices, 3));
      geom.setIndex(m.triangles);
      geom = geom.toNonIndexed();
      geom.computeVertexNormals();
    }
    const o = new THREE.Mesh(geom, lambert(v.colour, v.opacity));
    o.matrixAutoUpdate = false;
    o.name = "visual:" + v.link;
    groups.links.add(o);
    return o;
  });
  // the fingers (contacts) with a drawable visual on their chain: those are drawn by
  // their visuals alone, the others by their link segments and a fingertip sphere
  const withVisuals = new Set(scene.visuals.map((v) => v.finger).filter((f) => f !== null));
  const skeleton = new THREE.Group();
  groups.links.add(skeleton);
  // the object: built once, posed per frame
  let objectMesh = null;
  if (scene.object) {
    const o = scene.object;
    let geom;
    if (o.shape === "sphere") geom = new THREE.SphereGeometry(o.radius, 64, 32);
    else if (o.shape === "cylinder") {
      geom = new THREE.CylinderGeometry(o.radius, o.radius, o.length, 64);
      geom.rotateX(Math.PI / 2);
    } else geom = new THREE.BoxGeometry(o.size[0], o.size[1], o.size[2]);
    const mat = new THREE.MeshLambertMaterial({ color: new THREE.Color(o.colour) });
    objectMesh = new THREE.Mesh(geom, mat);
    objectMesh.matrixAutoUpdate = false;
    objectMesh.name = "object";
    groups.object.add(objectMesh);
  }
  const perFrame = { frames: new THREE.Group(), forces: new THREE.Group(), cones: new THREE.Group(), ellipsoid: new THREE.Group(), labels: new THREE.Group(), objectAxes: new THREE.Group() };
  groups.frames.add(perFrame.frames);
  groups.forces.add(perFrame.forces);
  groups.cones.add(perFrame.cones);
  groups.ellipsoid.add(perFrame.ellipsoid);
  groups.labels.add(perFrame.labels);
  groups.object.add(perFrame.objectAxes);

  const axisColours = [0xe41a1c, 0x4daf4a, 0x377eb8];
  const coneMat = new THREE.MeshLambertMaterial({ color: new THREE.Color("#808080"), transparent: true, opacity: 0.3, side: THREE.DoubleSide, depthWrite: false });
  const ellMat = new THREE.MeshBasicMaterial({ color: new THREE.Color("#7b3294"), wireframe: true, depthTest: false, transparent: true, opacity: 0.8 });
  const fingerMats = scene.fingers.map((f) => new THREE.MeshLambertMaterial({ color: new THREE.Color(f.colour) }));
  const jointMat = new THREE.MeshLambertMaterial({ color: new THREE.Color("#606060") });

  let current = 0;
  function showFrame(k) {
    const n = scene.frames.length;
    current = Math.min(Math.max(Number.isFinite(k) ? k : 0, 0), n - 1);
    const fr = scene.frames[current];
    fr.visuals.forEach((p, i) => {
      visualObjects[i].matrix.copy(poseMatrix(p));
      visualObjects[i].matrixWorldNeedsUpdate = true;
    });
    if (objectMesh) {
      objectMesh.matrix.copy(poseMatrix(fr.object));
      objectMesh.matrixWorldNeedsUpdate = true;
    }
    for (const g of Object.values(perFrame)) disposeGroup(g);
    disposeGroup(skeleton);
    {
      // the fingers without a drawable visual as primitives
      const r = 0.05 * L;
      for (const [a, b, f] of fr.segments) {
        if (withVisuals.has(f)) continue;
        skeleton.add(cylinderBetween(vec(a), vec(b), r, fingerMats[f] || jointMat));
        const j = new THREE.Mesh(new THREE.SphereGeometry(1.3 * r, 16, 8), jointMat);
        j.position.copy(vec(a));
        skeleton.add(j);
      }
      fr.contacts.forEach((c, i) => {
        if (withVisuals.has(scene.fingers[i] ? scene.fingers[i].finger : i)) return;
        const s = new THREE.Mesh(new THREE.SphereGeometry(0.09 * L, 24, 12), fingerMats[i] || jointMat);
        s.position.copy(vec(c.tip));
        skeleton.add(s);
      });
    }
    // {B}'s axes (0.4 L)
    {
      const pts = [];
      const cols = [];
      for (let k2 = 0; k2 < 3; k2++) {
        const o = vec(fr.object.p);
        const d = new THREE.Vector3(fr.object.r[0][k2], fr.object.r[1][k2], fr.object.r[2][k2]);
        const e = o.clone().addScaledVector(d, 0.4 * L);
        pts.push(o.x, o.y, o.z, e.x, e.y, e.z);
        const c = new THREE.Color(axisColours[k2]);
        cols.push(c.r, c.g, c.b, c.r, c.g, c.b);
      }
      if (!scene.object) {
        const g = new THREE.BufferGeometry();
        g.setAttribute("position", new THREE.Float32BufferAttribute(pts, 3));
        g.setAttribute("color", new THREE.Float32BufferAttribute(cols, 3));
        perFrame.objectAxes.add(new THREE.LineSegments(g, new THREE.LineBasicMaterial({ vertexColors: true })));
      }
    }
    // contact frames {O}: x red, y green, z blue, 0.25 L, as thin cylinders
    const axisMats = axisColours.map((c) => new THREE.MeshBasicMaterial({ color: c }));
    for (const c of fr.contacts) {
      const o = vec(c.frame.p);
      for (let k2 = 0; k2 < 3; k2++) {
        if (scene.kind === "planar" && k2 === 2) continue;
        const d = new THREE.Vector3(c.frame.r[0][k2], c.frame.r[1][k2], c.frame.r[2][k2]);
        perFrame.frames.add(cylinderBetween(o, o.clone().addScaledVector(d, 0.25 * L), 0.012 * L, axisMats[k2]));
      }
    }
    // forces on the object, outside it: a force into the object (pushing) as an arrow
    // ending at the contact point, one out of it (pulling) as an arrow starting there
    for (const c of fr.contacts) {
      const f = vec(c.force).multiplyScalar(scene.force_mm_per_n);
      if (!(f.length() > 0)) continue;
      const p = vec(c.frame.p);
      const inward = f.dot(vec(c.normal)) >= 0;
      const [a, b] = inward ? [p.clone().sub(f), p] : [p, p.clone().add(f)];
      perFrame.forces.add(arrow(a, b, c.valid ? "#0072b2" : "#d55e00", 0.025 * L));
    }
    // friction cones: apex at the contact, opening outward, half-angle atan mu
    for (const cone of fr.cones) {
      const h = cone.height;
      const r = Math.max(cone.mu * h, 1e-6 * h);
      const g = new THREE.ConeGeometry(r, h, 48, 1, true);
      // three's cone: apex at +h/2 on y; apex to the origin, opening along -y
      g.translate(0, -h / 2, 0);
      const m = new THREE.Mesh(g, coneMat);
      m.position.copy(vec(cone.apex));
      m.quaternion.setFromUnitVectors(new THREE.Vector3(0, -1, 0), vec(cone.axis).normalize());
      perFrame.cones.add(m);
    }
    // the compliance ellipsoid: the unit sphere mapped by k C about {B}'s origin, drawn
    // through everything (no depth test)
    if (fr.ellipsoid && scene.ellipsoid_mm_per_mm_per_n > 0) {
      const e = fr.ellipsoid;
      const m = new THREE.Matrix4();
      const a = e.matrix;
      m.set(
        a[0][0], a[0][1], a[0][2], e.centre[0],
        a[1][0], a[1][1], a[1][2], e.centre[1],
        a[2][0], a[2][1], a[2][2], e.centre[2],
        0, 0, 0, 1,
      );
      let obj;
      if (scene.kind === "planar") {
        const pts = [];
        for (let i = 0; i <= 96; i++) {
          const t = (i / 96) * 2 * Math.PI;
          pts.push(new THREE.Vector3(Math.cos(t), Math.sin(t), 0));
        }
        obj = new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), new THREE.LineBasicMaterial({ color: 0x7b3294, depthTest: false }));
      } else {
        obj = new THREE.Mesh(new THREE.SphereGeometry(1, 24, 12), ellMat);
      }
      obj.matrixAutoUpdate = false;
      obj.matrix.copy(m);
      obj.renderOrder = 10;
      perFrame.ellipsoid.add(obj);
    }
    // finger labels beside the fingertips, away from the object's centre
    const centre = vec(fr.object.p);
    fr.contacts.forEach((c, i) => {
      const div = document.createElement("div");
      div.className = "graspc-label";
      div.textContent = scene.fingers[i] ? scene.fingers[i].name : c.name;
      div.style.color = "#000";
      div.style.borderLeft = "4px solid " + (scene.fingers[i] ? scene.fingers[i].colour : "#000");
      const lab = new CSS2DObject(div);
      const tip = vec(c.tip);
      const away = tip.clone().sub(centre);
      if (away.length() > 0) away.normalize();
      lab.position.copy(tip.addScaledVector(away, 0.3 * L));
      perFrame.labels.add(lab);
    });
    const info = document.getElementById("graspc-frame-label");
    if (info) {
      const flag = !fr.equilibrium ? " (not an equilibrium)" : fr.valid ? "" : " (not a valid grasp)";
      info.textContent = (n > 1 ? "frame " + current + " of " + (n - 1) + ": " : "") + fr.label + flag;
    }
    const slider = document.getElementById("graspc-slider");
    if (slider) slider.value = String(current);
    document.body.setAttribute("data-frame", String(current));
    render();
  }

  function render() {
    const w = Math.max(window.innerWidth, 1);
    const h = Math.max(window.innerHeight, 1);
    renderer.setSize(w, h, false);
    labelRenderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
    renderer.render(world, camera);
    labelRenderer.render(world, camera);
  }

  // the panel: title, layer checkboxes, presets, PNG export, warnings
  const panel = document.createElement("div");
  panel.id = "graspc-panel";
  const title = document.createElement("div");
  title.className = "title";
  title.textContent = scene.title;
  panel.appendChild(title);
  const frameLabel = document.createElement("div");
  frameLabel.id = "graspc-frame-label";
  panel.appendChild(frameLabel);
  const boxes = {};
  for (const l of LAYERS) {
    const lab = document.createElement("label");
    const cb = document.createElement("input");
    cb.type = "checkbox";
    cb.checked = true;
    cb.id = "layer-" + l;
    cb.dataset.layer = l;
    cb.addEventListener("change", () => {
      groups[l].visible = cb.checked;
      render();
    });
    boxes[l] = cb;
    lab.appendChild(cb);
    lab.appendChild(document.createTextNode(" " + LAYER_TEXT[l]));
    panel.appendChild(lab);
  }
  const presets = document.createElement("div");
  for (const name of ["3d", "x-y", "x-z", "y-z"]) {
    if (!scene.presets[name]) continue;
    const b = document.createElement("button");
    b.textContent = name;
    b.id = "view-" + name;
    b.addEventListener("click", () => {
      setCamera(scene.presets[name]);
      render();
    });
    presets.appendChild(b);
  }
  const png = document.createElement("button");
  png.textContent = "PNG";
  png.id = "export-png";
  png.addEventListener("click", () => {
    render();
    const a = document.createElement("a");
    a.href = canvas.toDataURL("image/png");
    a.download = (scene.model || "grasp") + "-frame" + current + ".png";
    document.body.appendChild(a);
    a.click();
    a.remove();
  });
  presets.appendChild(png);
  panel.appendChild(presets);
  if (scene.warnings.length > 0) {
    const w = document.createElement("div");
    w.className = "warn";
    w.id = "graspc-warnings";
    w.textContent = "not drawn: " + scene.warnings.join("; ");
    panel.appendChild(w);
  }
  document.body.appendChild(panel);
  // the legend
  const legend = document.createElement("div");
  legend.id = "graspc-legend";
  const k = scene.force_mm_per_n;
  legend.innerHTML = "";
  const items = [
    ["#0072b2", "force on the object, valid contact (pushing, in its cone)"],
    ["#d55e00", "force on the object, invalid contact (pulling or slipping)"],
    ["#808080", "friction cone |f_t| \u2264 \u03bc f_n, opening outward (a valid force's arrow lies inside)"],
    ["#7b3294", "compliance {C f : |f| = 1 N}, 1 mm/N drawn as " + scene.ellipsoid_mm_per_mm_per_n.toPrecision(3) + " mm"],
    ["#e41a1c", "contact frames {O}: x red, y green, z blue"],
  ];
  for (const [c, t] of items) {
    const d = document.createElement("div");
    const sw = document.createElement("span");
    sw.style.display = "inline-block";
    sw.style.width = "14px";
    sw.style.height = "8px";
    sw.style.background = c;
    sw.style.marginRight = "4px";
    d.appendChild(sw);
    d.appendChild(document.createTextNode(t));
    legend.appendChild(d);
  }
  const sc = document.createElement("div");
  sc.textContent = (k > 0 ? "1 N drawn as " + k.toPrecision(3) + " mm" : "no contact force") + "; " + scene.triangles + " mesh triangles (budget " + scene.triangle_budget + "); mm, {A}";
  legend.appendChild(sc);
  document.body.appendChild(legend);
  // the history slider
  if (scene.frames.length > 1) {
    const bar = document.getElementById("graspc-history") || document.createElement("div");
    bar.id = "graspc-history";
    bar.style.display = "block";
    const s = document.createElement("input");
    s.type = "range";
    s.id = "graspc-slider";
    s.min = "0";
    s.max = String(scene.frames.length - 1);
    s.step = "1";
    s.value = "0";
    s.addEventListener("input", () => showFrame(parseInt(s.value, 10)));
    bar.appendChild(s);
    document.body.appendChild(bar);
  }

  function applyHash() {
    const h = parseHash();
    for (const l of LAYERS) {
      const on = !h.hide.includes(l);
      boxes[l].checked = on;
      groups[l].visible = on;
    }
    if (h.view && scene.presets[h.view]) setCamera(scene.presets[h.view]);
    showFrame(h.frame === null || Number.isNaN(h.frame) ? current : h.frame);
  }

  setCamera(scene.camera);
  controls.addEventListener("change", render);
  window.addEventListener("resize", render);
  window.addEventListener("hashchange", applyHash);
  applyHash();
  if (document.body.getAttribute("data-status") !== "error") document.body.setAttribute("data-status", "ready");
}

try {
  main();
} catch (e) {
  console.error("graspc view: " + (e && e.stack ? e.stack : e));
}

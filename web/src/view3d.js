// The 3D view (three.js): surfaces at true size, nodes with names, strands coloured and
// thickened by tension (slack ones dashed), wraps drawn over their surface, bones in grey.
// Model frame (mm): x distal along the metacarpal, y radial, z dorsal — z is drawn up.
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";
import { CSS2DRenderer, CSS2DObject } from "three/examples/jsm/renderers/CSS2DRenderer.js";
import { arrowObjects, forcesOf, scaleOf } from "./arrows.js";

const Z_UP = new THREE.Vector3(0, 0, 1);
const v3 = (a) => new THREE.Vector3(a[0], a[1], a[2]);

function tensionColor(t) {
  return new THREE.Color().setHSL(0.62 - 0.62 * Math.min(1, Math.max(0, t)), 0.9, 0.55);
}

// A cylinder from a to b (three's cylinders stand on y).
function rod(a, b, radius, material) {
  const dir = new THREE.Vector3().subVectors(b, a);
  const mesh = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, dir.length(), 10), material);
  mesh.position.copy(a).addScaledVector(dir, 0.5);
  mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), dir.clone().normalize());
  return mesh;
}

// Points along the surface from tangent p to tangent q, around `center` (spheres: the centre;
// cylinders: the axis point nearest the midpoint), as a slerp of the radius vectors.
function arcPoints(p, q, center) {
  const a = new THREE.Vector3().subVectors(p, center);
  const b = new THREE.Vector3().subVectors(q, center);
  const out = [];
  for (let i = 0; i <= 12; ++i) {
    const s = i / 12;
    const r = a.length() * (1 - s) + b.length() * s;
    const dir = a.clone().normalize().lerp(b.clone().normalize(), s).normalize();
    out.push(center.clone().addScaledVector(dir, r));
  }
  return out;
}

export class View {
  // onDragNode(name, delta_mm): a node's sphere was dragged by delta (in its view plane).
  // onPlace, when set, takes the next click as a point (mm) and is cleared (+ node, + surface).
  // options.draggable false: nodes do not move (the compare views). colorOf(name, row), when
  // set, gives an element's {color, t} (t in [0, 1]: thickness) instead of its tension's.
  constructor(parent, onPick, onPickNode, onDragNode, options = {}) {
    this.parent = parent;
    this.draggable = options.draggable !== false;
    this.showArrows = true;
    this.colorOf = null;
    this.onPick = onPick;
    this.onPickNode = onPickNode;
    this.onDragNode = onDragNode;
    this.onPlace = null;
    try {
      this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    } catch (e) {
      parent.append(Object.assign(document.createElement("div"), { className: "no-webgl", textContent: `3D view unavailable: ${e.message}` }));
      return;
    }
    this.renderer.setPixelRatio(window.devicePixelRatio);
    parent.append(this.renderer.domElement);
    this.labels = new CSS2DRenderer();
    Object.assign(this.labels.domElement.style, { position: "absolute", top: "0", pointerEvents: "none" });
    parent.append(this.labels.domElement);
    this.scene = new THREE.Scene();
    this.scene.add(new THREE.AmbientLight(0xffffff, 0.6));
    const sun = new THREE.DirectionalLight(0xffffff, 0.9);
    sun.position.set(50, 80, 120);
    this.scene.add(sun);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.5, 5000);
    this.camera.up.copy(Z_UP);
    this.camera.position.set(60, -200, 80);
    // Before OrbitControls' own listener: a press on a node disables the orbit first.
    this.renderer.domElement.addEventListener("pointerdown", (ev) => this.dragStart(ev));
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener("change", () => this.render());
    this.group = new THREE.Group();
    this.scene.add(this.group);
    this.center = new THREE.Vector3();
    this.radius = 100;
    this.renderer.domElement.addEventListener("click", (ev) => this.pick(ev));
    this.renderer.domElement.addEventListener("pointermove", (ev) => this.dragMove(ev));
    this.renderer.domElement.addEventListener("pointerup", (ev) => this.dragEnd(ev));
    new ResizeObserver(() => this.resize()).observe(parent);
    this.resize();
  }

  resize() {
    if (!this.renderer) return;
    const w = this.parent.clientWidth, h = this.parent.clientHeight;
    this.renderer.setSize(w, h);
    this.labels.setSize(w, h);
    this.camera.aspect = w / Math.max(1, h);
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() {
    if (!this.renderer) return;
    this.renderer.render(this.scene, this.camera);
    this.labels.render(this.scene, this.camera);
  }

  // Along -z (from the dorsal side) or along -y (from the radial side).
  look(which) {
    if (!this.renderer) return;
    const d = this.radius * 1.9;
    const offset = which === "dorsal" ? new THREE.Vector3(0.001, 0, d) : new THREE.Vector3(0, d, 0);
    this.camera.position.copy(this.center).add(offset);
    this.controls.target.copy(this.center);
    this.controls.update();
    this.render();
  }

  clear() {
    for (const child of [...this.group.children]) {
      // An ArrowHelper's geometries are three's own, shared by every arrow: kept.
      if (!child.userData.arrow) child.traverse((o) => { if (o.element) o.element.remove(); o.geometry?.dispose(); });
      this.group.remove(child);
    }
  }

  // `ir`: sinew ir --format json; `result`: sinew run --format json (one case) or null.
  show(ir, result) {
    if (!this.renderer || !ir) return;
    this.clear();
    const solved = result && result.cases[0] && result.cases[0].converged ? result.cases[0] : null;
    const pos = new Map(ir.nodes.map((n) => [n.name, v3(n.position_mm)]));
    if (solved) for (const n of solved.nodes) pos.set(n.name, v3(n.position_mm));
    const at = (id) => pos.get(ir.nodes[id].name);
    const first = !this.framed;
    this.frame([...pos.values()]);
    this.drawSurfaces(ir, at);
    this.drawNodes(ir, at);
    this.drawElements(ir, solved, at);
    this.drawArrows(ir, solved, pos);
    if (first) this.look("lateral");
    this.render();
  }

  drawSurfaces(ir, at) {
    const material = new THREE.MeshPhongMaterial({ color: 0xd8cfc0, transparent: true, opacity: 0.35, depthWrite: false });
    for (const s of ir.surfaces) {
      if (s.kind === "sphere") {
        const m = new THREE.Mesh(new THREE.SphereGeometry(s.radius_mm, 24, 16), material);
        m.position.copy(s.anchor_a !== null ? at(s.anchor_a) : v3(s.center_mm));
        this.group.add(m);
      } else {
        const a = s.anchor_a !== null ? at(s.anchor_a) : v3(s.center_mm).addScaledVector(v3(s.axis), -15);
        const b = s.anchor_b !== null ? at(s.anchor_b) : v3(s.center_mm).addScaledVector(v3(s.axis), 15);
        this.group.add(rod(a, b, s.radius_mm, material));
      }
    }
  }

  drawNodes(ir, at) {
    for (let i = 0; i < ir.nodes.length; ++i) {
      const n = ir.nodes[i];
      const material = new THREE.MeshPhongMaterial({ color: n.kind === "grounded" ? 0x888888 : 0xeeeeee });
      const m = new THREE.Mesh(new THREE.SphereGeometry(0.9, 10, 8), material);
      m.position.copy(at(i));
      m.userData.node = n.name;
      const label = document.createElement("div");
      label.className = "label";
      label.textContent = n.name;
      const tag = new CSS2DObject(label);
      tag.position.set(0, 0, 1.8);
      m.add(tag);
      this.group.add(m);
    }
  }

  // The polyline of one element: its path, each wrapped segment replaced by tangent, arc,
  // tangent over the surface it wraps.
  elementPoints(ir, e, index, solved, at) {
    const surfaces = new Map(ir.surfaces.map((s) => [s.name, s]));
    const points = [at(e.path[0])];
    for (let k = 0; k + 1 < e.path.length; ++k) {
      const wrap = solved && solved.wraps.find((w) => w.element === e.name && w.segment === k && w.in_contact);
      const s = wrap && surfaces.get(wrap.surface);
      if (s) {
        const p = v3(wrap.tangent_in_mm), q = v3(wrap.tangent_out_mm);
        let c = s.kind === "sphere" && s.anchor_a !== null ? at(s.anchor_a) : v3(s.center_mm);
        if (s.kind === "cylinder") {
          const a = s.anchor_a !== null ? at(s.anchor_a) : v3(s.center_mm);
          const axis = s.anchor_b !== null ? at(s.anchor_b).clone().sub(a).normalize() : v3(s.axis);
          const mid = p.clone().add(q).multiplyScalar(0.5);
          c = a.clone().addScaledVector(axis, mid.clone().sub(a).dot(axis));
        }
        points.push(...arcPoints(p, q, c));
      }
      points.push(at(e.path[k + 1]));
    }
    return points;
  }

  drawElements(ir, solved, at) {
    const rows = new Map(solved ? solved.elements.map((e) => [e.name, e]) : []);
    const max = Math.max(1e-9, ...[...rows.values()].filter((r) => r.kind !== "bone").map((r) => Math.abs(r.tension_N)));
    ir.elements.forEach((e, index) => {
      const row = rows.get(e.name);
      const points = this.elementPoints(ir, e, index, solved, at);
      if (e.kind === "bone") {
        const bone = new THREE.MeshPhongMaterial({ color: 0x9a9a9a });
        for (let k = 0; k + 1 < points.length; ++k) this.group.add(rod(points[k], points[k + 1], 1.6, bone));
        return;
      }
      if (!row || row.slack) {
        const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(points),
          new THREE.LineDashedMaterial({ color: 0x8fa0b0, dashSize: 1.5, gapSize: 1.2 }));
        line.computeLineDistances();
        line.userData.element = e.name;
        this.group.add(line);
        return;
      }
      const { color, t } = this.colorOf ? this.colorOf(e.name, row) : { color: tensionColor(Math.abs(row.tension_N) / max), t: Math.abs(row.tension_N) / max };
      const material = new THREE.MeshPhongMaterial({ color });
      for (let k = 0; k + 1 < points.length; ++k) {
        const m = rod(points[k], points[k + 1], 0.25 + 0.9 * t, material);
        m.userData.element = e.name;
        this.group.add(m);
      }
    });
  }

  frame(points) {
    const box = new THREE.Box3().setFromPoints(points);
    box.getCenter(this.center);
    this.radius = Math.max(10, box.getSize(new THREE.Vector3()).length() / 2);
    if (!this.framed) { this.controls.target.copy(this.center); this.framed = true; }
  }

  // Reactions and loads (arrows.js), the largest 30% of the model's half-size long; hidden
  // unless showArrows.
  drawArrows(ir, solved, pos) {
    const forces = forcesOf(ir, solved);
    const reach = this.radius * 0.3;
    this.mmPerN = scaleOf(forces, reach);
    for (const a of arrowObjects(forces, (name) => pos.get(name), this.mmPerN, reach * 0.15)) {
      a.visible = this.showArrows;
      this.group.add(a);
    }
  }

  setArrows(on) {
    this.showArrows = on;
    for (const o of this.group.children) if (o.userData.arrow) o.visible = on;
    this.render();
  }

  // The arrows drawn: [{kind, node, force_N, length_mm, visible}] (for scripts and tests).
  arrows() {
    return this.group.children.filter((o) => o.userData.arrow).map((o) => ({ ...o.userData.arrow, visible: o.visible }));
  }

  // The selected element drawn bright (others as they were).
  select(name) {
    this.selectMany([name], []);
  }

  // The names drawn bright: {elements, nodes} (for scripts and tests).
  highlighted() {
    const out = { elements: new Set(), nodes: new Set() };
    this.group.traverse((o) => {
      if (!o.userData.lit) return;
      if (o.userData.element) out.elements.add(o.userData.element);
      if (o.userData.node) out.nodes.add(o.userData.node);
    });
    return { elements: [...out.elements], nodes: [...out.nodes] };
  }

  // Elements and nodes drawn bright (the statement under the editor's cursor).
  selectMany(elements, nodes) {
    if (!this.renderer) return;
    this.group.traverse((o) => {
      if (!o.material || !(o.userData.element || o.userData.node)) return;
      const on = o.userData.element ? elements.includes(o.userData.element) : nodes.includes(o.userData.node);
      o.userData.lit = on;
      if (o.material.emissive) o.material.emissive.setHex(on ? 0xaa8800 : 0x000000);
      else if (o.isLine) o.material.color.setHex(on ? 0xffcc33 : 0x8fa0b0);  // a slack strand
    });
    this.render();
  }

  ray(ev) {
    const rect = this.renderer.domElement.getBoundingClientRect();
    const mouse = new THREE.Vector2(((ev.clientX - rect.left) / rect.width) * 2 - 1, -((ev.clientY - rect.top) / rect.height) * 2 + 1);
    const ray = new THREE.Raycaster();
    ray.setFromCamera(mouse, this.camera);
    return ray;
  }

  // The plane through `point` facing the camera: drags and placed points stay in it, so a
  // drag in the lateral view leaves y alone.
  viewPlane(point) {
    const normal = this.camera.getWorldDirection(new THREE.Vector3());
    return new THREE.Plane().setFromNormalAndCoplanarPoint(normal, point);
  }

  planePoint(ev, plane) {
    return this.ray(ev).ray.intersectPlane(plane, new THREE.Vector3());
  }

  // Where node `name` is drawn, in client pixels (for scripts and tests), or null.
  screenOf(name) {
    const mesh = this.group.children.find((o) => o.userData.node === name);
    if (!mesh) return null;
    const p = mesh.position.clone().project(this.camera);
    const rect = this.renderer.domElement.getBoundingClientRect();
    return { x: rect.left + ((p.x + 1) / 2) * rect.width, y: rect.top + ((1 - p.y) / 2) * rect.height };
  }

  dragStart(ev) {
    if (!this.draggable || this.onPlace || ev.button !== 0) return;
    const hit = this.ray(ev).intersectObjects(this.group.children, false).find((h) => h.object.userData.node);
    if (!hit) return;
    const mesh = hit.object;
    this.drag = { mesh, from: mesh.position.clone(), plane: this.viewPlane(mesh.position), moved: false };
    this.controls.enabled = false;  // the drag moves the node, not the camera
    this.renderer.domElement.setPointerCapture(ev.pointerId);
  }

  dragMove(ev) {
    if (!this.drag) return;
    const p = this.planePoint(ev, this.drag.plane);
    if (!p) return;
    this.drag.mesh.position.copy(p);
    this.drag.moved = true;
    this.render();
  }

  dragEnd(ev) {
    const drag = this.drag;
    if (!drag) return;
    this.drag = null;
    this.controls.enabled = true;
    const delta = drag.mesh.position.clone().sub(drag.from);
    if (!drag.moved || delta.length() < 1e-3) return;
    this.suppressClick = true;  // the click that ends a drag picks nothing
    this.onDragNode(drag.mesh.userData.node, delta.toArray());
  }

  pick(ev) {
    if (this.suppressClick) { this.suppressClick = false; return; }
    if (this.onPlace) {
      const place = this.onPlace;
      this.onPlace = null;
      const p = this.planePoint(ev, this.viewPlane(this.controls.target));
      if (p) place(p.toArray());
      return;
    }
    const ray = this.ray(ev);
    const hit = ray.intersectObjects(this.group.children, false).find((h) => h.object.userData.element || h.object.userData.node);
    if (hit && hit.object.userData.node) this.onPickNode(hit.object.userData.node);
    else if (hit) this.onPick(hit.object.userData.element);
  }
}

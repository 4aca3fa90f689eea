// The 3D view: the MuJoCo scene as the server describes it (geoms per body, Z up), one renderer
// drawing four viewports (the orbit view and three fixed ones), and the overlays, per arm: the
// replica's target pose, the FIC saturation box about it, the master's commanded point (before the link's
// delay) and the measured wrench as an arrow at the tool; near a singularity, the direction the
// arm can hardly follow; the safety envelope (its box and forbidden spheres), lit as the tool nears;
// with two arms coordinated, the object's target.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const kNewtonToMetre = 0.004; // arrow length per newton
const kTintFrom = 0.2;        // a joint's body turns red as its residual range goes below this
const kLimitRed = new THREE.Color(1, 0.1, 0.05);
const kEnvelopeCue = 0.03;      // [m] a boundary of the safety envelope lights up closer than this
const kEnvelopeRed = new THREE.Color(1, 0.15, 0.1);
const kSingularFrom_s = 0.01;  // the weak-direction cue shows once the MA lags more than this
const kSingularFull_s = 1.0;   // ... and is longest from this lag on
const kSingularLength = 0.15;  // [m] its longest half-length

function quat(q) { return new THREE.Quaternion(q[1], q[2], q[3], q[0]); } // MuJoCo (w x y z)

// MuJoCo's capsules and cylinders lie along their local z; three.js builds them along y.
function alongZ(geometry) { geometry.rotateX(Math.PI / 2); return geometry; }

function geomGeometry(g, meshes) {
  const s = g.size;
  switch (g.type) {
    case 'box': return new THREE.BoxGeometry(2 * s[0], 2 * s[1], 2 * s[2]);
    case 'sphere': return new THREE.SphereGeometry(s[0], 24, 16);
    case 'ellipsoid': return new THREE.SphereGeometry(1, 24, 16).scale(s[0], s[1], s[2]);
    case 'capsule': return alongZ(new THREE.CapsuleGeometry(s[0], 2 * s[1], 8, 16));
    case 'cylinder': return alongZ(new THREE.CylinderGeometry(s[0], s[0], 2 * s[1], 24));
    case 'plane': {
      const w = s[0] > 0 ? 2 * s[0] : 4, h = s[1] > 0 ? 2 * s[1] : 4;
      return new THREE.PlaneGeometry(w, h);
    }
    case 'mesh': {
      const m = meshes[g.mesh];
      const geometry = new THREE.BufferGeometry();
      geometry.setAttribute('position', new THREE.Float32BufferAttribute(m.vertices, 3));
      geometry.setIndex(m.faces);
      geometry.computeVertexNormals();
      return geometry;
    }
    default: return null;
  }
}

export class SceneView {
  constructor(canvas, viewports) {
    this.canvas = canvas;
    this.viewports = viewports; // {main, front, side, top}: the elements each view fills
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    this.renderer.setScissorTest(true);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0x20232b);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x404050, 2.0));
    const sun = new THREE.DirectionalLight(0xffffff, 1.5);
    sun.position.set(1.5, -1, 3);
    this.scene.add(sun);
    const grid = new THREE.GridHelper(2, 20, 0x555566, 0x33343c);
    grid.rotateX(Math.PI / 2); // the floor is z = 0
    this.scene.add(grid);

    this.cameras = {};
    const lookAt = new THREE.Vector3(0.45, 0, 0.35);
    const make = (name, position, up = new THREE.Vector3(0, 0, 1)) => {
      const c = new THREE.PerspectiveCamera(40, 1, 0.01, 20);
      c.up.copy(up);
      c.position.copy(position);
      c.lookAt(lookAt);
      this.cameras[name] = c;
      return c;
    };
    make('main', new THREE.Vector3(1.6, -1.2, 1.0));
    make('front', new THREE.Vector3(2.0, 0, 0.5));
    make('side', new THREE.Vector3(0.5, -1.8, 0.5));
    make('top', new THREE.Vector3(0.45, 0, 2.2), new THREE.Vector3(1, 0, 0)); // x up the screen
    this.orbit = new OrbitControls(this.cameras.main, viewports.main);
    this.orbit.target.copy(lookAt);
    this.orbit.update();

    this.bodies = [];
    // One set of overlays per arm (arm 0's is `overlays`), and the object's target (two arms).
    this.armOverlays = [this.makeArmOverlays()];
    this.overlays = this.armOverlays[0];
    this.objectTarget = new THREE.AxesHelper(0.06);
    this.objectTarget.visible = false;
    this.scene.add(this.objectTarget);
  }

  makeArmOverlays() {
    const o = {};
    o.target = new THREE.AxesHelper(0.08);
    o.box = new THREE.LineSegments(new THREE.EdgesGeometry(new THREE.BoxGeometry(1, 1, 1)),
                                   new THREE.LineBasicMaterial({ color: 0x66ccff }));
    o.commanded = new THREE.Mesh(new THREE.SphereGeometry(0.008, 12, 8),
                                 new THREE.MeshBasicMaterial({ color: 0xffcc33 }));
    o.wrench = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 0.01, 0xff4444, 0.02, 0.012);
    // Near a singularity: the direction the arm can hardly follow, a double arrow through the tool
    // (orange: a translation; violet: the axis of a rotation), longer as the margin falls.
    o.weakPlus = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 0.01, 0xff9900, 0.02, 0.012);
    o.weakMinus = new THREE.ArrowHelper(new THREE.Vector3(0, 0, -1), new THREE.Vector3(), 0.01, 0xff9900, 0.02, 0.012);
    for (const k of Object.keys(o)) { o[k].visible = false; this.scene.add(o[k]); }
    return o;
  }

  // The scene message: one group per body, its geoms inside at their local poses.
  build(scene) {
    for (const b of this.bodies) this.scene.remove(b);
    this.bodies = scene.bodies.map(() => { const g = new THREE.Group(); this.scene.add(g); return g; });
    for (const g of scene.geoms) {
      const geometry = geomGeometry(g, scene.meshes);
      if (!geometry) continue;
      const [r, gr, b, a] = g.rgba;
      const material = new THREE.MeshStandardMaterial({
        color: new THREE.Color(r, gr, b), transparent: a < 1, opacity: a, roughness: 0.6, metalness: 0.1,
        side: g.type === 'plane' ? THREE.DoubleSide : THREE.FrontSide });
      const mesh = new THREE.Mesh(geometry, material);
      mesh.position.fromArray(g.pos);
      mesh.quaternion.copy(quat(g.quat));
      mesh.name = g.name || '';
      material.userData.base = material.color.clone();
      this.bodies[g.body].add(mesh);
    }
    const arms = (scene.info && scene.info.arm_count) || 1;
    while (this.armOverlays.length < arms) this.armOverlays.push(this.makeArmOverlays());
    this.armOverlays.forEach((o, i) => {
      for (const k of Object.keys(o)) o[k].visible = i < arms;
    });
    this.buildEnvelope(scene.info && scene.info.envelope);
  }

  // The safety envelope (the replica's known obstacles): the workspace box as amber edges, each
  // forbidden sphere translucent red; the nearest boundary brightens as the tool comes close.
  buildEnvelope(env) {
    for (const o of this.envelope || []) this.scene.remove(o);
    this.envelope = [];
    this.envelopeBox = null;
    if (!env) return;
    if (env.box) {
      const size = env.box.max.map((v, i) => v - env.box.min[i]);
      const box = new THREE.LineSegments(new THREE.EdgesGeometry(new THREE.BoxGeometry(...size)),
                                         new THREE.LineBasicMaterial({ color: 0xffaa33, transparent: true, opacity: 0.5 }));
      box.position.fromArray(env.box.max.map((v, i) => 0.5 * (v + env.box.min[i])));
      this.envelopeBox = box;
      this.envelope.push(box);
    }
    this.envelopeSpheres = (env.spheres || []).map((s) => {
      const m = new THREE.Mesh(new THREE.SphereGeometry(s.r, 24, 16),
                               new THREE.MeshBasicMaterial({ color: 0xcc3322, transparent: true, opacity: 0.2, depthWrite: false }));
      m.position.fromArray(s.c);
      this.envelope.push(m);
      return m;
    });
    for (const o of this.envelope) this.scene.add(o);
  }

  showEnvelope(f) {
    if (!this.envelope || this.envelope.length === 0) return;
    const near = Math.min(1, Math.max(0, 1 - (f.envelope_clearance_m ?? 1) / kEnvelopeCue));
    if (this.envelopeBox) {
      const on = f.envelope_nearest === -1 ? near : 0;
      this.envelopeBox.material.opacity = 0.5 + 0.5 * on;
      this.envelopeBox.material.color.set(0xffaa33).lerp(kEnvelopeRed, on);
    }
    (this.envelopeSpheres || []).forEach((m, k) => {
      m.material.opacity = 0.2 + 0.5 * (f.envelope_nearest === k ? near : 0);
    });
  }

  // Each arm's view in a frame: arm 0's fields are the frame's own, a second arm's in arm1.
  static arms(f) { return f.arm_count === 2 && f.arm1 ? [f, f.arm1] : [f]; }

  update(f) {
    for (let i = 0; i < f.bodies.length && i < this.bodies.length; ++i) {
      const p = f.bodies[i];
      this.bodies[i].position.set(p[0], p[1], p[2]);
      this.bodies[i].quaternion.set(p[4], p[5], p[6], p[3]);
    }
    const arms = SceneView.arms(f);
    arms.forEach((a, i) => { if (this.armOverlays[i]) this.updateArm(this.armOverlays[i], a, f.fic_saturation_m); });
    const coordinated = !!(f.two_arm && f.two_arm.coordinated);
    this.objectTarget.visible = coordinated;
    if (coordinated) this.objectTarget.position.fromArray(f.two_arm.object_target_p);
    // The envelope lights for the arm nearest a boundary.
    const nearest = arms.reduce((a, b) => ((b.envelope_clearance_m ?? 1) < (a.envelope_clearance_m ?? 1) ? b : a));
    this.showEnvelope(nearest);
  }

  updateArm(o, a, saturation) {
    o.target.position.fromArray(a.target_p);
    o.target.quaternion.copy(quat(a.target_q));
    o.box.position.fromArray(a.target_p);
    o.box.scale.setScalar(2 * saturation);
    o.commanded.position.fromArray(a.commanded_p);
    const force = new THREE.Vector3(a.wrench[0], a.wrench[1], a.wrench[2]);
    const n = force.length();
    o.wrench.visible = n > 0.5;
    if (o.wrench.visible) {
      o.wrench.position.fromArray(a.tcp_p);
      o.wrench.setDirection(force.clone().normalize());
      o.wrench.setLength(Math.max(0.03, n * kNewtonToMetre), 0.02, 0.012);
    }
    this.showWeakDirection(o, a);
  }

  showWeakDirection(o, f) {
    const lag = f.tracking_lag_s ?? 0;
    const d = f.weak_direction || [0, 0, 0, 0, 0, 0];
    const move = new THREE.Vector3(d[0], d[1], d[2]), turn = new THREE.Vector3(d[3], d[4], d[5]);
    const show = lag > kSingularFrom_s && move.length() + turn.length() > 0;
    o.weakPlus.visible = o.weakMinus.visible = show;
    if (!show) return;
    const axis = (move.length() >= turn.length() ? move : turn).normalize();
    const colour = move.length() >= turn.length() ? 0xff9900 : 0xaa44ff;
    const s = Math.min(1, Math.log(lag / kSingularFrom_s) / Math.log(kSingularFull_s / kSingularFrom_s));
    const len = 0.03 + kSingularLength * s;
    for (const [arrow, sign] of [[o.weakPlus, 1], [o.weakMinus, -1]]) {
      arrow.position.fromArray(f.tcp_p);
      arrow.setDirection(axis.clone().multiplyScalar(sign));
      arrow.setLength(len, 0.02, 0.012);
      arrow.setColor(colour);
    }
  }

  // The residual range of motion as a cue: each joint's body reddens as it nears a limit.
  tintJoints(jointBodies, margins) {
    if (!jointBodies) return;
    jointBodies.forEach((b, i) => {
      const group = this.bodies[b];
      if (!group) return;
      const s = Math.min(1, Math.max(0, 1 - margins[i] / kTintFrom));
      for (const mesh of group.children) {
        const m = mesh.material;
        if (m && m.userData.base) m.color.copy(m.userData.base).lerp(kLimitRed, s);
      }
    });
  }

  render() {
    const { renderer, canvas } = this;
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.floor(w * window.devicePixelRatio) ||
        canvas.height !== Math.floor(h * window.devicePixelRatio)) {
      renderer.setSize(w, h, false);
    }
    const base = canvas.getBoundingClientRect();
    for (const [name, el] of Object.entries(this.viewports)) {
      const r = el.getBoundingClientRect();
      const x = r.left - base.left, y = base.bottom - r.bottom;
      renderer.setViewport(x, y, r.width, r.height);
      renderer.setScissor(x, y, r.width, r.height);
      const cam = this.cameras[name];
      cam.aspect = r.width / Math.max(1, r.height);
      cam.updateProjectionMatrix();
      renderer.render(this.scene, cam);
    }
  }
}

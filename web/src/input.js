// The operator's hands at the console, as haptic-device backends: the keyboard (6-DoF with Shift),
// the mouse (Ctrl+drag) and a gamepad (the browser's Gamepad API). Each gives a drive — linear and
// angular velocity in [-1, 1] per axis of the device frame (= the replica's world axes) — and the
// drive sent is their sum, clamped. A message goes only when the drive changes.
const kKeys = { w: [0, 1], s: [0, -1], a: [1, 1], d: [1, -1], r: [2, 1], f: [2, -1] };
const kDeadzone = 0.12;
const kMouseFullScale = 150; // px of drag for full speed

const clamp = (x) => Math.max(-1, Math.min(1, x));
const dead = (x) => (Math.abs(x) < kDeadzone ? 0 : x);

export class DriveInput {
  constructor(send, actions) {
    this.send = send;          // (message object) → void
    this.actions = actions;    // {engage(), clutch(down), stop()}
    this.held = new Set();
    this.shift = false;
    this.mouse = null;         // {x0, y0, x, y, z: bool}
    this.pad = { v: [0, 0, 0], w: [0, 0, 0] };
    this.padButtons = [];
    this.last = '';
    this.installKeyboard();
    this.installMouse();
  }

  installKeyboard() {
    window.addEventListener('keydown', (e) => {
      // Typing into a text field is not driving; a focused switch or slider must not eat the keys.
      if (e.target instanceof HTMLInputElement && ['text', 'number'].includes(e.target.type)) return;
      if (e.target instanceof HTMLElement && e.target !== document.body) e.target.blur();
      const k = e.key.toLowerCase();
      this.shift = e.shiftKey;
      if (k in kKeys) { this.held.add(k); e.preventDefault(); }
      else if (k === ' ' && !e.repeat) { this.actions.clutch(true); e.preventDefault(); }
      else if (k === 'enter' && !e.repeat) this.actions.engage();
      else if (k === 'escape') this.actions.stop();
      this.update();
    });
    window.addEventListener('keyup', (e) => {
      const k = e.key.toLowerCase();
      this.shift = e.shiftKey;
      this.held.delete(k);
      if (k === ' ') this.actions.clutch(false);
      this.update();
    });
    window.addEventListener('blur', () => { this.held.clear(); this.mouse = null; this.update(); });
  }

  installMouse() {
    const view = document.getElementById('view-main');
    // Ctrl+drag drives (the orbit controls take plain drags): capture it before them.
    view.addEventListener('pointerdown', (e) => {
      if (!e.ctrlKey) return;
      e.stopImmediatePropagation();
      e.preventDefault();
      this.mouse = { x0: e.clientX, y0: e.clientY, x: e.clientX, y: e.clientY, z: e.shiftKey };
      view.setPointerCapture(e.pointerId);
    }, { capture: true });
    view.addEventListener('pointermove', (e) => {
      if (!this.mouse) return;
      e.stopImmediatePropagation();
      this.mouse.x = e.clientX; this.mouse.y = e.clientY;
      this.update();
    }, { capture: true });
    const end = (e) => { if (this.mouse) { e.stopImmediatePropagation(); this.mouse = null; this.update(); } };
    view.addEventListener('pointerup', end, { capture: true });
    view.addEventListener('pointercancel', end, { capture: true });
  }

  // Called every animation frame: the gamepad has no events for its axes.
  pollGamepad() {
    const pads = navigator.getGamepads ? navigator.getGamepads() : [];
    const p = Array.from(pads).find((g) => g && g.connected);
    if (!p) return;
    const a = p.axes;
    this.pad.v = [dead(-(a[1] || 0)), dead(-(a[0] || 0)), dead(-(a[3] || 0))];
    this.pad.w = [0, 0, dead(-(a[2] || 0))];
    const pressed = p.buttons.map((b) => b.pressed);
    const rising = (i) => pressed[i] && !this.padButtons[i];
    if (rising(0)) this.actions.engage();
    if (pressed[1] !== !!this.padButtons[1]) this.actions.clutch(!!pressed[1]);
    if (rising(2)) this.actions.stop();
    this.padButtons = pressed;
    this.update();
  }

  drive() {
    const v = [0, 0, 0], w = [0, 0, 0];
    for (const k of this.held) {
      const [axis, sign] = kKeys[k];
      (this.shift ? w : v)[axis] += sign;
    }
    if (this.mouse) {
      const dx = (this.mouse.x - this.mouse.x0) / kMouseFullScale;
      const dy = (this.mouse.y - this.mouse.y0) / kMouseFullScale;
      if (this.mouse.z) { v[2] -= dy; w[2] -= dx; } else { v[0] -= dy; v[1] -= dx; }
    }
    for (let i = 0; i < 3; ++i) { v[i] = clamp(v[i] + this.pad.v[i]); w[i] = clamp(w[i] + this.pad.w[i]); }
    return { v, w };
  }

  update() {
    const d = this.drive();
    const text = JSON.stringify(d);
    if (text === this.last) return;
    this.last = text;
    this.send({ type: 'drive', v: d.v, w: d.w });
  }
}

// The console page: connects to the server's WebSocket, draws what it sends, and sends what the
// operator does. window.fictel exposes the latest state (for the browser tests and for anyone
// scripting the page).
import { SceneView } from './scene_view.js';
import { StripChart, drawHandle } from './plots.js';
import { DriveInput } from './input.js';

const kOperatorStates = ['Disabled', 'Aligning', 'Enabled', 'Clutched', 'Stopped'];
const kHoldReasons = ['following', 'no command yet', 'watchdog: command stream stale', 'not engaged',
  'not addressed', 'bad command', 'emergency stop latched'];
const kSwitchLabels = {
  force_control: 'FC (push along −z)', load_compensation: 'load compensation',
  postural_pd: 'postural PD', dynamics_compensation: 'dynamics compensation',
  haptic_feedback: 'haptic feedback (K_H)', limit_feedback: 'limit feedback (C_M)',
  velocity_mode: 'velocity mode', coordination: 'coordination (the handle moves the object)',
  relative_cartesian: 'relative Cartesian term',
};
const kArmSelections = { 1: 'arms-left', 2: 'arms-right', 3: 'arms-both' };

const $ = (id) => document.getElementById(id);
const state = { connected: false, scene: null, frame: null, frames: 0, errors: [], sent: 0 };
window.fictel = state;

let socket = null;
function send(message) {
  if (!socket || socket.readyState !== WebSocket.OPEN) return;
  socket.send(JSON.stringify(message));
  state.sent += 1;
}

const view = new SceneView($('scene-canvas'), {
  main: $('view-main'), front: $('view-front'), side: $('view-side'), top: $('view-top') });
state.view = view;
const charts = [
  new StripChart($('plot-force'), '|F| measured', 'N', ['#f66', '#c9f']),
  new StripChart($('plot-error'), 'tracking error', 'mm', ['#6cf', '#9f9']),
  new StripChart($('plot-delay'), 'round trip', 'ms', '#fc6'),
];

const actions = {
  engage: () => send({ type: 'button', name: 'engage', down: true }),
  clutch: (down) => { $('btn-clutch').classList.toggle('held', down); send({ type: 'button', name: 'clutch', down }); },
  stop: () => send({ type: 'button', name: 'stop', down: true }),
  reset: () => send({ type: 'button', name: 'reset', down: true }),
};
const drive = new DriveInput(send, actions);

$('btn-engage').addEventListener('click', actions.engage);
$('btn-stop').addEventListener('click', actions.stop);
$('btn-reset').addEventListener('click', actions.reset);
$('btn-clutch').addEventListener('pointerdown', () => actions.clutch(true));
$('btn-clutch').addEventListener('pointerup', () => actions.clutch(false));
$('btn-clutch').addEventListener('pointerleave', () => { if ($('btn-clutch').classList.contains('held')) actions.clutch(false); });
$('grasp').addEventListener('input', (e) => {
  $('grasp-value').textContent = Number(e.target.value).toFixed(2);
  send({ type: 'grasp', value: Number(e.target.value) });
});
$('force').addEventListener('input', (e) => {
  $('force-value').textContent = e.target.value;
  send({ type: 'force', value: Number(e.target.value) });
});

function sendLink() {
  const delay = Number($('link-delay').value), loss = Number($('link-loss').value);
  $('link-delay-value').textContent = delay;
  $('link-loss-value').textContent = loss;
  send({ type: 'link', delay_s: delay / 1000, loss: loss / 100 });
}
$('link-delay').addEventListener('input', sendLink);
// Two arms: which the handle moves (refused by the replica's side while coordination is on).
for (const [mask, id] of Object.entries(kArmSelections)) {
  $(id).addEventListener('change', () => {
    if ($(id).checked) send({ type: 'arms', left: (mask & 1) !== 0, right: (mask & 2) !== 0 });
  });
}
$('link-loss').addEventListener('input', sendLink);

function buildSwitches(names) {
  const box = $('switches');
  box.textContent = '';
  for (const name of names) {
    const label = document.createElement('label');
    const input = document.createElement('input');
    input.type = 'checkbox';
    input.id = `switch-${name}`;
    input.addEventListener('change', () => send({ type: 'switch', name, on: input.checked }));
    label.append(input, ' ', kSwitchLabels[name] || name);
    if (name === 'force_control') label.classList.add('drive-only'); // a script owns its FC
    box.append(label);
  }
}

// What one arm's view warns of (`who`: '' with one arm, 'left arm: ' with two).
function armWarnings(a, who) {
  const w = [];
  if (a.arm_status & 0x1) w.push(`${who}MA: limits reached (closest feasible step)`);
  if (a.arm_status & 0x8) w.push(`${who}torque limit clipped the command`);
  if (a.arm_status & 0x10) w.push(`${who}a joint is near its limit`);
  (a.joint_margin || []).forEach((m, i) => {
    if (m < 0.1) w.push(`${who}joint ${i + 1}: ${(100 * m).toFixed(0)} % of its half-range left before its limit`);
  });
  if (a.arm_status & 0x20 || a.tracking_lag_s > 0.05) {
    const d = a.weak_direction || [];
    const move = Math.hypot(d[0], d[1], d[2]) >= Math.hypot(d[3], d[4], d[5]);
    const v = (move ? d.slice(0, 3) : d.slice(3, 6)).map((x) => x.toFixed(2)).join(', ');
    w.push(`${who}near a singularity: the arm follows ${move ? 'along' : 'about'} [${v}] ` +
           `with a ${(1000 * a.tracking_lag_s).toFixed(0)} ms lag`);
  }
  if (a.envelope_nearest > -2 && a.envelope_clearance_m < 0.02) {
    const which = a.envelope_nearest === -1 ? "the workspace box's boundary" : `forbidden sphere ${a.envelope_nearest + 1}`;
    w.push(`${who}the tool is ${(100 * Math.max(0, a.envelope_clearance_m)).toFixed(1)} cm from ${which}`);
  }
  return w;
}

function warnings(f) {
  const w = [];
  if (f.plant_fault) w.push('plant fault: the arm is braked');
  if (f.replica_status & 0x2) w.push('watchdog: the replica holds (command stream stale)');
  if (f.replica_status & 0x10) w.push('emergency stop latched: reset, then engage');
  if (f.replica_status & 0x8) w.push('the replica refused the last command');
  const arms = f.arm_count === 2 ? [f, f.arm1] : [f];
  arms.forEach((a, i) => w.push(...armWarnings(a, arms.length === 2 ? `${armName(i)} arm: ` : '')));
  if (f.two_arm && f.master_switches.coordination && !f.two_arm.coordinated) {
    w.push('coordination asked: it starts once both arms follow the operator');
  }
  if (f.two_arm && f.two_arm.selection_refused > 0) {
    w.push(`${f.two_arm.selection_refused} arm selections refused: coordination moves both arms`);
  }
  if (f.qp_failures > 0) w.push(`MA: ${f.qp_failures} QP failures (each held the last feasible step)`);
  if (f.link_refused > 0) w.push(`${f.link_refused} link settings refused (beyond --max-delay)`);
  if (f.deadline_misses > 0) w.push(`${f.deadline_misses} cycles missed their 1 ms deadline`);
  return w;
}

function armName(i) {
  const arms = state.scene && state.scene.info.arms;
  return (arms && arms[i] && arms[i].name) || `arm ${i + 1}`;
}

const holdText = (a) => (a.holding ? `holding (${kHoldReasons[a.hold_reason] || a.hold_reason})` : 'following');

function showFrame(f) {
  view.update(f);
  const arms = f.arm_count === 2 ? [f, f.arm1] : [f];
  if (state.scene) {
    (state.scene.info.arms || []).forEach((info, i) => {
      if (arms[i]) view.tintJoints(info.joint_bodies, arms[i].joint_margin || []);
    });
  }
  $('time').textContent = f.t.toFixed(1);
  $('operator-state').textContent = kOperatorStates[f.operator_state] || f.operator_state;
  $('replica-state').textContent = arms.length === 2
    ? arms.map((a, i) => `${armName(i)} ${holdText(a)}`).join(', ')
    : holdText(f);
  if (f.two_arm) {
    const t = f.two_arm;
    const relative = f.master_switches.relative_cartesian
      ? `, relative term on (error ${(1000 * t.relative_error_m).toFixed(1)} mm)` : '';
    $('coordination-state').textContent = (t.coordinated ? 'coordinated' : 'independent') + relative;
    for (const [mask, id] of Object.entries(kArmSelections)) {
      const input = $(id);
      if (document.activeElement !== input) input.checked = Number(mask) === t.selected_arms;
      input.disabled = !!f.master_switches.coordination; // the handle moves the object
    }
  }
  $('delay').textContent = (1000 * f.one_way_delay_s).toFixed(0);
  $('rtt').textContent = (1000 * f.round_trip_s).toFixed(0);
  $('kh').textContent = f.k_h.toFixed(2);
  const ul = $('warnings');
  ul.textContent = '';
  for (const text of warnings(f)) { const li = document.createElement('li'); li.textContent = text; ul.append(li); }
  for (const [name, on] of Object.entries({ ...f.replica_switches, ...f.master_switches })) {
    const input = $(`switch-${name}`);
    if (input && document.activeElement !== input) input.checked = on;
  }
  charts[0].push(f.t, ...arms.map((a) => Math.hypot(a.wrench[0], a.wrench[1], a.wrench[2])));
  charts[1].push(f.t, ...arms.map((a) => 1000 * a.tracking_error_m));
  charts[2].push(f.t, 1000 * f.round_trip_s);
  $('felt').textContent = Math.hypot(...f.felt_force).toFixed(1);
  drawHandle($('handle'), f, state.scene ? state.scene.info.workspace_radius_m : 0.07);
}

function connect() {
  const scheme = location.protocol === 'https:' ? 'wss' : 'ws';
  socket = new WebSocket(`${scheme}://${location.host}/ws${location.search}`);
  socket.addEventListener('open', () => {
    state.connected = true;
    $('connection').textContent = 'connected';
    $('connection').className = 'ok';
    send({ type: 'grasp', value: Number($('grasp').value) });
  });
  socket.addEventListener('close', () => {
    state.connected = false;
    $('connection').textContent = 'disconnected: retrying';
    $('connection').className = 'bad';
    setTimeout(connect, 1000);
  });
  socket.addEventListener('message', (e) => {
    const m = JSON.parse(e.data);
    if (m.type === 'scene') {
      state.scene = m;
      document.body.classList.toggle('watching', !m.info.interactive);
      document.body.classList.toggle('two-arm', m.info.arm_count === 2);
      document.body.classList.toggle('no-operator', m.info.operator === false);
      view.build(m);
      $('scenario').textContent = m.info.scenario;
      $('link-delay').max = String(Math.round(1000 * m.info.max_delay_s));
      $('link-delay').value = String(Math.round(1000 * m.info.delay_s));
      $('link-loss').value = String(Math.round(100 * m.info.loss));
      $('link-delay-value').textContent = $('link-delay').value;
      $('link-loss-value').textContent = $('link-loss').value;
      buildSwitches(m.info.switches);
    } else if (m.type === 'frame') {
      state.frame = m;
      state.frames += 1;
      showFrame(m);
    } else if (m.type === 'error') {
      state.errors.push(m.message);
      console.warn('console:', m.message);
    }
  });
}

function animate() {
  drive.pollGamepad();
  view.render();
  for (const c of charts) c.draw();
  requestAnimationFrame(animate);
}

connect();
requestAnimationFrame(animate);

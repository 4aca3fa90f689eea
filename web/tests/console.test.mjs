// The console in a real browser (Debian's chromium-headless-shell, WebGL in software) against
// `fictel console`: the 3D view draws the arm, a button and a switch clicked in the page reach the
// replica, and a keyboard drive moves the replica's tool by the amount it asks for.
// Env: as helpers.mjs says.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { spawn } from 'node:child_process';
import { join } from 'node:path';
import { artifacts, changedShare, cli, launchBrowser, mainViewPixels, sleep, startConsole, startRun, stopConsole } from './helpers.mjs';

let server, browser, page;
const recording = join(artifacts, 'session.yaml');
let driven = null; // the keyboard test's tool displacement, for the replay
const frame = () => page.evaluate(() => window.fictel.frame);

describe('fictel console in the browser', () => {
  before(async () => {
    assert.ok(cli, 'FICTEL_CLI names the fictel binary');
    server = await startConsole(['contact', '--record', recording]);
    browser = await launchBrowser();
    page = await browser.newPage({ viewport: { width: 1000, height: 640 } });
    page.on('pageerror', (e) => console.log('page error:', e.message));
    await page.goto(server.url);
    await page.waitForFunction(() => window.fictel.scene && window.fictel.frames > 3, null, { timeout: 30000 });
  });

  after(async () => {
    if (browser) await browser.close();
    if (server) await stopConsole(server); // the recording is complete once it has stopped
  });

  test('the 3D view is drawn and shows the arm', async () => {
    await page.screenshot({ path: join(artifacts, 'console.png'), timeout: 60000 });
    const withArm = await mainViewPixels(page);
    // Not blank: many distinct colours, not only the background.
    const colours = new Set();
    for (let i = 0; i < withArm.length; i += 4 * 7) colours.add((withArm[i] << 16) | (withArm[i + 1] << 8) | withArm[i + 2]);
    assert.ok(colours.size > 50, `only ${colours.size} colours in the main view`);
    // The arm: hiding the Panda's bodies (every body but the world's) changes a good part of the view.
    await page.evaluate(() => window.fictel.view.bodies.forEach((b, i) => { if (i > 0) b.visible = false; }));
    const withoutArm = await mainViewPixels(page);
    await page.evaluate(() => window.fictel.view.bodies.forEach((b) => { b.visible = true; }));
    const share = changedShare(withArm, withoutArm);
    console.log(`view: ${colours.size} colours sampled, the arm covers ${(100 * share).toFixed(1)} % of it`);
    assert.ok(share > 0.03, `the arm covers ${(100 * share).toFixed(1)} % of the main view`);
    const scene = await page.evaluate(() => window.fictel.scene);
    assert.ok(scene.geoms.length >= 20, `${scene.geoms.length} geoms from the MJCF`);
  });

  test('the emergency stop clicked in the page latches on the replica, and its reset clears it', async () => {
    await page.click('#btn-stop');
    await page.waitForFunction(() => (window.fictel.frame.replica_status & 0x10) !== 0 && window.fictel.frame.hold_reason === 6,
                               null, { timeout: 10000 });
    assert.equal((await frame()).operator_state, 4); // Stopped
    await page.screenshot({ path: join(artifacts, 'console-stopped.png'), timeout: 60000 });
    await page.click('#btn-reset');
    await page.waitForFunction(() => (window.fictel.frame.replica_status & 0x10) === 0, null, { timeout: 10000 });
    assert.equal((await frame()).operator_state, 0); // Disabled: engage again
  });

  test('a switch clicked in the page reaches the replica', async () => {
    assert.equal((await frame()).replica_switches.postural_pd, true);
    await page.click('#switch-postural_pd');
    await page.waitForFunction(() => window.fictel.frame.replica_switches.postural_pd === false, null, { timeout: 10000 });
    await page.click('#switch-postural_pd');
    await page.waitForFunction(() => window.fictel.frame.replica_switches.postural_pd === true, null, { timeout: 10000 });
  });

  test('the link delay set in the page is the delay the link then has', async () => {
    await page.locator('#link-delay').fill('300');
    await page.waitForFunction(() => window.fictel.frame.link_delay_s === 0.3 &&
                               Math.abs(window.fictel.frame.one_way_delay_s - 0.3) < 0.01, null, { timeout: 10000 });
    await page.locator('#link-delay').fill('50');
    await page.waitForFunction(() => Math.abs(window.fictel.frame.one_way_delay_s - 0.05) < 0.01, null, { timeout: 10000 });
    console.log(`link: one way ${(1000 * (await frame()).one_way_delay_s).toFixed(1)} ms after 300 → 50 ms`);
  });

  test('a keyboard drive moves the replica tool by the expected amount', async () => {
    await page.keyboard.press('Enter'); // the engage gesture
    await page.waitForFunction(() => window.fictel.frame.operator_state === 2 && !window.fictel.frame.holding,
                               null, { timeout: 10000 });
    await sleep(1000);
    const info = (await page.evaluate(() => window.fictel.scene.info));
    const start = await frame();
    await page.keyboard.down('a'); // +y of the device (= of the replica's world)
    await sleep(1000);
    await page.keyboard.up('a');
    await sleep(2000); // the link's delay and the arm's settling
    const end = await frame();
    const intentDy = end.intent_p[1] - start.intent_p[1];
    const toolD = end.tcp_p.map((v, i) => v - start.tcp_p[i]);
    const expected = info.drive_speed_m_s * 1.0; // full speed for the key's second
    console.log(`drive: hand ${(1000 * intentDy).toFixed(1)} mm in y (expected ${(1000 * expected).toFixed(1)}), ` +
                `tool [${toolD.map((v) => (1000 * v).toFixed(1)).join(', ')}] mm`);
    await page.screenshot({ path: join(artifacts, 'console-driven.png'), timeout: 60000 });
    assert.ok(Math.abs(intentDy - expected) < 0.3 * expected, `the hand moved ${intentDy} m, expected ≈ ${expected}`);
    driven = { start: start.t, tool: toolD };
    const wanted = info.translation_scale * intentDy;
    assert.ok(Math.abs(toolD[1] - wanted) < 0.005, `the tool moved ${toolD[1]} m in y, the hand asked ${wanted}`);
    assert.ok(Math.abs(toolD[0]) < 0.005 && Math.abs(toolD[2]) < 0.005, `the tool strayed: ${toolD}`);
  });
});

describe('fictel run --console: a scripted run shown live', () => {
  test('the page shows the run as it goes, paced to the wall clock, and the run ends by itself', async () => {
    assert.ok(cli, 'FICTEL_CLI names the fictel binary');
    const run = await startRun(['free-space', '--out', join(artifacts, 'live-run'), '--set', 'teleop.duration=8']);
    const url = run.url;
    const b = await launchBrowser();
    try {
      const p = await b.newPage({ viewport: { width: 1000, height: 640 } });
      await p.goto(url);
      await p.waitForFunction(() => window.fictel.frame, null, { timeout: 30000 });
      assert.equal(await p.evaluate(() => window.fictel.scene.info.interactive), false);
      assert.equal(await p.evaluate(() => getComputedStyle(document.getElementById('btn-engage')).display), 'none');
      const t0 = await p.evaluate(() => window.fictel.frame.t);
      const wall0 = Date.now();
      await sleep(2000);
      const t1 = await p.evaluate(() => window.fictel.frame.t);
      const rate = (t1 - t0) / ((Date.now() - wall0) / 1000);
      console.log(`live run: ${rate.toFixed(2)} simulated s per wall-clock s`);
      // Paced: never ahead of the wall clock (a loaded machine may hold it behind).
      assert.ok(rate > 0.02 && rate < 1.15, `the run advanced ${rate} s per s (paced: ≤ 1)`);
      await p.screenshot({ path: join(artifacts, 'console-live-run.png'), timeout: 60000 });
    } finally {
      await b.close();
    }
    assert.equal(await run.exited, 0);
    const summary = run.summary();
    assert.equal(summary.completed, true);
    assert.ok(summary.console.server.frames_sent > 10, JSON.stringify(summary.console));
  });
});

describe('a recorded console session, replayed', () => {
  test('fictel run contact --operator-from replays the hand: the tool moves as it did', async () => {
    assert.ok(driven, 'the keyboard test ran and recorded');
    const run = (extra) => new Promise((resolve) => {
      const out = join(artifacts, `replay${extra.length ? '-' + extra[1].split('=')[1] : ''}`);
      const child = spawn(cli, ['run', 'contact', '--operator-from', recording, '--quiet', '--force', '--out', out, ...extra],
                          { stdio: ['ignore', 'pipe', 'inherit'] });
      let stdout = '';
      child.stdout.on('data', (d) => { stdout += d; });
      child.on('exit', (code) => resolve({ code, summary: JSON.parse(stdout.slice(stdout.indexOf('{'))), out }));
    });
    const replay = await run([]);
    assert.equal(replay.code, 0);
    assert.equal(replay.summary.completed, true);
    // The page's STOP and Reset, the postural PD's two clicks and the two delays were recorded
    // with the hand, and the replay applied them.
    console.log(`replay: operator controls ${JSON.stringify(replay.summary.operator_controls)}`);
    assert.ok(replay.summary.operator_controls.changes >= 6, JSON.stringify(replay.summary.operator_controls));
    // The replayed tool's path at the keyboard test's times: from its log (t, x, y, z columns).
    const { readFileSync } = await import('node:fs');
    const rows = readFileSync(join(replay.out, 'log.csv'), 'utf8').trim().split('\n');
    const header = rows[0].split(',');
    const col = (name) => header.indexOf(name);
    const [it, iy] = ['time', 'y'].map(col);
    assert.ok(it >= 0 && iy >= 0, `log columns: ${header.slice(0, 12)}`);
    const at = (t) => rows.slice(1).map((r) => r.split(',').map(Number)).find((r) => r[it] >= t - 1e-9);
    const a = at(driven.start), b = at(driven.start + 3.0);
    const dy = b[iy] - a[iy];
    console.log(`replay: the tool moved ${(1000 * dy).toFixed(1)} mm in y (live: ${(1000 * driven.tool[1]).toFixed(1)} mm)`);
    assert.ok(Math.abs(dy - driven.tool[1]) < 0.002, `replayed ${dy} m, live ${driven.tool[1]} m`);
    // Against another feedback method: the same hand, another controller.
    const direct = await run(['--set', 'master.feedback.method=direct']);
    assert.equal(direct.code, 0);
    assert.equal(direct.summary.completed, true);
  });
});

describe('the residual range of motion as cues', () => {
  test('near a singularity the page draws the weak direction and warns; the envelope is drawn', async () => {
    // Joint 4 opened to −0.5 rad from the home posture: the wrist over joint 1's axis.
    const s = await startConsole(['free-space', '--set', 'plant.initial_q=[0, 0, 0, -0.5, 0, 1.5707963, 0.7853982]',
                                  '--set', 'safety.forbidden_spheres=[[0.3, 0.3, 0.3, 0.05]]']);
    const b = await launchBrowser();
    try {
      const p = await b.newPage({ viewport: { width: 1000, height: 640 } });
      p.on('pageerror', (e) => console.log('page error:', e.message));
      await p.goto(s.url);
      await p.waitForFunction(() => window.fictel.scene && window.fictel.frame && window.fictel.frame.tracking_lag_s > 0.3,
                              null, { timeout: 30000 });
      const lag = await p.evaluate(() => window.fictel.frame.tracking_lag_s);
      await p.waitForFunction(() => [...document.querySelectorAll('#warnings li')].some((li) => li.textContent.includes('near a singularity')),
                              null, { timeout: 10000 });
      const cue = await p.evaluate(() => ({ arrow: window.fictel.view.overlays.weakPlus.visible,
                                            spheres: (window.fictel.view.envelopeSpheres || []).length,
                                            flagged: (window.fictel.frame.arm_status & 0x20) !== 0 }));
      console.log(`singularity: lag ${(1000 * lag).toFixed(0)} ms, ${JSON.stringify(cue)}`);
      assert.deepEqual(cue, { arrow: true, spheres: 1, flagged: true });
      await p.screenshot({ path: join(artifacts, 'console-singularity.png'), timeout: 60000 });
    } finally {
      await b.close();
      await stopConsole(s);
    }
  });
});

// The two-arm console in a real browser against `fictel console bimanual-teleop` (one device, two
// Pandas): both arms are drawn, the arm selected in the page is the one the keyboard moves, the
// coordination switch clicked in the page starts the two-arm MA (and locks the selection to both
// arms), and STOP latches both arms; a scripted two-arm run is shown live. Env: as helpers.mjs
// says.
import { after, before, describe, test } from 'node:test';
import assert from 'node:assert/strict';
import { join } from 'node:path';
import { artifacts, changedShare, cli, launchBrowser, mainViewPixels, sleep, startConsole, startRun, stopConsole } from './helpers.mjs';

let server, browser, page;
const frame = () => page.evaluate(() => window.fictel.frame);

// Holds a key for `ms` and waits for the link and the arm to settle.
async function hold(key, ms) {
  await page.keyboard.down(key);
  await sleep(ms);
  await page.keyboard.up(key);
  await sleep(2000);
}

describe('fictel console with two arms', () => {
  before(async () => {
    assert.ok(cli, 'FICTEL_CLI names the fictel binary');
    server = await startConsole(['bimanual-teleop']);
    browser = await launchBrowser();
    page = await browser.newPage({ viewport: { width: 1000, height: 640 } });
    page.on('pageerror', (e) => console.log('page error:', e.message));
    await page.goto(server.url);
    await page.waitForFunction(() => window.fictel.scene && window.fictel.frames > 3, null, { timeout: 30000 });
  });

  after(async () => {
    if (browser) await browser.close();
    if (server) await stopConsole(server);
  });

  test('both arms are drawn, each where the frame says', async () => {
    const info = await page.evaluate(() => window.fictel.scene.info);
    assert.equal(info.arm_count, 2);
    assert.deepEqual(info.arms.map((a) => a.name), ['left', 'right']);
    const f = await frame();
    assert.equal(f.arm_count, 2);
    assert.ok(Math.abs((f.tcp_p[1] - f.arm1.tcp_p[1]) - 0.1) < 0.005, `the hands ${f.tcp_p} and ${f.arm1.tcp_p}`);
    await page.screenshot({ path: join(artifacts, 'console-two-arm.png'), timeout: 60000 });
    const all = await mainViewPixels(page);
    // Each arm: hiding its bodies (by the MJCF's names) changes a good part of the view.
    for (const side of ['left', 'right']) {
      await page.evaluate((prefix) => {
        const names = window.fictel.scene.bodies;
        window.fictel.view.bodies.forEach((b, i) => { b.visible = !names[i].startsWith(prefix); });
      }, `${side}_`);
      const without = await mainViewPixels(page);
      await page.evaluate(() => window.fictel.view.bodies.forEach((b) => { b.visible = true; }));
      const share = changedShare(all, without);
      console.log(`view: the ${side} arm covers ${(100 * share).toFixed(1)} % of it`);
      assert.ok(share > 0.02, `the ${side} arm covers ${(100 * share).toFixed(1)} % of the main view`);
    }
    assert.equal(await page.evaluate(() => getComputedStyle(document.getElementById('arm-select')).display), 'block');
    assert.equal(await page.evaluate(() => window.fictel.view.armOverlays.filter((o) => o.target.visible).length), 2);
  });

  test('the arm selected in the page is the one the keyboard moves', async () => {
    await page.keyboard.press('Enter'); // the engage gesture
    await page.waitForFunction(() => window.fictel.frame.operator_state === 2 && !window.fictel.frame.holding &&
                               !window.fictel.frame.arm1.holding, null, { timeout: 10000 });
    await page.click('#arms-right');
    await page.waitForFunction(() => window.fictel.frame.two_arm.selected_arms === 2, null, { timeout: 10000 });
    await sleep(500);
    const info = await page.evaluate(() => window.fictel.scene.info);
    const start = await frame();
    await hold('d', 1000); // −y of the device: the right hand away from the box
    const end = await frame();
    const left = end.tcp_p.map((v, i) => v - start.tcp_p[i]);
    const right = end.arm1.tcp_p.map((v, i) => v - start.arm1.tcp_p[i]);
    const asked = info.translation_scale * (end.intent_p[1] - start.intent_p[1]);
    console.log(`right arm selected: hand ${(1000 * asked).toFixed(1)} mm in y, right tool ` +
                `[${right.map((v) => (1000 * v).toFixed(1)).join(', ')}] mm, left tool ` +
                `[${left.map((v) => (1000 * v).toFixed(1)).join(', ')}] mm`);
    await page.screenshot({ path: join(artifacts, 'console-two-arm-right.png'), timeout: 60000 });
    // The key's second on the wall clock is the hand's only roughly (a loaded machine); what is
    // tested is that the selected tool follows the hand and the other does not move.
    assert.ok(Math.abs(asked + info.drive_speed_m_s) < 0.5 * info.drive_speed_m_s, `the hand moved ${asked} m`);
    assert.ok(Math.abs(right[1] - asked) < 0.005, `the right tool moved ${right[1]} m in y, the hand asked ${asked}`);
    assert.ok(Math.hypot(...left) < 0.003, `the left tool moved ${left}`);
    await hold('a', 1000); // and back
  });

  test('coordination clicked in the page starts the two-arm MA and takes both arms', async () => {
    await page.click('#switch-coordination');
    await page.waitForFunction(() => window.fictel.frame.two_arm.coordinated && window.fictel.frame.two_arm.selected_arms === 3,
                               null, { timeout: 10000 });
    await page.waitForFunction(() => window.fictel.frame.master_switches.coordination === true, null, { timeout: 10000 });
    const state = await page.evaluate(() => ({
      selectorLocked: document.getElementById('arms-left').disabled,
      objectShown: window.fictel.view.objectTarget.visible,
      status: document.getElementById('coordination-state').textContent }));
    console.log(`coordination: ${JSON.stringify(state)}`);
    assert.equal(state.selectorLocked, true);
    assert.equal(state.objectShown, true);
    assert.match(state.status, /^coordinated/);
    await page.screenshot({ path: join(artifacts, 'console-two-arm-coordinated.png'), timeout: 60000 });
    await page.click('#switch-coordination');
    await page.waitForFunction(() => !window.fictel.frame.two_arm.coordinated, null, { timeout: 10000 });
  });

  test('STOP clicked in the page latches both arms, and its reset clears it', async () => {
    await page.click('#btn-stop');
    await page.waitForFunction(() => (window.fictel.frame.replica_status & 0x10) !== 0 &&
                               window.fictel.frame.hold_reason === 6 && window.fictel.frame.arm1.hold_reason === 6,
                               null, { timeout: 10000 });
    assert.match(await page.evaluate(() => document.getElementById('replica-state').textContent), /left holding.*right holding/);
    await page.click('#btn-reset');
    await page.waitForFunction(() => (window.fictel.frame.replica_status & 0x10) === 0, null, { timeout: 10000 });
    assert.equal((await frame()).operator_state, 0); // Disabled: engage again
  });
});

describe('fictel run bimanual-teleop --console: a scripted two-arm run shown live', () => {
  test('the page shows both arms and the script switching coordination on; the run ends by itself', async () => {
    assert.ok(cli, 'FICTEL_CLI names the fictel binary');
    const run = await startRun(['bimanual-teleop', '--out', join(artifacts, 'live-two-arm-run')]);
    const url = run.url;
    const b = await launchBrowser();
    try {
      const p = await b.newPage({ viewport: { width: 1000, height: 640 } });
      await p.goto(url);
      await p.waitForFunction(() => window.fictel.frame, null, { timeout: 30000 });
      const info = await p.evaluate(() => window.fictel.scene.info);
      assert.equal(info.interactive, false);
      assert.equal(info.arm_count, 2);
      // The script switches coordination on at 1 s and lifts the box from 2.5 s.
      await p.waitForFunction(() => window.fictel.frame.two_arm.coordinated && window.fictel.frame.t > 4,
                              null, { timeout: 60000 });
      const f = await p.evaluate(() => window.fictel.frame);
      console.log(`live two-arm run: t ${f.t.toFixed(1)} s, coordinated, object target z ${(1000 * f.two_arm.object_target_p[2]).toFixed(0)} mm`);
      assert.ok(f.arm1 && f.arm1.tcp_p.length === 3);
      await p.screenshot({ path: join(artifacts, 'console-live-two-arm.png'), timeout: 60000 });
    } finally {
      await b.close();
    }
    assert.equal(await run.exited, 0);
    const summary = run.summary();
    assert.equal(summary.completed, true);
    assert.equal(summary.held, true, 'the box was carried as without the console');
    assert.ok(summary.console.server.frames_sent > 10, JSON.stringify(summary.console));
  });
});

describe('fictel run bimanual-lift --console: a run without an operator, watched', () => {
  test('the page shows both arms and no operator; STOP in the page ends the run', async () => {
    assert.ok(cli, 'FICTEL_CLI names the fictel binary');
    // Long enough that the page's STOP, not the end, ends it (a screenshot in software is slow).
    const run = await startRun(['bimanual-lift', '--out', join(artifacts, 'live-lift'), '--set', 'lift.duration=120']);
    const url = run.url;
    const b = await launchBrowser();
    try {
      const p = await b.newPage({ viewport: { width: 1000, height: 640 } });
      await p.goto(url);
      // The lift coordinates the arms on its own schedule.
      await p.waitForFunction(() => window.fictel.frame && window.fictel.frame.two_arm.coordinated, null, { timeout: 60000 });
      const seen = await p.evaluate(() => ({
        operator: window.fictel.scene.info.operator,
        arms: window.fictel.frame.arm_count,
        handShown: getComputedStyle(document.getElementById('hand')).display !== 'none',
        note: getComputedStyle(document.getElementById('no-operator')).display !== 'none',
        switches: document.querySelectorAll('#switches input').length }));
      console.log(`watched lift: ${JSON.stringify(seen)}`);
      assert.deepEqual(seen, { operator: false, arms: 2, handShown: false, note: true, switches: 0 });
      await p.screenshot({ path: join(artifacts, 'console-watched-lift.png'), timeout: 60000 });
      await p.click('#btn-stop');
      assert.equal(await run.exited, 3); // interrupted: not completed
    } finally {
      await b.close();
    }
    const summary = run.summary();
    assert.equal(summary.completed, false);
    assert.equal(summary.interrupted, true);
    assert.ok(summary.sim_seconds < 120, `stopped at ${summary.sim_seconds} s of 120`);
  });
});

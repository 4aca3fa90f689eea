// What the console's browser tests share: the binary, the browser, starting a console and reading
// the main view's pixels. Env: FICTEL_CLI (the fictel binary), CHROMIUM (default
// /usr/bin/chromium-headless-shell), FICTEL_CONSOLE_ARTIFACTS (where the screenshots go).
import { spawn } from 'node:child_process';
import { mkdirSync } from 'node:fs';
import { chromium } from 'playwright-core';

export const cli = process.env.FICTEL_CLI;
export const browserPath = process.env.CHROMIUM || '/usr/bin/chromium-headless-shell';
export const artifacts = process.env.FICTEL_CONSOLE_ARTIFACTS || 'console-artifacts';
mkdirSync(artifacts, { recursive: true });

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

export function launchBrowser() {
  return chromium.launch({ executablePath: browserPath, args: ['--enable-unsafe-swiftshader'] });
}

// Starts `fictel console` on a free port and resolves its URL from the line it prints.
export function startConsole(args) {
  return new Promise((resolve, reject) => {
    const child = spawn(cli, ['console', ...args, '--port', '0', '--duration', '600'],
                        { stdio: ['ignore', 'pipe', 'inherit'] });
    let out = '';
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/console: (http:\/\/\S+)/);
      if (m) resolve({ child, url: m[1] });
    });
    child.on('exit', (code) => reject(new Error(`fictel console exited (${code}) before listening: ${out}`)));
  });
}

// Starts `fictel run ARGS --console --port 0 --quiet --force` and resolves, once it listens, to
// {url, exited: a promise of the exit code, summary(): the JSON summary it printed}.
export function startRun(args) {
  const child = spawn(cli, ['run', ...args, '--console', '--port', '0', '--quiet', '--force'],
                      { stdio: ['ignore', 'pipe', 'inherit'] });
  let stdout = '';
  const exited = new Promise((resolve) => child.on('exit', (code) => resolve(code)));
  return new Promise((resolve, reject) => {
    child.stdout.on('data', (d) => {
      stdout += d;
      const m = stdout.match(/console: (http:\/\/\S+)/);
      if (m) resolve({ url: m[1], exited, summary: () => JSON.parse(stdout.slice(stdout.indexOf('{'))) });
    });
    child.on('exit', (code) => reject(new Error(`fictel run exited (${code}) before listening: ${stdout}`)));
  });
}

// Stops a console started above (SIGINT, as Ctrl-C) and waits for it to exit.
export async function stopConsole(server) {
  const exited = new Promise((resolve) => server.child.on('exit', resolve));
  server.child.kill('SIGINT');
  return exited;
}

// The main view's pixels (the renderer keeps its drawing buffer), rendered now.
export async function mainViewPixels(page) {
  return page.evaluate(() => {
    window.fictel.view.render();
    const canvas = document.getElementById('scene-canvas');
    const r = document.getElementById('view-main').getBoundingClientRect();
    const base = canvas.getBoundingClientRect();
    const k = canvas.width / base.width;
    const copy = document.createElement('canvas');
    copy.width = Math.floor(r.width * k); copy.height = Math.floor(r.height * k);
    copy.getContext('2d').drawImage(canvas, (r.left - base.left) * k, (r.top - base.top) * k,
                                    copy.width, copy.height, 0, 0, copy.width, copy.height);
    return Array.from(copy.getContext('2d').getImageData(0, 0, copy.width, copy.height).data);
  });
}

// The share of pixels that differ clearly between two renderings of the same view.
export function changedShare(a, b) {
  let changed = 0;
  for (let i = 0; i < a.length; i += 4) {
    if (Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) > 30) ++changed;
  }
  return changed / (a.length / 4);
}

// The demo page: start the render thread, then build the page around it.
import './ui/style.css';
import { installAutomation, registerPanel } from './ui/automation';
import { Presenter } from './engine/page/present';
import { Renderer } from './engine/page/renderer';
import { studentHost } from './engine/page/student-host';
import { isolatePage } from './isolation';
import { Demo } from './ui/demo';
import { makeFoldable } from './ui/side-panels';

async function start() {
  await isolatePage();
  const root = document.getElementById('app')!;
  // The code panel (CodeMirror, acorn) and its starters load while the render thread starts.
  const panelModule = Promise.all([import('./panel/panel'), import('./panel/starters')]);
  // Shared memory needs a cross-origin isolated page (COOP/COEP headers, or the
  // service worker's); without it the plain build, and frames travel by transfer.
  const shared = self.crossOriginIsolated === true && typeof SharedArrayBuffer !== 'undefined';
  const renderer = new Renderer();
  const canvas = document.createElement('canvas');
  canvas.id = 'view';
  const presenter = new Presenter(canvas, renderer);
  const info = await renderer.init(new URL('wasm/', document.baseURI).href, document.baseURI, shared);
  presenter.path = info.path;
  const demo = new Demo(root, canvas, renderer, presenter, info);
  // The student-code panel, beside the picture (below it on narrow screens).
  const app = root.querySelector<HTMLElement>('.app')!;
  const [{ mountPanel }, { STARTERS }] = await panelModule;
  const code = mountPanel(app, studentHost(renderer, presenter), { starters: STARTERS });
  app.prepend(code.element);
  app.classList.add('with-code');
  makeFoldable(app, code.element, 'code');
  makeFoldable(app, app.querySelector<HTMLElement>('.settings-panel')!, 'settings');
  registerPanel(code);
  const names = info.models.map((m) => m.name);
  // The paper's bunny when this deployment has it. A failure shows in the error box.
  await demo
    .load(names.includes('bunny') ? 'bunny' : 'teapot')
    .catch(() => demo.load('teapot'))
    .catch(() => {});
  return { demo, info };
}

const started = start();
started.catch((error) => {
  const message = error instanceof Error ? error.message : String(error);
  document.getElementById('app')!.innerHTML = '';
  const box = document.createElement('div');
  box.className = 'fatal';
  box.setAttribute('role', 'alert');
  box.textContent = `Easel could not start: ${message}`;
  document.getElementById('app')!.append(box);
  console.error(error);
});
installAutomation(started);

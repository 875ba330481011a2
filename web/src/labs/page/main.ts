// The labs page: the index at labs.html, a lab at labs.html#/<nn>-<name>. A lab
// owns a render thread and a check thread, so moving between them loads the page
// afresh.
import '../../ui/style.css';
import './labs.css';
import { isolatePage } from '../../isolation';
import { BUILT, findLab } from '../catalog';
import { LabChecker } from '../checker';
import { installLabAutomation, type LabPageControls } from './automation';
import { mountIndex } from './index-view';
import { mountLab } from './lab-view';

async function start(): Promise<void> {
  await isolatePage();
  const root = document.getElementById('app')!;
  const checker = new LabChecker(new URL('wasm/', document.baseURI).href);
  const route = decodeURIComponent(location.hash.replace(/^#\/?/, ''));
  const lab = route ? findLab(route) : undefined;
  let page: LabPageControls | null = null;
  if (lab) {
    document.title = `Lab ${lab.number}: ${lab.title} · Easel`;
    page = await mountLab(root, lab, checker);
  } else {
    if (route) console.warn(`no lab '${route}'; the labs are ${BUILT.map((l) => l.number).join(', ')}`);
    mountIndex(root);
  }
  installLabAutomation(Promise.resolve(), checker, page);
}

window.addEventListener('hashchange', () => location.reload());
start().catch((error) => {
  const box = document.createElement('div');
  box.className = 'fatal';
  box.setAttribute('role', 'alert');
  box.textContent = `The lab could not start: ${error instanceof Error ? error.message : String(error)}`;
  document.getElementById('app')!.replaceChildren(box);
  console.error(error);
});

// One lab's page: its instructions on the left, the running picture with the
// checks under it in the middle, the code panel on the right. The picture is the
// lab's own scene, animated in the render thread; the stages the lab does not ask
// for run the reference unless the student switches theirs in. The checks run in
// a thread of their own (checker.ts), on demand and after every Run that
// compiled, and what passes is saved beside the code. A click on a pixel of a
// check's picture tells its story in the check's frame (check-inspector.ts).
import type { CheckResult } from '../lab-check';
import { Presenter } from '../../engine/page/present';
import { Renderer } from '../../engine/page/renderer';
import { studentHost } from '../../engine/page/student-host';
import { HELPERS } from '../../panel/helpers-starter';
import type { StageHost } from '../../engine/stage-host';
import { STAGES, type StageName } from '../../engine/core';
import { LAB_BACKGROUND, type LabScene } from '../../engine/lab-scene';
import type { CameraOptions } from '../../engine/options';
import type { PanelHandle } from '../../panel/panel';
import { h } from '../../ui/dom';
import { OrbitControls } from '../../ui/orbit-controls';
import { FrameBar } from '../../ui/frame-bar';
import { Inspector } from '../../ui/inspector';
import type { BuiltLab } from '../catalog';
import type { LabChecker } from '../checker';
import { loadProgress, progressOf, saveProgress } from '../progress';
import { browserStorage } from '../../panel/storage';
import type { LabPageControls } from './automation';
import { renderInstructions } from './markdown';
import { turnByStudent } from './student-orbit';
import { ShapesInPicture } from './student-shapes';
import { CheckList } from './results';
import { CheckInspector, CheckStories } from './check-inspector';

const FIGURES = import.meta.glob('../*/figures/*.svg', { query: '?url', import: 'default', eager: true }) as Record<
  string,
  string
>;
const SIZE = { width: 640, height: 400 };

export async function mountLab(root: HTMLElement, lab: BuiltLab, checker: LabChecker): Promise<LabPageControls> {
  const key = lab.key;
  const panelModule = import('../../panel/panel');
  const renderer = new Renderer();
  const canvas = h('canvas', { id: 'view', tabindex: 0, 'aria-label': `The lab's scene; drag to turn the camera` });
  const presenter = new Presenter(canvas, renderer);
  const info = await renderer.init(
    new URL('wasm/', document.baseURI).href,
    document.baseURI,
    self.crossOriginIsolated === true,
  );
  presenter.path = info.path;

  const frameBar = new FrameBar();
  presenter.onPresent((frame, _ms, time) => frameBar.add(frame, time));
  const orbit = new OrbitControls(canvas);
  orbit.onChange = (camera) => void renderer.set({ camera });
  /** A scene in the picture, the camera fitted to it (the view R goes back to), or put where the lab says. */
  const showScene = async (scene: LabScene, camera?: CameraOptions): Promise<void> => {
    const loaded = await renderer.loadScene(scene);
    orbit.fit(loaded.bounds);
    orbit.flush();
    if (!camera) return;
    orbit.setCamera(camera);
    await renderer.set({ camera: orbit.camera() });
  };
  await showScene(lab.scene, lab.view.camera);
  await renderer.set({ ...SIZE, background: LAB_BACKGROUND, ...lab.view });

  const stories = new CheckStories(lab, checker);
  const checks = new CheckList(
    lab.checks,
    loadProgress(browserStorage, key),
    () => void runChecks(),
    (at) => checkInspector.open(at),
  );
  const text = h('article', { class: 'lab-text', id: 'lab-text' });
  text.innerHTML = renderInstructions(lab.instructions, (name) => FIGURES[`../${key}/figures/${name}`]);
  // What the picture shows of the student's own functions, and why not where it does not.
  const note = lab.drag || lab.shapes ? h('p', { class: 'lab-note', id: 'picture-note', role: 'status' }) : null;
  const say = (text: string): void => {
    if (note) note.textContent = text;
  };
  const frame = h('div', { class: 'frame' }, canvas);
  // The pixel inspector, as in the demo: I or the button freezes the picture, a click tells a pixel's story.
  const inspector = new Inspector(canvas, frame, {
    renderer,
    orbit,
    continuous: () => renderer.continuous,
    setContinuous: (on) => renderer.run(on),
  });
  presenter.onPresent(() => inspector.shown());
  const checkInspector = new CheckInspector(stories, checks, inspector, lab.stages);
  const keys = h('div', { class: 'lab-picture-keys' }, inspector.button);
  const picture = h('div', { class: 'lab-picture' }, frameBar.element, frame, keys, note);
  if (lab.drag) turnByStudent(orbit, renderer, lab.drag, say);
  const host = studentHost(renderer, presenter);
  const shapes = lab.shapes
    ? new ShapesInPicture(lab.shapes, {
        renderer,
        host,
        say,
        base: lab.scene.shape,
        show: showScene,
        back: () => showScene(lab.scene, lab.view.camera),
      })
    : null;
  const refreshPicture = () => shapes?.refresh();
  refreshPicture();
  host.on((event) => event.type !== 'profile' && refreshPicture());
  const codeSlot = h('div', { class: 'lab-code' });
  root.append(
    h(
      'div',
      { class: 'lab-page' },
      h(
        'header',
        { class: 'lab-bar' },
        h('a', { href: './labs.html', class: 'lab-back' }, '← All labs'),
        h('h1', {}, `Lab ${lab.number} · ${lab.title}`),
        lab.paper ? h('span', { class: 'lab-paper' }, `the paper's ${lab.paper}`) : null,
      ),
      text,
      h('section', { class: 'lab-work' }, picture, checks.element),
      codeSlot,
    ),
    inspector.panel,
    checkInspector.panel,
  );

  let panel: PanelHandle | null = null;
  let running: Promise<CheckResult[]> | null = null;
  let again = false;
  const runChecks = async (): Promise<CheckResult[]> => {
    if (running) {
      again = true; // one more run, with the code as it is then
      return running;
    }
    checks.busy();
    const stages = Object.fromEntries(lab.stages.map((s) => [s, panel!.getCode(s)]));
    const code = { stages, helpers: panel!.getCode('helpers') };
    running = checker.check(lab.number, code);
    try {
      const results = await running;
      stories.ran(code, results);
      checks.results(results);
      checkInspector.refresh();
      saveProgress(browserStorage, key, progressOf(results));
      return results;
    } catch (error) {
      checks.failed(error instanceof Error ? error.message : String(error));
      throw error;
    } finally {
      running = null;
      if (again) {
        again = false;
        void runChecks().catch(() => {});
      }
    }
  };

  const { mountPanel } = await panelModule;
  const afterRun = () => {
    refreshPicture();
    void runChecks().catch(() => {});
  };
  const starters = { helpers: HELPERS, ...referenceTabs(lab), ...lab.starters };
  panel = mountPanel(codeSlot, checkAfterRun(host, afterRun, refreshPicture), {
    lab: key,
    tab: lab.stages[0],
    starters,
    given: lab.given,
  });
  return {
    setCode: (stage, source) => panel!.setCode(stage as (typeof lab.stages)[number], source),
    check: runChecks,
    camera: () => orbit.camera(),
    inspect: (x, y) => renderer.inspect(x, y),
    inspectCheck: (id, x, y) => stories.inspect(id, x, y),
  };
}

/** What the tabs of the stages a lab does not ask for start with: no code (the demo's
 * starters would hand over other labs' answers), only how to switch in one's own.
 * The lab's own starters take the place of theirs. */
function referenceTabs(lab: BuiltLab): Record<StageName, string> {
  return Object.fromEntries(
    STAGES.map((stage) => [
      stage,
      [
        `// Lab ${lab.number} runs the reference ${stage} stage: there is nothing to write here.`,
        '//',
        `// To run your own ${stage} stage from an earlier lab instead, paste it here`,
        '// and press Run; Stop puts the reference back.',
        '',
      ].join('\n'),
    ]),
  ) as Record<StageName, string>;
}

/** The host the panel runs code through, with the checks after every Run that compiled. */
function checkAfterRun(host: StageHost, ran: () => void, toReference: () => void): StageHost {
  return {
    async setCode(stage, source, helpers, given) {
      const result = await host.setCode(stage, source, helpers, given);
      if (result.ok) ran();
      return result;
    },
    useReference(stage) {
      host.useReference(stage);
      toReference();
    },
    active: () => host.active(),
    setContractCheck: (on) => host.setContractCheck(on),
    compare: () => host.compare(),
    on: (listener) => host.on(listener),
  };
}

// window.easel.student: the code panel, driven without the keyboard, for tests and
// graders (docs/design.md, The automation surface). When the panel is mounted it says
// so (registerPanel), and these go through it, so that what it shows and saves is
// what runs; without it the code is kept here, on the main thread, for the page's
// life. Either way the code runs only in the render thread (student-host.ts).
//
// Beyond docs/design.md's setCode, useReference and getCode: active(), compare(), on()
// and setContractCheck(on), the contract check's switch.
import type { ComparePictures, HostEvent, StageResult } from '../engine/stage-host';
import { STAGES, type StageName } from '../engine/core';
import type { StudentHost } from '../engine/page/student-host';

/** A tab of the code panel: a stage, or the helpers module stages import as './helpers.js'. */
export type CodeTab = StageName | 'helpers';

export interface EaselStudent {
  /** Puts `source` in the stage's tab and runs it as Run does: ok, or the error at
   * its line and column. 'helpers' sets the helpers module (and sends it again to
   * the stages that use student code). */
  setCode(stage: CodeTab, source: string): Promise<StageResult>;
  useReference(stage: StageName): void;
  /** What is saved for that tab now. */
  getCode(stage: CodeTab): string;
  /** The stages that run student code now. */
  active(): StageName[];
  /** The contract check after each student stage: on by default, off for speed runs. */
  setContractCheck(on: boolean): void;
  /** One frame with the student stages, one all reference, and where they differ. */
  compare(): Promise<ComparePictures>;
  /** Hears stage errors, runaway stages and the profile (a few times a second). */
  on(listener: (event: HostEvent) => void): () => void;
}

/** What window.easel.student needs of a mounted code panel: a part of its PanelHandle. */
export interface StudentPanel {
  /** A tab's text now: what is saved, or will be within the autosave delay. */
  getCode(tab: CodeTab): string;
  /** Puts text in a tab and saves it; does not run it. */
  setText(tab: CodeTab, text: string): void;
  /** Runs the tab as its Run button does (check, send, show the result). */
  run(tab: CodeTab): Promise<StageResult>;
  useReference(stage: StageName): void;
}

let panel: StudentPanel | null = null;

/** The code panel says it is mounted; returns the function that says it is gone. */
export function registerPanel(p: StudentPanel): () => void {
  panel = p;
  return () => {
    if (panel === p) panel = null;
  };
}

const TABS: readonly CodeTab[] = [...STAGES, 'helpers'];

export function studentAutomation(ready: Promise<void>, host: () => StudentHost): EaselStudent {
  const kept = new Map<CodeTab, string>(); // without a panel: the code, this page's life
  const tab = (what: string, value: unknown, tabs: readonly string[] = TABS): CodeTab => {
    if (typeof value !== 'string' || !tabs.includes(value)) {
      throw new Error(`${what}: ${JSON.stringify(value)} is not one of ${tabs.join(', ')}`);
    }
    return value as CodeTab;
  };
  const stage = (what: string, value: unknown) => tab(what, value, STAGES) as StageName;

  return {
    async setCode(name, source) {
      const t = tab('student.setCode', name);
      if (typeof source !== 'string')
        throw new Error(`student.setCode: the source must be a string, not ${typeof source}`);
      await ready;
      if (panel) {
        panel.setText(t, source);
        return panel.run(t);
      }
      kept.set(t, source);
      const helpers = kept.get('helpers') ?? '';
      if (t !== 'helpers') return host().setCode(t, source, helpers);
      // New helpers: sent again to every stage that uses student code.
      let result: StageResult = { ok: true };
      for (const s of host().active()) {
        const r = await host().setCode(s, kept.get(s) ?? '', helpers);
        if (!r.ok && result.ok) result = r;
      }
      return result;
    },

    useReference(name) {
      const s = stage('student.useReference', name);
      if (panel) panel.useReference(s);
      else host().useReference(s);
    },

    getCode(name) {
      const t = tab('student.getCode', name);
      return panel ? panel.getCode(t) : (kept.get(t) ?? '');
    },

    active() {
      return host().active();
    },

    setContractCheck(on) {
      if (typeof on !== 'boolean')
        throw new Error(`student.setContractCheck: ${JSON.stringify(on)} is not true or false`);
      host().setContractCheck(on);
    },

    async compare() {
      await ready;
      return host().compare();
    },

    on(listener) {
      if (typeof listener !== 'function') throw new Error('student.on: expected a function');
      return host().on(listener);
    },
  };
}

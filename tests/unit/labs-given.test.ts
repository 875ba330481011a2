// The modules labs give their stages (web/src/labs/given.ts), as the checks load
// them, on the real module: which labs give coverage.js and which do not, a lab
// that does not refusing a stage that imports it, and the lab's own text loaded
// whatever the code handed to the checks holds. The panel's check says the same.
import { beforeAll, describe, expect, it } from 'vitest';
import fs from 'node:fs';
import path from 'node:path';
import { EaselCore } from '../../web/src/engine/core';
import type { LabCode } from '../../web/src/labs/check-protocol';
import { LAB_CHECKS } from '../../web/src/labs/checks';
import { COVERAGE } from '../../web/src/labs/given';
import { runChecks } from '../../web/src/labs/lab-check';
import { LabRunner } from '../../web/src/labs/lab-runner';
import { readSubmission } from '../../web/src/labs/submission';
import { checkSource } from '../../web/src/panel/syntax';
import { solution } from '../labs/submissions';
import { checkLab } from './lab-check-run';
import { loadModule, root } from './module';

let core: EaselCore;
beforeAll(async () => {
  core = new EaselCore(await loadModule());
});

const dataLoader = {
  url: (text: string) => `data:text/javascript;base64,${Buffer.from(text).toString('base64')}`,
  import: (url: string) => import(/* @vite-ignore */ url),
  revoke: () => {},
};

function helpers(): string {
  return fs.readFileSync(path.join(root, 'web/src/panel/starters/helpers.js'), 'utf8');
}

const importsCoverage = "import { drawTriangles } from './coverage.js';\nexport default (f) => drawTriangles(f);";

describe("the labs' given modules", () => {
  it('are given to the labs that shade pixels, and to no other', () => {
    const giving = [...LAB_CHECKS.values()].filter((lab) => lab.given).map((lab) => lab.number);
    expect(giving).toEqual([10, 11, 12]);
    for (const n of giving) expect(LAB_CHECKS.get(n)!.given).toBe(COVERAGE);
    const file = fs.readFileSync(path.join(root, 'web/src/labs/given/coverage.js'), 'utf8');
    expect(COVERAGE).toEqual({ 'coverage.js': file });
  });

  it('import nothing themselves', () => {
    for (const [name, text] of Object.entries(COVERAGE)) expect(checkSource(text, 'given'), name).toBeNull();
  });

  it('are refused in a lab that does not give them, by the checks and by the panel', async () => {
    const only = "a stage may import only from './helpers.js' (the helpers tab), with an import declaration";
    await expect(checkLab(core, 13, importsCoverage)).rejects.toThrow(
      `raster did not load: importing './coverage.js' is blocked by the site's policy: ${only}`,
    );
    expect(checkSource(importsCoverage, 'stage')?.message).toMatch(only);
    expect(checkSource(importsCoverage, 'stage', Object.keys(COVERAGE))).toBeNull();
  });

  it("are the lab's own text, whatever the code handed to the checks holds", async () => {
    const lab = LAB_CHECKS.get(10)!;
    const broken = { 'coverage.js': 'export function drawTriangles() {}' };
    // A message forged to carry modules of its own, and a code file that names one.
    const code = { stages: { raster: solution(10) }, helpers: helpers(), given: broken } as LabCode;
    const runner = new LabRunner(core);
    expect(await runner.loadLab(lab, code, undefined, dataLoader)).toBeNull();
    expect(runChecks(lab, runner).filter((r) => !r.pass)).toEqual([]);
    const file = JSON.stringify({
      format: 'easel-code',
      version: 1,
      lab: lab.key,
      stages: { raster: 'x', 'coverage.js': 'y' },
    });
    const read = readSubmission(file, lab);
    expect(read.ok && Object.keys(read.code)).toEqual(['stages', 'helpers']);
  });
});

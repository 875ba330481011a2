// What the status line says, in each state a stage can be in.
import { describe, expect, it } from 'vitest';
import {
  errorText,
  helpersStatusText,
  initialStatus,
  runawayText,
  stageStatusText,
  type TabStatus,
} from '../../web/src/panel/status';
import { smooth } from '../../web/src/panel/profiler';
import { differingText } from '../../web/src/panel/compare';

const base: TabStatus = initialStatus(false);

describe('status lines', () => {
  it('says saved code is not running after a reload', () => {
    expect(stageStatusText('raster', initialStatus(true), 'x')).toBe(
      'reference · your saved code is in the editor; it runs only when you press Run',
    );
    expect(stageStatusText('raster', base, 'x')).toMatch(/^reference · the starter code/);
  });

  it('says when the running code and the editor differ', () => {
    const s: TabStatus = { ...base, mode: 'mine', sent: 'a' };
    expect(stageStatusText('view', s, 'a')).toBe('running mine');
    expect(stageStatusText('view', s, 'ab')).toBe('running mine · edited since Run: press Run to use the changes');
  });

  it('gives errors with their place', () => {
    const s: TabStatus = { ...base, mode: 'error', error: { kind: 'runtime', message: 'boom', line: 4, column: 9 } };
    expect(stageStatusText('raster', s, '')).toBe('error — on the reference (line 4, column 9)');
    expect(errorText(s.error!)).toBe('Error while running, line 4, column 9: boom');
    expect(
      errorText({ kind: 'contract', message: 'after the screen stage: drawTris[2] = 9 is past the last vertex' }),
    ).toBe('Contract check failed: after the screen stage: drawTris[2] = 9 is past the last vertex');
    expect(errorText({ kind: 'syntax', message: 'Unexpected token', line: 2, column: 3, module: 'helpers' })).toBe(
      'Syntax error, line 2, column 3 of helpers.js: Unexpected token',
    );
  });

  it('says a syntax error sent nothing, and what still runs', () => {
    const error = { kind: 'syntax' as const, message: 'Unexpected token', line: 2, column: 13 };
    expect(stageStatusText('raster', { ...base, error }, '')).toBe(
      'syntax error at line 2, column 13: nothing sent, still on the reference',
    );
    expect(stageStatusText('raster', { ...base, mode: 'mine', sent: 'a', error }, '')).toBe(
      'syntax error at line 2, column 13: nothing sent, still running your last Run',
    );
  });

  it('explains a runaway stage', () => {
    expect(runawayText('raster')).toBe(
      'The raster stage ran for more than 2 s — an endless loop? The render thread was restarted and every stage is on the reference. Your code is unchanged.',
    );
    expect(stageStatusText('raster', { ...base, reason: 'runaway' }, '')).toMatch(/ran too long.*unchanged/);
  });

  it('says which stages use helpers.js', () => {
    expect(helpersStatusText(base, [])).toMatch(/get this text when you press Run/);
    expect(helpersStatusText(base, ['view', 'raster'])).toBe(
      'helpers.js · in use by view, raster; Run here sends it to them again',
    );
  });
});

describe('profiler and compare', () => {
  it('averages stage times, started by the first frame', () => {
    const avg = new Map<string, number>();
    smooth(avg, { raster: 10, view: 2 });
    smooth(avg, { raster: 20, view: NaN }, 0.5);
    expect(avg.get('raster')).toBe(15);
    expect(avg.get('view')).toBe(2);
  });

  it('counts the differing pixels', () => {
    expect(differingText({ differing: 0, width: 10, height: 10 })).toBe('identical: 0 pixels differ');
    expect(differingText({ differing: 1, width: 320, height: 240 })).toBe('1 pixel differs (< 0.01% of 320 × 240)');
    expect(differingText({ differing: 1536, width: 320, height: 240 })).toBe('1,536 pixels differ (2.0% of 320 × 240)');
  });
});

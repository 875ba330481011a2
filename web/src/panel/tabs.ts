// The panel's tabs: one per stage a student can replace, in pipeline order, and the
// helpers module the stages share (imported as './helpers.js').
import { STAGES, type StageName } from '../engine/core';

export type TabName = StageName | 'helpers';

export const TABS: readonly TabName[] = [...STAGES, 'helpers'];

export function isStage(tab: TabName): tab is StageName {
  return tab !== 'helpers';
}

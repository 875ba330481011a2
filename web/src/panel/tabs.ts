// The panel's tabs: one per stage a student can replace, in pipeline order, and the
// helpers module the stages share (imported as './helpers.js').
import { SWAPPABLE, type SwappableStage } from './host';

export type TabName = SwappableStage | 'helpers';

export const TABS: readonly TabName[] = [...SWAPPABLE, 'helpers'];

export function isStage(tab: TabName): tab is SwappableStage {
  return tab !== 'helpers';
}

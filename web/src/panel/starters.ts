// Each tab's starter code: a short, working version of what the reference stage
// does, as a student would write it. The files in starters/ are ordinary modules
// (the unit tests run them in place of the reference); here they are text.
import type { TabName } from './tabs';
import object from './starters/object.js?raw';
import world from './starters/world.js?raw';
import view from './starters/view.js?raw';
import screen from './starters/screen.js?raw';
import raster from './starters/raster.js?raw';
import { HELPERS } from './helpers-starter';

/** The demo's starters: working stages, the answers to several labs (the labs page does not load them). */
export const STARTERS: Readonly<Record<TabName, string>> = { object, world, view, screen, raster, helpers: HELPERS };

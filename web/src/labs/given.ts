// The modules a lab gives its stages, read only: code the student wrote in an
// earlier lab, handed over as a module they import, so that it exists once. A
// stage imports one by its file name ('./coverage.js'); the panel shows it in a
// tab of its own that cannot be edited, and the render thread and the check
// thread load this text, never the student's (docs/design.md, Security).
import type { GivenModules } from '../engine/student-code';
import coverage from './given/coverage.js?raw';

/** Labs 6 and 7's coverage and depth test (given/coverage.js), for the labs that shade pixels: 10, 11, 12. */
export const COVERAGE: GivenModules = Object.freeze({ 'coverage.js': coverage });

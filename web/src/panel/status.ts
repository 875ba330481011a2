// What each tab's status line says: whether the stage runs the student's code or the
// reference, and why. The panel keeps one TabStatus per tab; the words are here, in
// pure functions, so that they can be read (and tested) in one place.
import type { StageName } from '../engine/core';
import type { LocatedError } from '../engine/student-code';

export type ErrorKind = 'syntax' | 'load' | 'runtime' | 'contract';

export interface ShownError extends LocatedError {
  kind: ErrorKind;
}

/** Why a stage is on the reference (when it is). */
export type ReferenceReason =
  | 'starter' // nothing saved: the starter is in the editor
  | 'saved' // the page was loaded with saved code, which never runs by itself
  | 'imported' // code read from a file, which never runs by itself
  | 'switched' // the student picked "reference"
  | 'stopped' // Stop
  | 'runaway' // this stage ran too long; the render thread was restarted
  | 'restarted'; // another stage ran too long: every stage went back to the reference

export interface TabStatus {
  mode: 'reference' | 'sending' | 'mine' | 'error';
  reason: ReferenceReason;
  /** The text that runs now, when mode is 'mine'. */
  sent: string | null;
  /** The last problem: a syntax error found before sending, or one the engine reported. */
  error: ShownError | null;
}

export function initialStatus(saved: boolean): TabStatus {
  return { mode: 'reference', reason: saved ? 'saved' : 'starter', sent: null, error: null };
}

export function where(e: LocatedError): string {
  const file = e.module === 'helpers' ? ' of helpers.js' : '';
  if (e.line === undefined) return e.module === 'helpers' ? 'helpers.js' : '';
  return e.column === undefined ? `line ${e.line}${file}` : `line ${e.line}, column ${e.column}${file}`;
}

const KIND_LABEL: Record<ErrorKind, string> = {
  syntax: 'Syntax error',
  load: 'Could not start',
  runtime: 'Error while running',
  contract: 'Contract check failed',
};

/** The message bar's text: "Syntax error, line 3, column 7: Unexpected token". */
export function errorText(e: ShownError): string {
  const at = where(e);
  return `${KIND_LABEL[e.kind]}${at ? `, ${at}` : ''}: ${e.message}`;
}

/** The status line of a stage tab. `text` is the editor's text now. */
export function stageStatusText(stage: StageName, s: TabStatus, text: string): string {
  const error = s.error;
  if (error?.kind === 'syntax') {
    const still = s.mode === 'mine' ? 'still running your last Run' : 'still on the reference';
    return `syntax error at ${where(error) || 'the start'}: nothing sent, ${still}`;
  }
  switch (s.mode) {
    case 'sending':
      return 'starting your code…';
    case 'mine':
      return text === s.sent ? 'running mine' : 'running mine · edited since Run: press Run to use the changes';
    case 'error':
      return `error — on the reference${error && where(error) ? ` (${where(error)})` : ''}`;
    case 'reference':
      switch (s.reason) {
        case 'starter':
          return 'reference · the starter code is in the editor: press Run to use it';
        case 'saved':
          return 'reference · your saved code is in the editor; it runs only when you press Run';
        case 'imported':
          return 'reference · the imported code is in the editor; it runs only when you press Run';
        case 'switched':
          return 'reference';
        case 'stopped':
          return 'reference · stopped: press Run to use your code again';
        case 'runaway':
          return `reference · your ${stage} stage ran too long and was stopped; your code is unchanged`;
        case 'restarted':
          return 'reference · the render thread was restarted; press Run to use your code again';
      }
  }
}

/** The helpers tab's status line: which stages run code that may use it. */
export function helpersStatusText(s: TabStatus, running: StageName[]): string {
  if (s.error?.kind === 'syntax') return `syntax error at ${where(s.error) || 'the start'}: nothing sent`;
  if (s.error)
    return `error${where(s.error) ? ` at ${where(s.error)}` : ''} — the stages using it are on the reference`;
  if (running.length === 0) return "helpers.js · stages that import './helpers.js' get this text when you press Run";
  return `helpers.js · in use by ${running.join(', ')}; Run here sends it to them again`;
}

/** The status line of a given module's tab. */
export function givenStatusText(name: string): string {
  return `${name} · read only, given by the lab: your stage imports it from './${name}'`;
}

export function runawayText(stage: StageName): string {
  return `The ${stage} stage ran for more than 2 s — an endless loop? The render thread was restarted and every stage is on the reference. Your code is unchanged.`;
}

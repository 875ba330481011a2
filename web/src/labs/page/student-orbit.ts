// A lab whose student writes the camera's drag (lab 5's orbit): once their stage
// runs, dragging the picture, or the arrow keys, turns the camera by their
// function. It runs in the render thread, watched like a stage: the page never
// runs student code itself, so a function that never returns costs a restart of
// that thread, not a frozen page. One call at a time; moves that come meanwhile add
// up into the next. Where theirs is not running, throws, or returns no camera, the
// page's own orbit turns the camera, and the note under the picture says why.
import type { StageName } from '../../engine/core';
import type { Renderer } from '../../engine/page/renderer';
import type { OrbitControls } from '../../ui/orbit-controls';
import { cameraOf } from '../05-perspective-and-cameras/camera-checks';
import { callStudent } from './student-call';

export interface StudentDrag {
  stage: StageName;
  /** The function the stage's module exports: (camera, dx, dy) => camera. */
  name: string;
}

/** Whose orbit turned the camera last: the student's, the page's, or the page's because theirs failed (why). */
type DragNote = { by: 'yours' } | { by: 'page' } | { by: 'page'; problem: string };

function noteText(n: DragNote, drag: StudentDrag): string {
  if (n.by === 'yours') return `Dragging the picture turns the camera by your ${drag.name}().`;
  if ('problem' in n) return `Dragging turns the camera by the page's orbit, because ${n.problem}.`;
  return `Dragging turns the camera by the page's orbit; yours takes over once your ${drag.stage} stage runs.`;
}

/** From now on a drag of the picture goes through the student's function; `say` tells the page whose orbit turned it. */
export function turnByStudent(
  orbit: OrbitControls,
  renderer: Renderer,
  drag: StudentDrag,
  say: (text: string) => void,
): void {
  const note = (n: DragNote) => say(noteText(n, drag));
  note({ by: 'page' });
  let dx = 0,
    dy = 0;
  let busy = false;
  const send = async (): Promise<void> => {
    busy = true;
    while (dx || dy) {
      const move = [dx, dy] as const;
      dx = dy = 0;
      const now = orbit.camera();
      const before = { eye: now.eye, target: now.target, up: now.up ?? [0, 1, 0] };
      const turned = await callStudent(renderer, drag.stage, drag.name, [before, ...move], cameraOf);
      if ('value' in turned) {
        orbit.setCamera({ ...now, ...turned.value });
        note({ by: 'yours' });
        await renderer.set({ camera: { ...orbit.camera(), ...turned.value } }).catch((error: unknown) =>
          note({
            by: 'page',
            problem: `the camera your ${drag.name}() returned was refused: ${error instanceof Error ? error.message : String(error)}`,
          }),
        );
      } else {
        orbit.dragTurn(...move);
        note(turned.problem === null ? { by: 'page' } : { by: 'page', problem: turned.problem });
      }
    }
    busy = false;
  };
  orbit.turnBy = (x, y) => {
    dx += x;
    dy += y;
    if (!busy) void send();
  };
}

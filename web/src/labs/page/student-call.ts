// Calls a function the student's stage module exports, from the page: the call runs
// in the render thread under the watchdog (Renderer.studentCall), and its result is
// read by `read`, which throws saying what is wrong with it. What comes back is the
// value, or why there is none, in words for the note under the picture; null when
// the stage runs no student code with that function.
import type { StageName } from '../../engine/core';
import type { Renderer } from '../../engine/page/renderer';

export type Called<T> = { value: T } | { problem: string | null };

export async function callStudent<T>(
  renderer: Renderer,
  stage: StageName,
  name: string,
  args: unknown[],
  read: (value: unknown) => T,
): Promise<Called<T>> {
  const call = `${name}(${args.every((a) => typeof a === 'number') ? args.join(', ') : ''})`;
  try {
    const reply = await renderer.studentCall(stage, name, args);
    if (reply === null) return { problem: null };
    if (!reply.ok)
      return {
        problem: `your ${call} threw${reply.error.line ? ` at line ${reply.error.line}` : ''}: ${reply.error.message}`,
      };
    return { value: read(reply.value) };
  } catch (error) {
    // read() refused the value, or the render thread was restarted under the call.
    return { problem: error instanceof Error ? error.message : String(error) };
  }
}

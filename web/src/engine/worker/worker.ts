// The render thread (docs/design.md, Threads). It owns the WebAssembly pipeline and is
// two ideas, one file each:
// - the render loop (render-loop.ts): when to render, the stages of a frame, and
//   handing finished frames to the main thread, double-buffered;
// - the requests (requests.ts): loading models, setting options, reading results,
//   each answered by one reply, and the student's stages (compiled here, run by
//   the loop in their slots: stage-slots.ts).
//
// Student code runs here, so the thread is confined to the site before anything
// else happens (confine.ts).
import { confineToSite } from './confine';
import { RenderLoop, type WorkerScope } from './render-loop';
import { Requests } from './requests';
import type { ToWorker } from '../protocol';
import { StageSlots } from './stage-slots';

confineToSite();
const scope = self as unknown as WorkerScope & { onmessage: ((event: MessageEvent<ToWorker>) => void) | null };
const requests = new Requests(new RenderLoop(scope, new StageSlots()), scope);
scope.onmessage = (event) => requests.handle(event.data);

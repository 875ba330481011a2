import type { StageFrame } from '../../web/src/engine/stage-frame';
export default function raster(frame: StageFrame): void;

// Does not parse: a bracket missing.
export default function stage(frame) {
  for (const o of frame.objects {
  }
}

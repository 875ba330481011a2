// Throws on its first frame.
export default function stage(frame) {
  throw new Error(`no vertices for ${frame.objects.length} objects`);
}

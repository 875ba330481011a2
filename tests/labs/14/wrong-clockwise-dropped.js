// A negative area taken for a back face and skipped: every triangle that comes
// wound the other way round is left out, though culling, when it is on, was the
// view stage's to do, and here it is off.
export const changes = [[`  if (area < 0) {
    [b, c, bx, cx, by, cy] = [c, b, cx, bx, cy, by];
    area = -area;
  }`, '  if (area < 0) return;']];

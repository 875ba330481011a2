// The compare view's heat map: where the student's picture and the reference's
// differ. A pixel differs when any of red, green and blue differ (alpha is always
// opaque). Differing pixels are pure red; the others show the reference dimmed to
// 30%, so the red stands out and the picture still says where it is.

export function heatMap(student: Uint8ClampedArray, reference: Uint8ClampedArray): { heat: Uint8ClampedArray; differing: number } {
  if (student.length !== reference.length) throw new Error(`heatMap: pictures of ${student.length} and ${reference.length} bytes`);
  const heat = new Uint8ClampedArray(reference.length);
  let differing = 0;
  for (let i = 0; i < reference.length; i += 4) {
    const r = reference[i], g = reference[i + 1], b = reference[i + 2];
    if (student[i] !== r || student[i + 1] !== g || student[i + 2] !== b) {
      differing++;
      heat[i] = 255;
    } else {
      heat[i] = (r * 77) >> 8;
      heat[i + 1] = (g * 77) >> 8;
      heat[i + 2] = (b * 77) >> 8;
    }
    heat[i + 3] = 255;
  }
  return { heat, differing };
}

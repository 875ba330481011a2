// The compare view's heat map, and every check's difference picture: where the
// student's picture and the reference's differ. By default a pixel differs when
// any of red, green and blue differ (alpha is always opaque); a check may say
// otherwise (`differs`, by pixel number). Differing pixels are pure red; the others
// show the reference dimmed to 30%, so the red stands out and the picture still
// says where it is.

/** Whether pixel p's red, green or blue differ at all. */
const anyChannel = (student: Uint8ClampedArray, reference: Uint8ClampedArray) => (p: number) =>
  student[4 * p] !== reference[4 * p] ||
  student[4 * p + 1] !== reference[4 * p + 1] ||
  student[4 * p + 2] !== reference[4 * p + 2];

export function heatMap(
  student: Uint8ClampedArray,
  reference: Uint8ClampedArray,
  differs: (p: number) => boolean = anyChannel(student, reference),
): { heat: Uint8ClampedArray; differing: number } {
  if (student.length !== reference.length)
    throw new Error(`heatMap: pictures of ${student.length} and ${reference.length} bytes`);
  const heat = new Uint8ClampedArray(reference.length);
  let differing = 0;
  for (let p = 0, i = 0; i < reference.length; p++, i += 4) {
    if (differs(p)) {
      differing++;
      heat[i] = 255;
    } else {
      heat[i] = (reference[i] * 77) >> 8;
      heat[i + 1] = (reference[i + 1] * 77) >> 8;
      heat[i + 2] = (reference[i + 2] * 77) >> 8;
    }
    heat[i + 3] = 255;
  }
  return { heat, differing };
}

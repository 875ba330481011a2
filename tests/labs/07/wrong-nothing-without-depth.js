// Without a z-buffer nothing to test against, so nothing drawn: with frame.depth
// null every pixel is skipped and the picture stays blank.
export const changes = [[`      if (depth) {
        const z = f32(za + (e1 * dzb + e2 * dzc));
        if (!(z < depth[p])) continue; // a tie stays with the one drawn first
        depth[p] = z;
      }`, `      if (!depth) continue;
      const z = f32(za + (e1 * dzb + e2 * dzc));
      if (!(z < depth[p])) continue; // a tie stays with the one drawn first
      depth[p] = z;`]];

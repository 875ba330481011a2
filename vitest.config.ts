import os from 'node:os';

import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['tests/unit/**/*.test.ts'],
    testTimeout: 60_000,
    // A worker per core. Vitest's default leaves one idle (cores - 1): on 2 cores the
    // native check's minute of single-threaded work would then hold up every other file.
    maxWorkers: os.availableParallelism(),
  },
});
